// The controllers and the evaluation protocol of src/control: the
// factor-graph controller on hand-made factors, its fallbacks, the PID
// baseline on the simulator, the protocol's seeded targets and final-second
// window, the experiment's round trip through the setup file, and the
// messages for broken setups.
#include "control/PendulumController.h"
#include "control/PendulumEvaluation.h"
#include "control/PendulumExperiment.h"
#include "control/PidController.h"
#include "datasources/DataVariable.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "support/EmulatorProcess.h"
#include "support/ScriptedPendulum.h"
#include "trainers/CountingTrainer.h"
#include "trainers/GraphTrainer.h"

#include <QJsonArray>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <numeric>
#include <string>
#include <thread>

namespace {

// A: 4 angle states (centres 45, 135, 225, 315), S: 2, M: 3 (-1, 0, 1),
// A+1: 4; one factor P(A, A+1, S, M) filled by hand.
struct HandMade {
    FWRoot root;
    SimulatedPendulum* pendulum = nullptr;
    FactorGraph* graph = nullptr;
    FactorNode* factor = nullptr;
    PendulumController* controller = nullptr;
    DataVariable* M = nullptr;

    explicit HandMade(double floor = 0.0) {
        pendulum = new SimulatedPendulum(QStringLiteral("pendulum"), &root);
        std::vector<DataVariable*> dv = pendulum->createStandardVariables(4, 2, 3);
        M = dv[2];
        M->setDecoder(DataVariable::Decoder::Maximum);
        graph = new FactorGraph(QStringLiteral("graph"), &root);
        std::vector<VariableNode*> nodes;
        for (DataVariable* v : {dv[0], dv[3], dv[1], dv[2]}) {  // A, A+1, S, M
            VariableNode* n = graph->addVariable(v->name(), v->states());
            n->setObserved(true);
            n->setEvidenceSource(v);
            nodes.push_back(n);
        }
        factor = graph->addFactor(QStringLiteral("P"), nodes);
        // Memory order: A fastest, then A+1, S, M.
        std::vector<double> table(4 * 4 * 2 * 3, floor);
        auto at = [&](int a, int a1, int s, int m) -> double& {
            return table[static_cast<std::size_t>(a + 4 * (a1 + 4 * (s + 2 * m)))];
        };
        for (int s = 0; s < 2; ++s) {
            at(0, 1, s, 2) = 1;  // from 45 to 135: push forwards (+1)
            at(1, 0, s, 0) = 1;  // from 135 to 45: push backwards (-1)
            at(2, 2, s, 1) = 1;  // stay at 225: no torque
            // from 315 to 45 (across 0): both ways were seen, forwards more often
            at(3, 0, s, 2) = 3;
            at(3, 0, s, 0) = 1;
        }
        // From 45 to 45: every command was seen equally often -> flat.
        for (int s = 0; s < 2; ++s)
            for (int m = 0; m < 3; ++m) at(0, 0, s, m) = 1;
        factor->setTable(table);
        controller = new PendulumController(QStringLiteral("controller"), &root);
        controller->setGraph(graph);
        controller->setPendulum(pendulum);
        controller->setDefaultMotorCommand(0.5);
    }

    double command(double angle, double target, double speed = 0) {
        PendulumBaseModel::Observation seen;
        seen.angleDegrees = angle;
        seen.speedDegreesPerSecond = speed;
        return controller->chooseCommand(seen, target);
    }
};

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(PendulumController, PicksTheCommandedDirection) {
    HandMade h;
    EXPECT_DOUBLE_EQ(h.command(45, 135), 1.0);
    EXPECT_FALSE(h.controller->lastWasDefault());
    EXPECT_DOUBLE_EQ(h.command(135, 45), -1.0);
    EXPECT_DOUBLE_EQ(h.command(225, 225), 0.0);
    EXPECT_DOUBLE_EQ(h.command(315, 45), 1.0);  // the stronger of two
    const std::vector<double>& p = h.controller->lastMotorDistribution();
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[0], 0.25, 1e-12);
    EXPECT_NEAR(p[2], 0.75, 1e-12);
    // The speed is observed too: both speed states carry the same rows here.
    EXPECT_DOUBLE_EQ(h.command(45, 135, 100), 1.0);
}

TEST(PendulumController, DecodersOfTheMotorVariable) {
    HandMade h;
    h.M->setDecoder(DataVariable::Decoder::Mean);
    EXPECT_NEAR(h.command(315, 45), 0.75 - 0.25, 1e-12);
    h.M->setDecoder(DataVariable::Decoder::CircularMean);
    EXPECT_GT(h.command(315, 45), 0.5);  // unbiased towards the stronger response
}

