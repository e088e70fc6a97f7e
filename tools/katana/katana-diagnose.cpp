// fgc-katana-diagnose TRAINED.xml [--experiment NAME] [--targets N] [--target-seed S] [--decay D] [--iterations N]
//                     [--as-written] [--maximum | --peak-mean] [--linear-target] [--max-product] [--empirical]
// (--as-written first puts the controller back to §3.7.3's text: single-state
// target, codes of decay 1, angles decoded by the mean; the other options
// then change it)
// fgc-katana-diagnose --wiring "X,Y,H1; ..." [--hidden H1 H2] [--rounds N] [--points N] [--targets N]
//                     [--save TRAINED.xml]
// Where the factor-graph controller's error comes from, on a trained
// Katana setup (fgcontrol-cli run ... --save TRAINED.xml):
//  - "at target": the arm already at a target pose; the tip error of the
//    decision (a controller at rest there would stay; its error is the
//    model's bias at that pose);
//  - with --empirical, the same controller on the training data's own
//    frequency table over the seven discretised variables in place of the
//    graph: what a model that learnt the data perfectly would do, i.e. the
//    ceiling of any model on these variables and this data;
//  - "from home": one decision from the home pose;
//  - "quantised": the tip error of the target pose with every angle moved
//    to its bin centre (the floor the discretisation alone sets).
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaEvaluation.h"
#include "control/katana/KatanaExperiment.h"
#include "control/katana/KatanaGraphBuilder.h"
#include "trainers/GraphTrainer.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "framework/FWError.h"
#include "datasources/katana/SimulatedKatana.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <QJsonArray>
#include <QJsonObject>

#include <QCoreApplication>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// "median error M mm, mean A mm, within one bin F, stopped early S" of a
// reaching test's metrics.
std::string reachingSummary(const QJsonObject& m) {
    std::ostringstream out;
    out << "median error " << m.value("median_final_error_mm").toDouble() << " mm, mean "
        << m.value("mean_final_error_mm").toDouble() << " mm, within one bin "
        << m.value("fraction_within_one_bin").toDouble() << ", stopped early "
        << m.value("fraction_stopped_early").toDouble();
    return out.str();
}

