// Writes the example setups in examples/ from code, so that they can be
// regenerated after a format change:  build/tools/fgc-make-examples examples
#include "control/PendulumController.h"
#include "control/PendulumEvaluation.h"
#include "control/PendulumExperiment.h"
#include "control/PidController.h"
#include "control/hnn/HnnExperiment.h"
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaEvaluation.h"
#include "control/katana/KatanaExperiment.h"
#include "control/katana/KatanaGraphBuilder.h"
#include "datasources/DataVariable.h"
#include "datasources/katana/SerialKatana.h"
#include "datasources/katana/SimulatedKatana.h"
#include "datasources/pendulum/EnergyCodingSimulatedPendulumModel.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "datasources/worlds/GraphWorld.h"
#include "datasources/worlds/MazeWorld.h"
#include "examplemodule/Foo.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/hnn/HnnGraphBuilder.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"
#include "trainers/CountingTrainer.h"
#include "trainers/EMTrainer.h"
#include "trainers/GraphTrainer.h"
#include "trainers/hnn/HnnTrainer.h"

#include <QCoreApplication>
#include <QDir>

#include <cmath>
#include <iostream>

namespace {

// Fixed setup ids keep the files stable when they are regenerated.
void save(FWRoot& root, const QString& dir, const QString& name, const QString& uid) {
    root.setSetupUid(uid);
    const QString xml = QDir(dir).filePath(name + QStringLiteral(".xml"));
    FWSetupFile::save(root, xml, FWSetupFile::dataPathFor(xml));
    std::cout << "wrote " << xml.toStdString() << "\n";
}

// The classic sprinkler network as a factor graph of CPDs: cloudy -> sprinkler,
// cloudy -> rain, (sprinkler, rain) -> wet grass; the grass is seen wet.
void sprinkler(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("sprinkler"), &root);
    VariableNode* cloudy = g->addVariable(QStringLiteral("cloudy"), 2, QPointF(0, 0));
    VariableNode* sprinklerOn = g->addVariable(QStringLiteral("sprinkler"), 2, QPointF(-160, 160));
    VariableNode* rain = g->addVariable(QStringLiteral("rain"), 2, QPointF(160, 160));
    VariableNode* wet = g->addVariable(QStringLiteral("wetGrass"), 2, QPointF(0, 320));
    // Tables: first axis fastest; state 1 = true.
    g->addFactor(QStringLiteral("P(cloudy)"), {cloudy}, QPointF(0, -90))->setTable({0.5, 0.5});
    g->addFactor(QStringLiteral("P(sprinkler|cloudy)"), {sprinklerOn, cloudy}, QPointF(-90, 80))
        ->setTable({0.5, 0.5, 0.9, 0.1});
    g->addFactor(QStringLiteral("P(rain|cloudy)"), {rain, cloudy}, QPointF(90, 80))->setTable({0.8, 0.2, 0.2, 0.8});
    g->addFactor(QStringLiteral("P(wet|sprinkler,rain)"), {wet, sprinklerOn, rain}, QPointF(0, 240))
        ->setTable({1.0, 0.0, 0.1, 0.9, 0.1, 0.9, 0.01, 0.99});
    wet->clamp(1);
    auto* foo = new Foo(QStringLiteral("foo"), &root);
    foo->content = QStringLiteral("The grass is wet: did it rain?");
    foo->factorGraph = g;
    save(root, dir, QStringLiteral("default"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000001"));
}

// Fig. 3.10-style population codes through a CPD factor: A and B code an
// angle with 12 states each, C = A + B (mod 12); the factor is in CPD mode so
// each output message is computed with the table normalised along its axis.
void populationCodeSum(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("population code sum"), &root);
    const int n = 12;
    VariableNode* a = g->addVariable(QStringLiteral("A"), n, QPointF(-160, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), n, QPointF(160, 0));
    VariableNode* c = g->addVariable(QStringLiteral("C"), n, QPointF(0, 200));
    FactorNode* f = g->addFactor(QStringLiteral("C = A + B"), {a, b, c}, QPointF(0, 90));
    std::vector<double> table(static_cast<std::size_t>(n * n * n), 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) table[static_cast<std::size_t>(i + n * (j + n * ((i + j) % n)))] = 1.0;
    f->setTable(table);
    f->setCpdMode(true);
    // Exponential-decay population codes centred on states 3 and 5 (§3.2.7).
    auto code = [n](int centre) {
        std::vector<double> e(static_cast<std::size_t>(n));
        for (int s = 0; s < n; ++s) {
            const int d = std::min(std::abs(s - centre), n - std::abs(s - centre));
            e[static_cast<std::size_t>(s)] = std::exp(-1.5 * d);
        }
        return e;
    };
    a->setSoftEvidence(code(3));
    b->setSoftEvidence(code(5));
    save(root, dir, QStringLiteral("population-code-sum"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000002"));
}

// A loopy example: a 4x4 Ising-like grid of binary variables.
void grid(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("grid 4x4"), &root);
    const int n = 4;
    std::vector<VariableNode*> v;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            v.push_back(g->addVariable(QStringLiteral("x%1%2").arg(r).arg(c), 2, QPointF(200.0 * c, 200.0 * r)));
    const double coupling = std::exp(0.4), field = std::exp(0.2);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            VariableNode* here = v[static_cast<std::size_t>(r * n + c)];
            g->addFactor(QStringLiteral("h%1%2").arg(r).arg(c), {here}, here->position() + QPointF(90, -70))
                ->setTable({1.0 / field, field});
            if (c + 1 < n)
                g->addFactor(QStringLiteral("J%1%2-right").arg(r).arg(c), {here, v[static_cast<std::size_t>(r * n + c + 1)]},
                             here->position() + QPointF(100, 0))
                    ->setTable({coupling, 1.0 / coupling, 1.0 / coupling, coupling});
            if (r + 1 < n)
                g->addFactor(QStringLiteral("J%1%2-down").arg(r).arg(c), {here, v[static_cast<std::size_t>((r + 1) * n + c)]},
                             here->position() + QPointF(0, 100))
                    ->setTable({coupling, 1.0 / coupling, 1.0 / coupling, coupling});
        }
    save(root, dir, QStringLiteral("grid-4x4"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000003"));
}


// ------------------------------------------------------------ Chapter 3

struct PendulumSetup {
    QString name;        // experiment name, e.g. "pendulum-a"
    QString type;        // experiment type
    QString description;
    int angleStates = 12, speedStates = 9, motorStates = 13, hiddenStates = 0;
    bool populationCodes = false;
    bool cpd = false;
    bool mappingNodes = false;
    // The hidden variables the mapping nodes map A / A+1, S and M to.
    int mappedAngleStates = 12, mappedSpeedStates = 6, mappedMotorStates = 7;
    bool futureSpeed = false;
    double defaultCommand = 0;
    double gravity = 9.81;
    // The dissertation's own simulator (Fig. 2.4) with its defaults instead
    // of the rigid blade below.
    bool energyCoding = false;
    // Population-code decays (§3.2.7), per state width, chosen by a sweep
    // (docs/results-pendulum.md): the current angle sharp (it is measured
    // precisely), the target broader (reach), the speed in between.
    double angleDecay = 8.0, targetDecay = 3.5, speedDecay = 4.0;
    bool defaultTowardsTarget = false;
    double minimumEvidenceProbability = 0.0;
    int rounds = 1;      // counting needs one; EM more
};

// The physics of the example pendulum (docs/results-pendulum.md, "Simulator"):
// a strongly damped geared motor. tau_max = 0.6 N m, b = 0.1 N m s/rad give a
// terminal speed tau_max / b = 6 rad/s = 344 deg/s, inside S's +-350 deg/s, so
// the explored data covers the speed variable; the damping ratio
// b / (2 sqrt(I m g l)) = 2.9 makes the blade overdamped, as a compliant
// pendulum on a gearbox is. Holding the horizontal needs u = m g l / tau_max =
// 0.16 at normal gravity.
constexpr double exampleMotorTorque = 0.6;
constexpr double exampleViscousFriction = 0.1;
constexpr double exampleMaximumSpeed = 350;
// The high-gravity pendulum of (f): 4 g makes m g l = 0.39 N m, so holding
// the horizontal needs u = 0.65 and the explored data gathers in the lower
// half (-90 .. 90 degrees), as on the dissertation's high-gravity simulation.
constexpr double highGravity = 4.0 * 9.81;

// One experiment: a simulated pendulum with its data variables, a factor
// graph whose observed nodes are linked to them, a trainer, the controller,
// the PID baseline, the evaluation protocol and the experiment tying them
// together. Everything below `parent` is named with `prefix`.
void addPendulumExperiment(FWRoot& root, const PendulumSetup& c, const QString& prefix) {
    PendulumBaseModel* pendulum = nullptr;
    if (c.energyCoding) {
        // Fig. 2.4's parameters as they are; S covers the speed boundary.
        pendulum = new EnergyCodingSimulatedPendulumModel(prefix + QStringLiteral("pendulum"), &root);
    } else {
        auto* rigid = new SimulatedPendulum(prefix + QStringLiteral("pendulum"), &root);
        rigid->setGravity(c.gravity);
        rigid->setMotorTorque(exampleMotorTorque);
        rigid->setViscousFriction(exampleViscousFriction);
        rigid->setMaximumSpeed(exampleMaximumSpeed);
        pendulum = rigid;
    }
    pendulum->setExplorationSeed(7);
    std::vector<DataVariable*> dv = pendulum->createStandardVariables(c.angleStates, c.speedStates, c.motorStates);
    DataVariable* A = dv[0];
    DataVariable* S = dv[1];
    DataVariable* M = dv[2];
    DataVariable* A1 = dv[3];
    M->setDecoder(DataVariable::Decoder::CircularMean);  // the unbiased selection of §3.2.6
    std::vector<DataVariable*> inputs = {A, S, A1};
    DataVariable* S1 = nullptr;
    if (c.futureSpeed) {
        S1 = pendulum->addVariable(QStringLiteral("S+1"), QStringLiteral("speed"), c.speedStates, S->minimum(),
                                   S->maximum(), false, pendulum->futureTimeShift());
        inputs.push_back(S1);
    }
    if (c.populationCodes)
        for (DataVariable* v : inputs) {
            v->setEncoding(DataVariable::Encoding::PopulationCode);
            v->setDecay(v == A ? c.angleDecay : v == A1 ? c.targetDecay : c.speedDecay);
        }

    auto* g = new FactorGraph(prefix + QStringLiteral("graph"), &root);
    auto observed = [&](DataVariable* v, QPointF at) {
        VariableNode* node = g->addVariable(v->name(), v->states(), at);
        node->setObserved(true);
        node->setEvidenceSource(v);
        return node;
    };
    VariableNode* nA = observed(A, QPointF(-300, 0));
    VariableNode* nA1 = observed(A1, QPointF(-300, 200));
    VariableNode* nS = observed(S, QPointF(300, 0));
    VariableNode* nM = observed(M, QPointF(300, 200));
    auto* trainer = new GraphTrainer(prefix + QStringLiteral("trainer"), &root);
    trainer->setGraph(g);
    trainer->setDataModel(pendulum);
    std::vector<FactorNode*> trained;
    if (c.hiddenStates == 0) {
        std::vector<VariableNode*> scope = {nA, nA1, nS, nM};
        if (S1) scope.push_back(observed(S1, QPointF(0, 300)));
        trained.push_back(g->addFactor(QStringLiteral("P(A,A+1,S,M)"), scope, QPointF(0, 100)));
        auto* counting = new CountingTrainer(QStringLiteral("counting"), trainer);
        counting->setFactor(trained.back());
    } else {
        VariableNode* h = g->addVariable(QStringLiteral("H"), c.hiddenStates, QPointF(0, 100));
        VariableNode *a = nA, *a1 = nA1, *s = nS, *m = nM;
        if (c.mappingNodes) {
            // Fig. 3.15: each observed variable is mapped to a coarser hidden one.
            // R starts as a noisy soft band (fine state i -> the coarse
            // states near i * coarse / fine, Fig. 3.17's shape), not as
            // noise: from noise, EM spends hundreds of rounds only agreeing
            // on what the coarse states mean.
            auto mapped = [&](VariableNode* from, int states, QPointF at, bool circular) {
                VariableNode* to = g->addVariable(QStringLiteral("h") + from->name(), states, at);
                // R between the two, moved out of the row (above the upper row,
                // below the lower) so that it overlaps neither.
                const QPointF between = (from->position() + at) / 2 + QPointF(0, at.y() < 100 ? -60 : 60);
                FactorNode* r = g->addFactor(QStringLiteral("R_") + from->name(), {from, to}, between);
                const int fine = from->states();
                std::vector<double> table(static_cast<std::size_t>(fine * states));
                std::uint64_t noise = 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(trained.size() + 1);
                for (int j = 0; j < states; ++j)
                    for (int i = 0; i < fine; ++i) {
                        double d = (circular ? (i + 0.5) * states / fine - (j + 0.5)
                                             : i * (states - 1.0) / (fine - 1.0) - j);
                        if (circular) d = std::remainder(d, static_cast<double>(states));
                        noise = noise * 6364136223846793005ull + 1442695040888963407ull;
                        const double jitter = 0.8 + 0.4 * static_cast<double>(noise >> 11) * 0x1.0p-53;
                        table[static_cast<std::size_t>(i + fine * j)] = jitter * (std::exp(-d * d) + 0.01);
                    }
                r->setTable(table);
                trained.push_back(r);
                return to;
            };
            a = mapped(nA, c.mappedAngleStates, QPointF(-170, 20), true);
            a1 = mapped(nA1, c.mappedAngleStates, QPointF(-170, 180), true);
            s = mapped(nS, c.mappedSpeedStates, QPointF(170, 20), false);
            m = mapped(nM, c.mappedMotorStates, QPointF(170, 180), false);
        }
        // Eq. 3.6: P(A, A+1, S, M) = 1/Z sum_h F(A, A+1, h) G(h, S, M).
        trained.push_back(g->addFactor(QStringLiteral("F(A,A+1,H)"), {a, a1, h}, QPointF(-120, 100)));
        trained.push_back(g->addFactor(QStringLiteral("G(H,S,M)"), {h, s, m}, QPointF(120, 100)));
        std::uint64_t seed = 11;
        for (FactorNode* f : trained) {
            // EM needs asymmetric starting points for the hidden states.
            if (f->name().startsWith(QStringLiteral("R_"))) ++seed;
            else f->fillRandom(seed++);
            auto* em = new EMTrainer(QStringLiteral("EM ") + f->name(), trainer);
            em->setFactor(f);
        }
    }
    auto* controller = new PendulumController(prefix + QStringLiteral("controller"), &root);
    controller->setGraph(g);
    controller->setPendulum(pendulum);
    controller->setDefaultMotorCommand(c.defaultCommand);
    controller->setDefaultTowardsTarget(c.defaultTowardsTarget);
    controller->setMinimumEvidenceProbability(c.minimumEvidenceProbability);
    if (S1) controller->setFutureSpeedVariable(QStringLiteral("S+1"));
    auto* pid = new PidController(prefix + QStringLiteral("PID"), &root);
    auto* evaluation = new PendulumEvaluation(prefix + QStringLiteral("evaluation"), &root);
    auto* e = new PendulumExperiment(c.name, &root);
    e->setPendulum(pendulum);
    e->setGraph(g);
    e->setTrainer(trainer);
    e->setController(controller);
    e->setPid(pid);
    e->setEvaluation(evaluation);
    e->setExperimentType(c.type);
    e->setDescription(c.description);
    e->setTrainingRounds(c.rounds);
    if (c.cpd) e->setCpdOutputVariable(QStringLiteral("M"));
}

// The setups of experiments (a)-(g), as the dissertation describes them.
struct PendulumSetups {
    PendulumSetup a, b, c, d, e, f, g;
};

PendulumSetups standardPendulumSetups() {
    PendulumSetup a;
    a.name = QStringLiteral("pendulum-a");
    a.type = QStringLiteral("single-factor");
    a.description = QStringLiteral("Fig. 3.2: one factor P(A,A+1,S,M), single-state inputs, default command 0");
    PendulumSetup b = a;
    b.name = QStringLiteral("pendulum-b");
    b.description = QStringLiteral("as (a), with the highest torque as the default command");
    b.defaultCommand = 1.0;
    PendulumSetup c = a;
    c.name = QStringLiteral("pendulum-c");
    c.type = QStringLiteral("single-factor-population-code");
    c.description = QStringLiteral("as (a), exponential population codes as inputs (§3.2.7)");
    c.populationCodes = true;
    PendulumSetup d = c;
    d.name = QStringLiteral("pendulum-d");
    d.type = QStringLiteral("single-factor-population-code-cpd");
    d.description = QStringLiteral("as (c), the factor normalised in output direction (CPD, Fig. 3.5)");
    d.cpd = true;
    PendulumSetup e;
    e.name = QStringLiteral("pendulum-e");
    e.type = QStringLiteral("hidden-variable-em");
    e.description = QStringLiteral("Fig. 3.9: F(A,A+1,H) G(H,S,M), A,A+1: 36, M: 21, S: 11, H: 11 states, EM");
    e.angleStates = 36;
    e.speedStates = 11;
    e.motorStates = 21;
    e.hiddenStates = 11;
    e.rounds = 80;
    // EM keeps every entry >= 1e-9, so an unseen (A, A+1, S) gives a
    // prior-like P(M), not a flat one: the evidence test of the controller
    // catches it, and the default is then the highest torque towards the target.
    e.minimumEvidenceProbability = 1e-6;
    e.defaultCommand = 1.0;
    e.defaultTowardsTarget = true;
    PendulumSetup f = e;
    f.name = QStringLiteral("pendulum-f-mapping");
    f.type = QStringLiteral("mapping-nodes-em");
    f.description = QStringLiteral("Fig. 3.15: (e) with mapping nodes R_x to coarser hidden variables");
    f.mappingNodes = true;
    PendulumSetup g = a;
    g.name = QStringLiteral("pendulum-g");
    g.type = QStringLiteral("five-variable");
    g.description = QStringLiteral("§3.2.5: one factor with the future speed S+1 (target 0), population codes, CPD");
    g.futureSpeed = true;
    g.populationCodes = true;
    g.cpd = true;
    return {a, b, c, d, e, f, g};
}

void pendulumExperiments(const QString& dir) {
    const auto [a, b, c, d, e, f, g] = standardPendulumSetups();
    std::uint64_t uid = 10;
    for (const PendulumSetup& s : {a, b, c, d, e, g}) {
        FWRoot root;
        addPendulumExperiment(root, s, QString());
        save(root, dir, s.name, QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-0000000000%1").arg(uid++));
    }
    // (f): mapping nodes against (e), on the normal and a high-gravity
    // pendulum; and against (e) at the mapping's coarse resolution (observed
    // variables of 12/12/6/7 states, what the mapping reduces to), the model
    // that cannot adapt its resolution to where the data are.
    FWRoot root;
    PendulumSetup eNormal = e, fNormal = f, eHigh = e, fHigh = f;
    eNormal.name = QStringLiteral("pendulum-f-hidden");
    eHigh.name = QStringLiteral("pendulum-f-hidden-high-gravity");
    fHigh.name = QStringLiteral("pendulum-f-mapping-high-gravity");
    eHigh.gravity = fHigh.gravity = highGravity;
    PendulumSetup coarseNormal = e;
    coarseNormal.name = QStringLiteral("pendulum-f-coarse");
    coarseNormal.description = QStringLiteral("(e) with the mapping model's hidden resolutions as observed ones: "
                                              "A, A+1: 12, S: 6, M: 7, H: 11 states");
    coarseNormal.angleStates = f.mappedAngleStates;
    coarseNormal.speedStates = f.mappedSpeedStates;
    coarseNormal.motorStates = f.mappedMotorStates;
    PendulumSetup coarseHigh = coarseNormal;
    coarseHigh.name = QStringLiteral("pendulum-f-coarse-high-gravity");
    coarseHigh.gravity = highGravity;
    // Figs. 3.16 / 3.18 follow the log-likelihood until both models level off.
    for (PendulumSetup* s : {&eNormal, &fNormal, &eHigh, &fHigh, &coarseNormal, &coarseHigh}) s->rounds = 300;
    addPendulumExperiment(root, eNormal, QStringLiteral("hidden "));
    addPendulumExperiment(root, fNormal, QStringLiteral("mapping "));
    addPendulumExperiment(root, eHigh, QStringLiteral("hidden high gravity "));
    addPendulumExperiment(root, fHigh, QStringLiteral("mapping high gravity "));
    addPendulumExperiment(root, coarseNormal, QStringLiteral("coarse "));
    addPendulumExperiment(root, coarseHigh, QStringLiteral("coarse high gravity "));
    save(root, dir, QStringLiteral("pendulum-f"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000099"));
}

// (a)-(e) once more, on the dissertation's own simulator (Fig. 2.4) with its
// defaults (generated last, so the other examples keep their object ids).
void energyCodingPendulumExperiments(const QString& dir) {
    const PendulumSetups standard = standardPendulumSetups();
    FWRoot root;
    for (PendulumSetup s : {standard.a, standard.b, standard.c, standard.d, standard.e}) {
        s.name = QStringLiteral("energy-coding-") + s.name.mid(QStringLiteral("pendulum-").size());
        s.energyCoding = true;
        addPendulumExperiment(root, s, s.name + QLatin1Char(' '));
    }
    save(root, dir, QStringLiteral("pendulum-energy-coding"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000098"));
}
}  // namespace

// The experiments of §4.6 (Figs. 4.8, 4.9) and a maze of Fig. 4.5's kind;
// and a maze with its HNN as a graph and a trainer, for the editor.
void hnnExperiments(const QString& dir) {
    struct Spec {
        QString name, description;
        bool maze;
        double trainingNoise;
        std::vector<int> levels;
        int worlds;
        QString uid;
    };
    const std::vector<Spec> specs = {
        {QStringLiteral("hnn-random"),
         QStringLiteral("Fig. 4.8: 1000 random undirected graphs (36 positions, degree 4, 40 % self-edges, "
                        "diameter 16), an HNN with 36, 18 and 6 states per level trained for 70,000 steps each"),
         false, 0.0, {36, 18, 6}, 1000, QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000201")},
        {QStringLiteral("hnn-noisy"),
         QStringLiteral("Fig. 4.9: as hnn-random, but while exploring and training the executed action is a "
                        "random one with probability 0.2; the evaluation uses the known outcomes"),
         false, 0.2, {36, 18, 6}, 1000, QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000202")},
        {QStringLiteral("hnn-maze"),
         QStringLiteral("Figs. 4.5/4.6: one 8 x 8 maze with loops, an HNN with 64, 32 and 12 states per level "
                        "(12 soft regions at level 2, as in Fig. 4.6)"),
         true, 0.0, {64, 32, 12}, 1, QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000203")},
    };
    for (const Spec& spec : specs) {
        FWRoot root;
        NavigationWorld* world = nullptr;
        if (spec.maze) {
            auto* maze = new MazeWorld(QStringLiteral("maze"), &root);
            maze->setGeneration(8, 8, 0.15, 3);
            world = maze;
        } else {
            world = new GraphWorld(QStringLiteral("world"), &root);  // §4.6's defaults, seed 1
        }
        world->setTrainingNoise(spec.trainingNoise);
        auto* e = new HnnExperiment(spec.name, &root);
        e->setWorld(world);
        e->setExperimentType(spec.name);
        e->setDescription(spec.description);
        e->setWorlds(spec.worlds);
        e->setLevels(spec.levels);
        // A maze's larger levels have softer codes, which lose too much to
        // the message cut (docs/results-hnn.md): every term there.
        if (spec.maze) e->setMessageCutoff(0);
        save(root, dir, spec.name, spec.uid);
    }

    FWRoot root;
    auto* maze = new MazeWorld(QStringLiteral("maze"), &root);
    maze->setGeneration(6, 6, 0.15, 5);
    auto* graph = new FactorGraph(QStringLiteral("hnn"), &root);
    buildHnnGraph(*graph, maze->positionCount(), maze->actionCount(), {36, 18, 6});
    auto* trainer = new HnnTrainer(QStringLiteral("hnn trainer"), &root);
    trainer->setGraph(graph);
    trainer->setWorld(maze);
    trainer->createNodeTrainers();
    save(root, dir, QStringLiteral("hnn-maze-trainer"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000204"));
}

// The arm's angles decoded by the mean around the peak, which does not
// average two separate solutions of the inverse kinematics.
void decodeAnglesAroundThePeak(KatanaBaseModel& arm) {
    for (const auto& joint : katana::joints())
        arm.variable(QString::fromLatin1(joint.name))->setDecoder(DataVariable::Decoder::PeakMean);
}

// One arm experiment of §3.7 on `arm`: the graph of Fig. 3.20 with the
// given sizes, its EM trainer, the controller, the 200-target evaluation.
// `asWritten` keeps §3.7.3's controller literally (single-state target,
// population codes of decay 1); otherwise the controller gets the two
// measured improvements (docs/results-katana.md): a linear code for the
// target, codes of decay 0.5 and angles decoded around the peak. Rounds: EM updates one factor per round.
KatanaExperiment* addKatanaExperiment(FWRoot& root, KatanaBaseModel& arm, const KatanaGraphShape& shape,
                                      const QString& name, const QString& description, int rounds,
                                      bool asWritten = false) {
    const QString prefix = name + QLatin1Char(' ');
    const KatanaGraphParts parts = buildKatanaGraph(root, arm, shape, prefix);
    auto* controller = new KatanaController(prefix + QStringLiteral("controller"), &root);
    controller->setGraph(parts.graph);
    controller->setArm(&arm);
    if (!asWritten) {
        decodeAnglesAroundThePeak(arm);  // its variables exist once the graph is built
        controller->setTargetEncoding(KatanaController::TargetEncoding::Linear);
        controller->setAngleDecay(0.5);
    }
    auto* evaluation = new KatanaEvaluation(prefix + QStringLiteral("evaluation"), &root);
    auto* e = new KatanaExperiment(name, &root);
    e->setArm(&arm);
    e->setGraph(parts.graph);
    e->setTrainer(parts.trainer);
    e->setController(controller);
    e->setEvaluation(evaluation);
    e->setDescription(description);
    e->setTrainingRounds(rounds);
    return e;
}

void katanaExperiments(const QString& dir) {
    constexpr int rounds = 2000;  // 500 M-steps per factor
    {
        FWRoot root;
        auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
        addKatanaExperiment(root, *arm, {10, 100, 60, 11}, QStringLiteral("katana-ik"),
                            QStringLiteral("Fig. 3.20: X, Y, Z, A1-A4 at 10 states, H1 100, H2 60, "
                                           "20,000 points of reaching movements, 3000 EM rounds"),
                            3000);
        save(root, dir, QStringLiteral("katana-ik"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000301"));
    }
    {
        // Ten times the text's data: the controller's ceiling rises from
        // 91.5 % to 97 % within one bin (docs/results-katana.md).
        FWRoot root;
        auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
        addKatanaExperiment(root, *arm, {10, 60, 40, 11}, QStringLiteral("katana-ik-200k"),
                            QStringLiteral("Fig. 3.20: X, Y, Z, A1-A4 at 10 states, H1 60, H2 40, "
                                           "200,000 points of reaching movements, 2000 EM rounds"),
                            rounds)
            ->setTrainingPoints(200000);
        save(root, dir, QStringLiteral("katana-ik-200k"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000304"));
    }
    // §3.7.4's sweeps: hidden sizes 5-60 at 10 observed states, 20 observed
    // states (a second arm: its variables have 20 states), the other wiring,
    // and §3.7.3's controller as written (a third arm, decoding by the mean).
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    for (const auto& [h1, h2] : {std::pair{5, 5}, std::pair{10, 10}, std::pair{20, 15}, std::pair{30, 30},
                                 std::pair{40, 30}, std::pair{60, 40}})
        addKatanaExperiment(root, *arm, {10, h1, h2, 11}, QStringLiteral("katana-h%1-%2").arg(h1).arg(h2),
                            QStringLiteral("hidden sizes H1 %1, H2 %2; 10 observed states%3")
                                .arg(h1)
                                .arg(h2)
                                .arg(h1 == 20 ? " (Fig. 3.22, blue)" : h1 == 40 ? " (Fig. 3.22, red)" : ""),
                            rounds);
    addKatanaExperiment(root, *arm, {10, 20, 15, 11, QString::fromLatin1(separatedWiring)}, QStringLiteral("katana-separated"),
                        QStringLiteral("H1 20, H2 15; the Cartesian and the joint side meet only in H2"), rounds);
    auto* fine = new SimulatedKatana(QStringLiteral("arm 20 states"), &root);
    addKatanaExperiment(root, *fine, {20, 20, 15, 11}, QStringLiteral("katana-20-states"),
                        QStringLiteral("H1 20, H2 15; 20 observed states"), rounds);
    auto* literal = new SimulatedKatana(QStringLiteral("arm as written"), &root);
    addKatanaExperiment(root, *literal, {10, 20, 15, 11}, QStringLiteral("katana-as-written"),
                        QStringLiteral("H1 20, H2 15, 200 rounds; the controller of section 3.7.3 as written: "
                                       "single-state target, codes of decay 1, angles decoded by the mean"),
                        200, true);
    save(root, dir, QStringLiteral("katana-sweep"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000302"));

    // The experiment over a serial line, short enough for real time: the
    // arm is whatever answers on /tmp/fgc-katana (fgcontrol-katana-emulator
    // --link /tmp/fgc-katana, or a link to the real arm's port).
    FWRoot serialRoot;
    auto* serial = new SerialKatana(QStringLiteral("arm"), &serialRoot);
    serial->setDevicePath(QStringLiteral("/tmp/fgc-katana"));
    KatanaExperiment* e = addKatanaExperiment(
        serialRoot, *serial, {10, 20, 15, 11}, QStringLiteral("katana-serial"),
        QStringLiteral("katana-ik over a serial line: 500 points of reaching movements, 40 EM rounds"), 40);
    e->setTrainingPoints(500);
    e->evaluation()->setTargetCount(20);
    save(serialRoot, dir, QStringLiteral("katana-serial"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000303"));
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::cerr << "usage: fgc-make-examples OUTDIR\n";
        return 2;
    }
    try {
        const QString dir = QString::fromLocal8Bit(argv[1]);
        sprinkler(dir);
        populationCodeSum(dir);
        grid(dir);
        pendulumExperiments(dir);
        hnnExperiments(dir);
        katanaExperiments(dir);
        energyCodingPendulumExperiments(dir);
    } catch (const FWError& e) {
        std::cerr << "fgc-make-examples: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