TEST(PendulumController, FlatOrUnsupportedGivesTheDefault) {
    HandMade h;
    EXPECT_DOUBLE_EQ(h.command(45, 45), 0.5);  // flat: every command equally likely
    EXPECT_TRUE(h.controller->lastWasDefault());
    EXPECT_TRUE(h.controller->lastMotorDistribution().size() == 3u);
    EXPECT_DOUBLE_EQ(h.command(45, 315), 0.5);  // never seen: no support at all
    EXPECT_TRUE(h.controller->lastWasDefault());
    EXPECT_TRUE(h.controller->lastMotorDistribution().empty() ||
                *std::max_element(h.controller->lastMotorDistribution().begin(),
                                  h.controller->lastMotorDistribution().end()) == 0);
    // Towards the target: |default| with the sign of the shortest way.
    h.controller->setDefaultTowardsTarget(true);
    EXPECT_DOUBLE_EQ(h.command(45, 315), -0.5);
    EXPECT_DOUBLE_EQ(h.command(225, 315), 0.5);
    h.controller->setDefaultMotorCommand(-1);
    EXPECT_DOUBLE_EQ(h.command(225, 315), 1.0);
}

TEST(PendulumController, EvidenceTestCatchesLowerBoundedTables) {
    // As after EM: every entry at least 1e-9, so an unseen (A, A+1, S) gives
    // a distribution that is neither zero nor flat.
    HandMade h(1e-9);
    std::vector<double> table = h.factor->table();
    for (int speed = 0; speed < 2; ++speed)
        table[static_cast<std::size_t>(0 + 4 * (3 + 4 * (speed + 2 * 2)))] = 2e-9;  // a trace of "forwards" at 45 -> 315
    h.factor->setTable(table);
    EXPECT_DOUBLE_EQ(h.command(45, 315), 1.0);  // without the test: decoded from noise
    EXPECT_FALSE(h.controller->lastWasDefault());
    h.controller->setMinimumEvidenceProbability(1e-4);
    h.controller->resetPolicy();
    EXPECT_DOUBLE_EQ(h.command(45, 315), 0.5);
    EXPECT_TRUE(h.controller->lastWasDefault());
    EXPECT_LT(h.controller->lastEvidenceProbability(), 1e-6);
    // Seen evidence passes: p(A=45, A+1=135, S) = 1 / total mass.
    EXPECT_DOUBLE_EQ(h.command(45, 135), 1.0);
    const double total = std::accumulate(table.begin(), table.end(), 0.0);
    EXPECT_NEAR(h.controller->lastEvidenceProbability(), (1.0 + 2e-9) / total, 1e-9);
}

TEST(PidController, HoldsATargetOnTheSimulator) {
    for (double torque : {0.15, 0.6}) {
        FWRoot root;
        auto* p = new SimulatedPendulum(QStringLiteral("pendulum"), &root);
        p->setMotorTorque(torque);
        p->setViscousFriction(torque > 0.3 ? 0.1 : 0.008);
        PidController pid;
        p->setState(0, 0);
        for (double target : {90.0, 200.0, 300.0}) {
            double worst = 0;
            for (int k = 0; k < 160; ++k) {  // 8 s
                p->setMotorCommand(pid.chooseCommand(p->currentObservation(), target));
                p->step();
                if (k >= 120) worst = std::max(worst, std::abs(angleDifferenceDegrees(p->angleDegrees(), target)));
            }
            EXPECT_LT(worst, 3.0) << "torque " << torque << " target " << target;
        }
    }
}

TEST(PendulumEvaluation, TargetsAreFixedBySeed) {
    PendulumEvaluation a, b;
    a.setTargetCount(50);
    b.setTargetCount(50);
    EXPECT_EQ(a.targetSequence(), b.targetSequence());
    for (double t : a.targetSequence()) {
        EXPECT_GE(t, 0.0);
        EXPECT_LT(t, 360.0);
    }
    b.setTargetSeed(a.targetSeed() + 1);
    EXPECT_NE(a.targetSequence(), b.targetSequence());
    // A shorter run uses the first targets of the same sequence.
    PendulumEvaluation c;
    c.setTargetCount(10);
    const std::vector<double> all = a.targetSequence(), first = c.targetSequence();
    EXPECT_TRUE(std::equal(first.begin(), first.end(), all.begin()));
}