// The controller of §3.7.3 on the empirical joint distribution of the
// arm's recorded trace: step 4's messages are the trace's frequencies of
// each angle state given the target's X, Y, Z states, weighted by the
// population codes of the other angles.
class EmpiricalPolicy : public KatanaPolicy {
public:
    EmpiricalPolicy(const KatanaBaseModel& arm, const KatanaController& controller)
        : arm_(arm), iterations_(controller.iterations()), decay_(controller.angleDecay()),
          assumedChange_(controller.assumedChangeDegrees() * 3.14159265358979323846 / 180),
          linearTarget_(controller.targetEncoding() == KatanaController::TargetEncoding::Linear) {
        const QStringList names = KatanaBaseModel::standardVariableNames();
        for (const QString& name : names) variables_.push_back(arm.variable(name));
        std::vector<int> columns;
        for (const DataVariable* v : variables_) columns.push_back(arm.columnOf(v->quantity()));
        for (int step = 0; step < arm.recordedSteps(); ++step) {
            Row row;
            for (int k = 0; k < 7; ++k) row.states[k] = variables_[k]->stateOf(arm.recorded(step, columns[k]));
            rows_[cartesianKey(row.states[0], row.states[1], row.states[2])].push_back(row);
        }
    }
    const char* policyName() const override { return "empirical table"; }
    katana::JointAngles decide(const katana::Point& target, const katana::JointAngles& current) override {
        // The rows of the target's bin (single-state code) or of the bins
        // the linear code of each coordinate touches, with its weights.
        const double cartesian[3] = {target.x, target.y, target.z};
        const bool linear = linearTarget_;
        std::vector<std::vector<double>> targetCodes;
        for (int k = 0; k < 3; ++k)
            targetCodes.push_back(variables_[k]->encode(
                cartesian[k], linear ? DataVariable::Encoding::Linear : DataVariable::Encoding::SingleState, 1));
        std::vector<std::pair<const Row*, double>> candidates;
        for (const auto& [key, rows] : rows_) {
            const double w = targetCodes[0][static_cast<std::size_t>(rows.front().states[0])] *
                             targetCodes[1][static_cast<std::size_t>(rows.front().states[1])] *
                             targetCodes[2][static_cast<std::size_t>(rows.front().states[2])];
            if (w > 0)
                for (const Row& row : rows) candidates.emplace_back(&row, w);
        }
        if (candidates.empty()) return current;  // the target's bin never occurred in the data
        katana::JointAngles assumed = current, decided = current;
        for (int iteration = 0; iteration < iterations_; ++iteration) {
            std::vector<std::vector<double>> codes(katana::jointCount);
            for (int j = 0; j < katana::jointCount; ++j)
                codes[j] = variables_[3 + j]->encode(assumed[j], DataVariable::Encoding::PopulationCode, decay_);
            katana::JointAngles result = assumed;
            for (int j = 0; j < katana::jointCount; ++j) {
                // The message to angle j: the code of every other angle, not its own.
                std::vector<double> message(static_cast<std::size_t>(variables_[3 + j]->states()), 0.0);
                for (const auto& [row, targetWeight] : candidates) {
                    double weight = targetWeight;
                    for (int i = 0; i < katana::jointCount; ++i)
                        if (i != j) weight *= codes[i][static_cast<std::size_t>(row->states[3 + i])];
                    message[static_cast<std::size_t>(row->states[3 + j])] += weight;
                }
                result[j] = variables_[3 + j]->decode(message);
            }
            decided = katana::clampToRanges(result);
            const double change = katana::largestChange(assumed, decided);
            assumed = change <= assumedChange_ ? decided : katana::interpolate(assumed, decided, assumedChange_ / change);
        }
        return decided;
    }

private:
    struct Row {
        int states[7];
    };
    static int cartesianKey(int x, int y, int z) { return (x * 1000 + y) * 1000 + z; }
    const KatanaBaseModel& arm_;
    std::vector<const DataVariable*> variables_;
    std::map<int, std::vector<Row>> rows_;
    int iterations_;
    double decay_, assumedChange_;
    bool linearTarget_;
};
}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    QString experimentName, wiring, savePath;
    int hidden1 = 20, hidden2 = 15, rounds = 200, points = 20000;
    int targets = 200, iterations = 0;
    qint64 targetSeed = 0;
    double decay = 0;
    bool asWritten = false, maximum = false, peakMean = false, linearTarget = false, maxProduct = false, empirical = false;
    QStringList positional;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == "--experiment" && i + 1 < args.size()) experimentName = args[++i];
        else if (args[i] == "--targets" && i + 1 < args.size()) targets = args[++i].toInt();
        else if (args[i] == "--target-seed" && i + 1 < args.size()) targetSeed = args[++i].toLongLong();
        else if (args[i] == "--decay" && i + 1 < args.size()) decay = args[++i].toDouble();
        else if (args[i] == "--iterations" && i + 1 < args.size()) iterations = args[++i].toInt();
        else if (args[i] == "--maximum") maximum = true;
        else if (args[i] == "--peak-mean") peakMean = true;
        else if (args[i] == "--as-written") asWritten = true;
        else if (args[i] == "--linear-target") linearTarget = true;
        else if (args[i] == "--empirical") empirical = true;
        else if (args[i] == "--max-product") maxProduct = true;
        else if (args[i] == "--wiring" && i + 1 < args.size()) wiring = args[++i];
        else if (args[i] == "--rounds" && i + 1 < args.size()) rounds = args[++i].toInt();
        else if (args[i] == "--save" && i + 1 < args.size()) savePath = args[++i];
        else if (args[i] == "--points" && i + 1 < args.size()) points = args[++i].toInt();
        else if (args[i] == "--hidden" && i + 2 < args.size()) {
            hidden1 = args[++i].toInt();
            hidden2 = args[++i].toInt();
        }
        else positional << args[i];
    }
    if (positional.size() != (wiring.isEmpty() ? 1 : 0) || targets < 1) {
        std::cerr << "usage: fgc-katana-diagnose TRAINED.xml [--experiment NAME] [--targets N] [--target-seed S] [--decay D]\n"
                     "                           [--iterations N] [--as-written] [--maximum | --peak-mean] [--linear-target]\n"
                     "                           [--max-product]\n"
                     "                           [--empirical]\n"
                     "       fgc-katana-diagnose --wiring W [--hidden H1 H2] [--rounds N] [--points N] [--targets N]\n"
                     "                           [--save TRAINED.xml]\n";
        return 2;
    }
    try {
        std::unique_ptr<FWRoot> root;
        if (wiring.isEmpty()) {
            root = FWSetupFile::open(positional[0]).root;
        } else {
            root = std::make_unique<FWRoot>();
            auto* arm = new SimulatedKatana(QStringLiteral("arm"), root.get());
            const KatanaGraphParts parts = buildKatanaGraph(*root, *arm, {10, hidden1, hidden2, 11, wiring});
            auto* c = new KatanaController(QStringLiteral("controller"), root.get());
            c->setGraph(parts.graph);
            c->setArm(arm);
            auto* x = new KatanaExperiment(QStringLiteral("experiment"), root.get());
            x->setArm(arm);
            x->setGraph(parts.graph);
            x->setTrainer(parts.trainer);
            x->setController(c);
            x->setEvaluation(new KatanaEvaluation(QStringLiteral("evaluation"), root.get()));
            x->evaluation()->setTargetCount(targets);
            x->setTrainingRounds(rounds);
            x->setTrainingPoints(points);
            x->setRunBaseline(false);
            x->run();
            const QJsonObject m = x->metrics();
            std::cout << "wiring " << wiring.toStdString() << ", H1 " << hidden1 << ", H2 " << hidden2 << ", "
                      << points << " points, " << rounds << " rounds: log-likelihood "
                      << m.value("log_likelihood_per_round").toArray().last().toDouble() << "; "
                      << reachingSummary(m) << "\n";
            if (!savePath.isEmpty()) FWSetupFile::save(*root, savePath, FWSetupFile::dataPathFor(savePath));
        }
        KatanaExperiment* e = nullptr;
        for (FWSerializable* o : root->findByType(QStringLiteral("KatanaExperiment")))
            if (experimentName.isEmpty() || o->name() == experimentName) e = static_cast<KatanaExperiment*>(o);
        if (!e) throw FWError("no such Katana experiment");
        KatanaController& controller = *e->controller();
        KatanaBaseModel& arm = *e->arm();
        if (asWritten) {
            controller.setTargetEncoding(KatanaController::TargetEncoding::SingleState);
            controller.setAngleDecay(1);
            for (int j = 0; j < katana::jointCount; ++j)
                arm.variable(QString::fromLatin1(katana::joints()[j].name))->setDecoder(DataVariable::Decoder::Mean);
        }
        if (decay > 0) controller.setAngleDecay(decay);
        if (iterations > 0) controller.setIterations(iterations);
        if (maximum || peakMean)
            for (int j = 0; j < katana::jointCount; ++j)
                arm.variable(QString::fromLatin1(katana::joints()[j].name))
                    ->setDecoder(maximum ? DataVariable::Decoder::Maximum : DataVariable::Decoder::PeakMean);
        e->evaluation()->setTargetCount(targets);
        if (targetSeed > 0) e->evaluation()->setTargetSeed(targetSeed);  // tune on other targets than the results'
        if (linearTarget) controller.setTargetEncoding(KatanaController::TargetEncoding::Linear);
        if (maxProduct) {
            // The controller's BP runs max-product (training stays sum-product).
            BPOptions options = e->graph()->bpOptions();
            options.maxProduct = true;
            e->graph()->setBpOptions(options);
        }
        if (!empirical && (asWritten || decay > 0 || iterations > 0 || maximum || peakMean || linearTarget || maxProduct)) {
            // The whole reaching test with the changed controller.
            const KatanaEvaluation::Result result = e->evaluation()->run(arm, controller);
            std::cout << "controller: " << reachingSummary(KatanaEvaluation::metrics(result, arm)) << "\n";
        }
        if (empirical) {
            EmpiricalPolicy policy(arm, controller);
            const KatanaEvaluation::Result result = e->evaluation()->run(arm, policy);
            std::cout << "empirical table of " << arm.recordedSteps()
                      << " points: " << reachingSummary(KatanaEvaluation::metrics(result, arm)) << "\n";
            return 0;
        }
        std::mt19937_64 random(static_cast<std::uint64_t>(e->evaluation()->targetSeed()));
        std::vector<double> atTarget, fromHome, quantised;
        for (int k = 0; k < targets; ++k) {
            const katana::JointAngles pose = arm.randomSafePose(random);
            const katana::Point target = katana::tipPosition(pose);
            if (k == 0 && qEnvironmentVariableIsSet("FGC_DEBUG")) {
                controller.decide(target, pose);
                const auto& m = controller.lastMessages();
                for (std::size_t r = 0; r < m.inputs.size(); ++r) {
                    std::cout << "in ";
                    for (double x : m.inputs[r]) std::cout << x << " ";
                    std::cout << "\nout ";
                    for (double x : m.outputs[r]) std::cout << x << " ";
                    std::cout << "\n";
                }
            }
            atTarget.push_back(katana::distance(katana::tipPosition(controller.decide(target, pose)), target));
            fromHome.push_back(
                katana::distance(katana::tipPosition(controller.decide(target, katana::homePose())), target));
            katana::JointAngles centres = pose;
            for (int j = 0; j < katana::jointCount; ++j) {
                const DataVariable* v = arm.variable(QString::fromLatin1(katana::joints()[j].name));
                centres[j] = v->centre(v->stateOf(pose[j]));
            }
            quantised.push_back(katana::distance(katana::tipPosition(centres), target));
        }
        std::cout << "median tip error (mm) over " << targets << " target poses\n"
                  << "  decision at the target pose: " << median(atTarget) << "\n"
                  << "  one decision from home:      " << median(fromHome) << "\n"
                  << "  angles at their bin centres: " << median(quantised) << "\n";
    } catch (const FWError& error) {
        std::cerr << "fgc-katana-diagnose: " << error.what() << "\n";
        return 2;
    }
    return 0;
}