TEST(PendulumEvaluation, DeviationIsMeasuredOverTheFinalSecond) {
    FWRoot root;
    auto* p = new SimulatedPendulum(QStringLiteral("pendulum"), &root);
    PidController pid;
    PendulumEvaluation e;
    e.setTargetCount(6);
    const PendulumEvaluation::Result r = e.run(*p, pid);
    const std::size_t perTarget = 50, window = 20;  // 2.5 s and 1 s of 50 ms steps
    ASSERT_EQ(r.deviations.size(), 6 * perTarget);
    ASSERT_EQ(r.intervalDeviations.size(), 6u);
    double total = 0;
    for (std::size_t t = 0; t < 6; ++t) {
        double sum = 0;
        for (std::size_t k = perTarget - window; k < perTarget; ++k) sum += r.deviations[t * perTarget + k];
        EXPECT_NEAR(r.intervalDeviations[t], sum / window, 1e-9);
        EXPECT_DOUBLE_EQ(r.targets[t * perTarget], e.targetSequence()[t]);
        total += r.intervalDeviations[t];
    }
    EXPECT_NEAR(r.averageDeviationDegrees, total / 6, 1e-9);
    EXPECT_NEAR(r.seconds.back(), 6 * 2.5, 1e-9);
    // The first steps after a new target are far off; the window is not.
    EXPECT_GT(r.deviations[perTarget], r.intervalDeviations[1]);
}

namespace {

// Remembers every observation it is asked about; a constant command.
struct RecordingPolicy : PendulumPolicy {
    std::vector<double> seenAngles;
    double chooseCommand(const PendulumBaseModel::Observation& observation, double) override {
        seenAngles.push_back(observation.angleDegrees);
        return 0.25;
    }
};

std::set<int> stepsFromTo(int first, int last) {
    std::set<int> steps;
    for (int k = first; k <= last; ++k) steps.insert(k);
    return steps;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// A device that misses a few steps (fewer than PendulumDeviceWatch
// tolerates): those steps enter no metric, and the policy never steers on
// their frozen readings.
TEST(PendulumEvaluation, StepsWithoutAnObservationEnterNoMetric) {
    ScriptedPendulum p;
    p.unobserved = {5, 6, 7, 45, 46};  // 45, 46: in the final second of target 1
    RecordingPolicy policy;
    PendulumEvaluation e;
    e.setTargetCount(2);
    const PendulumEvaluation::Result r = e.run(p, policy);
    const std::size_t perTarget = 50;
    EXPECT_EQ(r.deviations.size(), 2 * perTarget - 5);
    EXPECT_EQ(r.angles.size(), r.deviations.size());
    EXPECT_EQ(r.seconds.size(), r.deviations.size());
    for (double a : r.angles) EXPECT_NE(a, ScriptedPendulum::frozenMarker);
    for (double a : policy.seenAngles) EXPECT_NE(a, ScriptedPendulum::frozenMarker);
    // Asked once per step that follows an observed one (the first step
    // follows the start): 100 steps, 5 of them after a missed one.
    EXPECT_EQ(policy.seenAngles.size(), 2 * perTarget - 5);
    // Each interval averages the observed steps of its final second (steps
    // 31..50 and 81..100, 1-based).
    ASSERT_EQ(r.intervalDeviations.size(), 2u);
    for (int t = 0; t < 2; ++t) {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < r.seconds.size(); ++i) {
            const long k = std::lround(r.seconds[i] / 0.05);
            if (k > t * 50 + 30 && k <= t * 50 + 50) {
                sum += r.deviations[i];
                ++n;
            }
        }
        EXPECT_EQ(n, t == 0 ? 18 : 20);
        EXPECT_NEAR(r.intervalDeviations[static_cast<std::size_t>(t)], sum / n, 1e-12);
    }
    EXPECT_NEAR(r.averageDeviationDegrees, (r.intervalDeviations[0] + r.intervalDeviations[1]) / 2, 1e-12);
}

TEST(PendulumEvaluation, ADeadDeviceStopsItWithAnError) {
    ScriptedPendulum p;
    p.setRecording(true);
    for (int i = 0; i < 10; ++i) p.step();
    const int trace = p.recordedSteps();
    p.unobserved = stepsFromTo(p.steps() + 70, 100000);
    RecordingPolicy policy;
    PendulumEvaluation e;
    e.setTargetCount(4);
    const std::string m = messageOf([&] { e.run(p, policy); });
    // Evaluation step 70 is the first missed, the 6th in a row (75) ends it.
    EXPECT_TRUE(has(m, "evaluation stopped at step 75 of 200, ")) << m;
    EXPECT_TRUE(has(m, " s into the phase: no data (scripted)")) << m;
    EXPECT_EQ(p.recordedSteps(), trace);
    EXPECT_TRUE(p.isRecording());
    EXPECT_EQ(p.motorCommand(), 0.0);
    // Disconnected: at once, and the next run does not start.
    ScriptedPendulum q;
    q.disconnectAt = 30;
    const std::string gone = messageOf([&] { e.run(q, policy); });
    EXPECT_TRUE(has(gone, "evaluation stopped at step 30 of 200, ")) << gone;
    EXPECT_TRUE(has(gone, "disconnected (scripted)")) << gone;
    const std::string again = messageOf([&] { e.run(q, policy); });
    EXPECT_TRUE(has(again, "disconnected (scripted)")) << again;
}

namespace {

// A small single-factor experiment like examples/pendulum-a, on a new
// simulated pendulum unless one (a child of root) is given.
PendulumExperiment* smallExperiment(FWRoot& root, PendulumBaseModel* pendulum = nullptr) {
    if (!pendulum) {
        auto* sim = new SimulatedPendulum(QStringLiteral("pendulum"), &root);
        sim->setMotorTorque(0.6);
        sim->setViscousFriction(0.1);
        pendulum = sim;
    }
    pendulum->setMaximumSpeed(350);
    pendulum->setExplorationSeed(3);
    std::vector<DataVariable*> dv = pendulum->createStandardVariables(12, 9, 13);
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    std::vector<VariableNode*> nodes;
    for (DataVariable* v : {dv[0], dv[3], dv[1], dv[2]}) {
        VariableNode* n = g->addVariable(v->name(), v->states());
        n->setObserved(true);
        n->setEvidenceSource(v);
        nodes.push_back(n);
    }
    FactorNode* f = g->addFactor(QStringLiteral("P(A,A+1,S,M)"), nodes);
    auto* trainer = new GraphTrainer(QStringLiteral("trainer"), &root);
    trainer->setGraph(g);
    trainer->setDataModel(pendulum);
    (new CountingTrainer(QStringLiteral("counting"), trainer))->setFactor(f);
    auto* controller = new PendulumController(QStringLiteral("controller"), &root);
    controller->setGraph(g);
    controller->setPendulum(pendulum);
    controller->setDefaultMotorCommand(1.0);
    controller->setMinimumEvidenceProbability(1e-7);
    auto* evaluation = new PendulumEvaluation(QStringLiteral("evaluation"), &root);
    evaluation->setTargetCount(4);
    auto* e = new PendulumExperiment(QStringLiteral("small"), &root);
    e->setPendulum(pendulum);
    e->setGraph(g);
    e->setTrainer(trainer);
    e->setController(controller);
    e->setPid(new PidController(QStringLiteral("PID"), &root));
    e->setEvaluation(evaluation);
    e->setExperimentType(QStringLiteral("single-factor"));
    e->setTrainingPoints(2000);
    e->setCpdOutputVariable(QStringLiteral("M"));
    return e;
}

}  // namespace

TEST(PendulumExperiment, RoundTripThroughTheSetupFile) {
    FWRoot root;
    PendulumExperiment* e = smallExperiment(root);
    const QByteArray xml = FWSetupFile::toXml(root);
    const QByteArray data = FWSetupFile::toData(root);
    std::unique_ptr<FWRoot> copy = FWSetupFile::fromXml(xml, QStringLiteral("small.xml"));
    FWSetupFile::dataFromBytes(*copy, data, QStringLiteral("small.data"));
    EXPECT_EQ(FWSetupFile::toXml(*copy), xml);
    auto* f = dynamic_cast<PendulumExperiment*>(copy->findByName(QStringLiteral("small")));
    ASSERT_NE(f, nullptr);
    ASSERT_NE(f->controller(), nullptr);
    ASSERT_NE(f->pid(), nullptr);
    ASSERT_NE(f->evaluation(), nullptr);
    EXPECT_EQ(f->experimentType(), QStringLiteral("single-factor"));
    EXPECT_EQ(f->trainingPoints(), 2000);
    EXPECT_EQ(f->cpdOutputVariable(), QStringLiteral("M"));
    EXPECT_EQ(f->evaluation()->targetCount(), 4);
    EXPECT_DOUBLE_EQ(f->controller()->defaultMotorCommand(), 1.0);
    EXPECT_DOUBLE_EQ(f->controller()->minimumEvidenceProbability(), 1e-7);
    EXPECT_EQ(f->controller()->graph(), f->graph());
    EXPECT_EQ(f->controller()->pendulum(), f->pendulum());
    EXPECT_NO_THROW(f->validate());

    // Both run the same way: the same exploration, training and targets.
    e->run();
    f->run();
    const double d = e->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble();
    EXPECT_GT(d, 0.0);
    EXPECT_NEAR(f->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble(), d, 1e-9);
    EXPECT_EQ(f->metrics().value(QStringLiteral("log_likelihood_per_round")).toArray().size(), 1);
    EXPECT_EQ(e->controllerResult().deviations.size(), 4u * 50u);
    EXPECT_EQ(e->pidResult().deviations.size(), 4u * 50u);

    e->run();  // evaluates again (trained already): the same, from the same start
    EXPECT_NEAR(e->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble(), d, 1e-9);
    // Trained, it saves and reloads with the counts and runs without training again.
    const QByteArray trainedXml = FWSetupFile::toXml(root);
    std::unique_ptr<FWRoot> trained = FWSetupFile::fromXml(trainedXml, QStringLiteral("trained.xml"));
    FWSetupFile::dataFromBytes(*trained, FWSetupFile::toData(root), QStringLiteral("trained.data"));
    auto* t = dynamic_cast<PendulumExperiment*>(trained->findByName(QStringLiteral("small")));
    ASSERT_NE(t, nullptr);
    t->run();
    EXPECT_DOUBLE_EQ(t->metrics().value(QStringLiteral("training_seconds")).toDouble(), 0.0);
    EXPECT_NEAR(t->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble(), d, 1e-9);

    // The vector field of Fig. 3.6.
    const std::vector<PendulumExperiment::FieldSample> field = e->vectorField(6);
    ASSERT_EQ(field.size(), 36u);
    EXPECT_DOUBLE_EQ(field[0].angleDegrees, 30.0);
    EXPECT_DOUBLE_EQ(field[1].targetDegrees, 90.0);
    for (const auto& s : field) EXPECT_LE(std::abs(s.command), 1.0);
}

TEST(PendulumExperiment, ConnectsASerialPendulumOnDemand) {
    FWRoot root;
    auto* serial = new SerialPendulum(QStringLiteral("serial"), &root);
    PendulumExperiment* e = smallExperiment(root, serial);
    // A missing device: the error names it.
    serial->setDevicePath(QStringLiteral("/nonexistent/ttyFGC"));
    const std::string missing = messageOf([&] { e->run(); });
    EXPECT_NE(missing.find("/nonexistent/ttyFGC"), std::string::npos) << missing;
    EXPECT_FALSE(serial->isOpen());
    // A pseudo-terminal that sends nothing: the experiment connects, then
    // exploration gives up on the silent device and says why.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_TRUE(::grantpt(master) == 0 && ::unlockpt(master) == 0);
    serial->setDevicePath(QString::fromLocal8Bit(::ptsname(master)));
    std::vector<QString> log;
    const std::string silent = messageOf([&] { e->run([&](const QString& line) { log.push_back(line); }); });
    EXPECT_TRUE(serial->isOpen());
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.front(), QStringLiteral("connecting to 'serial'"));
    EXPECT_NE(silent.find("exploration stopped at step"), std::string::npos) << silent;
    EXPECT_NE(silent.find("(0 of "), std::string::npos) << silent;
    EXPECT_NE(silent.find("no data for"), std::string::npos) << silent;
    serial->disconnectDevice();
    EXPECT_FALSE(serial->isOpen());
    ::close(master);
}

TEST(PendulumExperiment, ClearMessagesForBrokenSetups) {
    {
        PendulumController c;
        EXPECT_NE(messageOf([&] { c.validate(); }).find("no factor graph is linked"), std::string::npos);
    }
    {
        FWRoot root;
        PendulumExperiment* e = smallExperiment(root);
        e->controller()->setAngleVariable(QStringLiteral("angle"));
        const std::string m = messageOf([&] { e->validate(); });
        EXPECT_NE(m.find("the pendulum has no data variable 'angle'"), std::string::npos) << m;
        EXPECT_NE(messageOf([&] { e->run(); }).find("no data variable 'angle'"), std::string::npos);
    }
    {
        FWRoot root;
        PendulumExperiment* e = smallExperiment(root);
        e->pendulum()->addVariable(QStringLiteral("S+1"), QStringLiteral("speed"), 9, -350, 350, false, 4);
        e->controller()->setFutureSpeedVariable(QStringLiteral("S+1"));
        const std::string m = messageOf([&] { e->validate(); });
        EXPECT_NE(m.find("no variable node of the graph is linked to data variable 'S+1'"), std::string::npos) << m;
    }
    {
        FWRoot root;
        PendulumExperiment* e = smallExperiment(root);
        e->setTrainer(nullptr);
        EXPECT_NE(messageOf([&] { e->run(); }).find("no graph trainer is linked"), std::string::npos);
        e = smallExperiment(root);
        e->setEvaluation(nullptr);
        EXPECT_NE(messageOf([&] { e->run(); }).find("no evaluation protocol is linked"), std::string::npos);
        e = smallExperiment(root);
        e->controller()->setPendulum(nullptr);
        EXPECT_NE(messageOf([&] { e->run(); }).find("no pendulum is linked"), std::string::npos);
    }
    {
        FWRoot root;
        PendulumExperiment* e = smallExperiment(root);
        e->setCpdOutputVariable(QStringLiteral("Motor"));
        e->setTrainingPoints(300);
        e->evaluation()->setTargetCount(1);
        const std::string m = messageOf([&] { e->run(); });
        EXPECT_NE(m.find("no variable node is linked to the CPD output variable 'Motor'"), std::string::npos) << m;
    }
}

namespace {

const std::string emulator = FGC_PENDULUM_EMULATOR;

// A serial pendulum on the emulator, connected and streaming.
bool connectToEmulator(SerialPendulum& serial, const EmulatorProcess& device) {
    if (device.device().empty()) return false;
    serial.setDevicePath(QString::fromStdString(device.device()));
    serial.open();
    return serial.waitForObservation(5000);
}

}  // namespace

// The hostile user's case: the device stalls in the middle of an
// evaluation. The run stops with an error naming the stall, not with the
// frozen readings as a result; the trace recorded before stays.
// Every setter of the control classes refuses a bad value at once with one
// line naming the object and the parameter; the object keeps its value.
TEST(ControlParameters, SettersRefuseBadValuesAtOnceNamingTheObject) {
    FWRoot root;
    auto* controller = new PendulumController(QStringLiteral("controller"), &root);
    auto* pid = new PidController(QStringLiteral("PID"), &root);
    auto* evaluation = new PendulumEvaluation(QStringLiteral("evaluation"), &root);
    auto* experiment = new PendulumExperiment(QStringLiteral("experiment"), &root);
    auto* graph = new FactorGraph(QStringLiteral("graph"), &root);
    struct Case {
        FWSerializable* object;
        const char* parameter;
        std::function<void()> set;
    };
    const double nan = std::nan("");
    const Case cases[] = {
        {controller, "angleVariable", [&] { controller->setAngleVariable(QString()); }},
        {controller, "speedVariable", [&] { controller->setSpeedVariable(QString()); }},
        {controller, "motorVariable", [&] { controller->setMotorVariable(QString()); }},
        {controller, "futureAngleVariable", [&] { controller->setFutureAngleVariable(QString()); }},
        {controller, "targetSpeed", [&] { controller->setTargetSpeed(nan); }},
        {controller, "defaultMotorCommand", [&] { controller->setDefaultMotorCommand(1.5); }},
        {controller, "flatTolerance", [&] { controller->setFlatTolerance(-1e-9); }},
        {controller, "minimumEvidenceProbability", [&] { controller->setMinimumEvidenceProbability(2); }},
        {pid, "proportionalGain", [&] { pid->setProportionalGain(-0.1); }},
        {pid, "integralGain", [&] { pid->setIntegralGain(nan); }},
        {pid, "derivativeGain", [&] { pid->setDerivativeGain(1000); }},
        {pid, "stepSeconds", [&] { pid->setStepSeconds(0); }},
        {evaluation, "targetCount", [&] { evaluation->setTargetCount(0); }},
        {evaluation, "intervalSeconds", [&] { evaluation->setIntervalSeconds(0.01); }},
        {evaluation, "finalWindowSeconds", [&] { evaluation->setFinalWindowSeconds(nan); }},
        {experiment, "trainingPoints", [&] { experiment->setTrainingPoints(0); }},
        {experiment, "trainingRounds", [&] { experiment->setTrainingRounds(-1); }},
        {experiment, "controller", [&] { experiment->setConnectedSerializable(QStringLiteral("controller"), graph); }},
    };
    for (const Case& c : cases) {
        const std::string m = messageOf(c.set);
        const std::string object =
            "object " + std::to_string(c.object->id()) + " (" + c.object->getType().toStdString() + ")";
        EXPECT_NE(m.find(object), std::string::npos) << m;
        EXPECT_NE(m.find("parameter '" + std::string(c.parameter) + "'"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    const PendulumController freshController;
    const PidController freshPid;
    const PendulumEvaluation freshEvaluation;
    EXPECT_EQ(controller->angleVariable(), freshController.angleVariable());
    EXPECT_EQ(controller->defaultMotorCommand(), freshController.defaultMotorCommand());
    EXPECT_EQ(pid->stepSeconds(), freshPid.stepSeconds());
    EXPECT_EQ(evaluation->targetSequence(), freshEvaluation.targetSequence());
    EXPECT_EQ(experiment->controller(), nullptr);
    // The optional future speed may be empty, and the links take their types.
    controller->setFutureSpeedVariable(QString());
    controller->setGraph(graph);
    experiment->setController(controller);
    EXPECT_EQ(experiment->controller(), controller);
}

// A setup file with a value a setter refuses does not load: one line with
// the file, the object and the parameter.
TEST(ControlParameters, ABadValueInASetupFileIsOneClearLine) {
    FWRoot root;
    auto* controller = new PendulumController(QStringLiteral("controller"), &root);
    auto* evaluation = new PendulumEvaluation(QStringLiteral("evaluation"), &root);
    const QString xml = QString::fromUtf8(FWSetupFile::toXml(root));
    auto loadWith = [&](const QString& from, const QString& to) {
        EXPECT_TRUE(xml.contains(from)) << from.toStdString();
        QString broken = xml;
        broken.replace(from, to);
        return messageOf([&] { FWSetupFile::fromXml(broken.toUtf8(), "bad.xml"); });
    };
    std::string m = loadWith(QStringLiteral("<string name=\"angleVariable\">A</string>"),
                             QStringLiteral("<string name=\"angleVariable\"></string>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("object " + std::to_string(controller->id()) + " (PendulumController)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'angleVariable'"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;

    m = loadWith(QStringLiteral("<double name=\"targetSpeed\">0</double>"),
                 QStringLiteral("<double name=\"targetSpeed\">nan</double>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("parameter 'targetSpeed'"), std::string::npos) << m;

    m = loadWith(QStringLiteral("<int name=\"targetCount\">500</int>"),
                 QStringLiteral("<int name=\"targetCount\">0</int>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("object " + std::to_string(evaluation->id()) + " (PendulumEvaluation)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'targetCount'"), std::string::npos) << m;
}

TEST(SerialEvaluation, AStallMidEvaluationStopsItAndKeepsTheTrace) {
    EmulatorProcess device(emulator, {});
    SerialPendulum serial;
    serial.setStallTimeoutMilliseconds(100);
    ASSERT_TRUE(connectToEmulator(serial, device)) << serial.status().toStdString();
    serial.setRecording(true);
    for (int i = 0; i < 10; ++i) serial.step();
    serial.setRecording(false);
    const int trace = serial.recordedSteps();
    ASSERT_GT(trace, 0);

    PidController pid;
    PendulumEvaluation evaluation;
    evaluation.setTargetCount(4);  // 10 s when nothing stops it
    int targetsDone = 0;
    // After the first target the device stops sending (frozen, not gone).
    const std::string m = messageOf([&] {
        evaluation.run(serial, pid, [&](int target, int) {
            targetsDone = target;
            if (target == 1) device.freeze();
        });
    });
    device.thaw();
    EXPECT_EQ(targetsDone, 1) << m;
    EXPECT_TRUE(has(m, "evaluation stopped at step ")) << m;
    EXPECT_TRUE(has(m, " of 200, ")) << m;
    EXPECT_TRUE(has(m, " s into the phase: no data for ")) << m;
    EXPECT_TRUE(has(m, "SerialPendulum")) << m;
    // Past the first target (50 steps), a few steps into the stall.
    const std::size_t at = m.find("stopped at step ");
    ASSERT_NE(at, std::string::npos) << m;
    const int step = std::atoi(m.c_str() + at + 16);
    EXPECT_GT(step, 50) << m;
    EXPECT_LT(step, 200) << m;
    EXPECT_EQ(serial.recordedSteps(), trace);
    EXPECT_EQ(serial.motorCommand(), 0.0);
    EXPECT_TRUE(serial.isOpen());
}

// The device vanishes (the emulator ends) while the experiment evaluates
// the controller: the run stops with "disconnected", names the phase, sets
// no metric and keeps the explored trace.
TEST(SerialExperiment, TheDeviceVanishingMidEvaluationStopsTheRun) {
    EmulatorProcess device(emulator, {});
    ASSERT_FALSE(device.device().empty());
    FWRoot root;
    auto* serial = new SerialPendulum(QStringLiteral("serial"), &root);
    serial->setDevicePath(QString::fromStdString(device.device()));
    PendulumExperiment* e = smallExperiment(root, serial);
    e->setTrainingPoints(40);  // 2.2 s of exploration
    e->evaluation()->setTargetCount(8);  // 20 s of evaluation when nothing stops it
    std::thread unplug;
    const std::string m = messageOf([&] {
        e->run([&](const QString& line) {
            // A second into the evaluation, the device disappears.
            if (line.startsWith(QStringLiteral("evaluating the controller")) && !unplug.joinable())
                unplug = std::thread([&] {
                    std::this_thread::sleep_for(std::chrono::seconds(1));
                    device.end();
                });
        });
    });
    if (unplug.joinable()) unplug.join();
    EXPECT_TRUE(has(m, "evaluation of the controller stopped at step ")) << m;
    EXPECT_TRUE(has(m, " of 400, ")) << m;
    EXPECT_TRUE(has(m, "disconnected")) << m;
    EXPECT_TRUE(e->metrics().isEmpty());
    EXPECT_GE(serial->recordedSteps(), 40 + serial->maxTimeShift());
    EXPECT_FALSE(serial->isOpen());
}

// Experiment (f) reported the same deviation, 14.19°, for the mapping-node
// model on the normal and on the 4 g pendulum. Each of the example's
// experiments must run its own model on its own pendulum: the shortened
// example's two mapping experiments train different tables and evaluate on
// different trajectories, so their commands and deviations differ.
TEST(PendulumExperiment, TheTwoMappingExperimentsOfFRunTheirOwnModelsOnTheirOwnPendulums) {
    const QString example = QStringLiteral(FGC_EXAMPLES "/pendulum-f.xml");
    std::unique_ptr<FWRoot> root = FWSetupFile::load(example, FWSetupFile::dataPathFor(example));
    auto* normal = dynamic_cast<PendulumExperiment*>(root->findByName(QStringLiteral("pendulum-f-mapping")));
    auto* high = dynamic_cast<PendulumExperiment*>(root->findByName(QStringLiteral("pendulum-f-mapping-high-gravity")));
    ASSERT_NE(normal, nullptr);
    ASSERT_NE(high, nullptr);
    for (PendulumExperiment* e : {normal, high}) {
        e->setTrainingPoints(1500);
        e->setTrainingRounds(10);
        e->evaluation()->setTargetCount(6);
        e->setPid(nullptr);
    }
    // Nothing is shared between the two.
    EXPECT_NE(normal->pendulum(), high->pendulum());
    EXPECT_NE(normal->graph(), high->graph());
    EXPECT_NE(normal->controller(), high->controller());
    EXPECT_EQ(normal->controller()->graph(), normal->graph());
    EXPECT_EQ(high->controller()->graph(), high->graph());
    EXPECT_EQ(normal->controller()->pendulum(), normal->pendulum());
    EXPECT_EQ(high->controller()->pendulum(), high->pendulum());
    auto* normalPendulum = dynamic_cast<SimulatedPendulum*>(normal->pendulum());
    auto* highPendulum = dynamic_cast<SimulatedPendulum*>(high->pendulum());
    ASSERT_TRUE(normalPendulum && highPendulum);
    EXPECT_GT(highPendulum->gravity(), 3 * normalPendulum->gravity());

    normal->run();
    high->run();
    std::vector<std::vector<double>> normalTables, highTables;
    for (FactorNode* f : normal->graph()->factors()) normalTables.push_back(f->table());
    for (FactorNode* f : high->graph()->factors()) highTables.push_back(f->table());
    EXPECT_NE(normalTables, highTables);
    const PendulumEvaluation::Result& a = normal->controllerResult();
    const PendulumEvaluation::Result& b = high->controllerResult();
    ASSERT_EQ(a.angles.size(), b.angles.size());  // the same protocol and targets ...
    EXPECT_EQ(a.targets, b.targets);
    EXPECT_NE(a.angles, b.angles);                // ... on two different pendulums
    EXPECT_NE(a.commands, b.commands);
    EXPECT_NE(a.averageDeviationDegrees, b.averageDeviationDegrees);
}

// An evaluation must not depend on what ran before it on the same objects:
// the same trained model, evaluated right after training, evaluated again,
// and evaluated on a freshly loaded copy, takes the same decisions to the
// last bit. (The simulated pendulum's clock once carried over from the
// exploration and the previous evaluation, and the sub-step rounding it
// brought was enough to change decisions: (f)'s figures then depended on
// the order the experiments ran in.)
TEST(PendulumExperiment, AnEvaluationRunsTheSameWhateverRanBeforeIt) {
    const QString example = QStringLiteral(FGC_EXAMPLES "/pendulum-e.xml");
    std::unique_ptr<FWRoot> root = FWSetupFile::load(example, FWSetupFile::dataPathFor(example));
    auto* e = dynamic_cast<PendulumExperiment*>(root->findByName(QStringLiteral("pendulum-e")));
    ASSERT_NE(e, nullptr);
    e->setTrainingPoints(3000);
    e->setTrainingRounds(6);
    e->evaluation()->setTargetCount(12);
    e->run();  // explores, trains, evaluates the controller and the PID
    const PendulumEvaluation::Result first = e->controllerResult();
    e->run();  // the model is trained: evaluates again, after the PID's run
    const PendulumEvaluation::Result second = e->controllerResult();

    std::unique_ptr<FWRoot> copy = FWSetupFile::fromXml(FWSetupFile::toXml(*root), "copy.xml");
    FWSetupFile::dataFromBytes(*copy, FWSetupFile::toData(*root), "copy.data");
    auto* reloaded = dynamic_cast<PendulumExperiment*>(copy->findByName(QStringLiteral("pendulum-e")));
    ASSERT_NE(reloaded, nullptr);
    reloaded->run();
    const PendulumEvaluation::Result third = reloaded->controllerResult();

    ASSERT_FALSE(first.angles.empty());
    EXPECT_EQ(first.angles, second.angles);
    EXPECT_EQ(first.commands, second.commands);
    EXPECT_EQ(first.angles, third.angles);
    EXPECT_EQ(first.commands, third.commands);
    EXPECT_EQ(first.averageDeviationDegrees, third.averageDeviationDegrees);
}
