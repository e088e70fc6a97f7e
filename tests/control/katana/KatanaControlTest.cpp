// The arm's controller side: KDL's chain is KNI's arm, the baseline
// reaches reachable targets, the factor-graph controller trained on
// reaching movements steers towards its targets, the evaluation's targets
// and metrics, and the errors of broken setups.
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaEvaluation.h"
#include "control/katana/KatanaExperiment.h"
#include "control/katana/KatanaGraphBuilder.h"
#include "control/katana/KdlBaseline.h"
#include "datasources/DataVariable.h"
#include "datasources/katana/SimulatedKatana.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWRoot.h"
#include "trainers/GraphTrainer.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

TEST(KdlBaseline, ItsChainIsKnisArm) {
    KdlBaseline kdl;
    std::mt19937_64 random(5);
    SimulatedKatana arm;
    for (int k = 0; k < 200; ++k) {
        const katana::JointAngles q = arm.randomSafePose(random);
        EXPECT_LT(katana::distance(kdl.forwardKinematics(q), katana::tipPosition(q)), 1e-9) << "pose " << k;
    }
}

TEST(KdlBaseline, SolvesReachableTargetsFromTheHomePose) {
    KdlBaseline kdl;
    std::mt19937_64 random(9);
    SimulatedKatana arm;
    int solved = 0;
    for (int k = 0; k < 50; ++k) {
        const katana::Point target = katana::tipPosition(arm.randomSafePose(random));
        const katana::JointAngles q = kdl.decide(target, katana::homePose());
        EXPECT_TRUE(katana::withinRanges(q)) << "target " << k;
        solved += katana::distance(katana::tipPosition(q), target) < 0.1;
    }
    // Every target has a solution inside the ranges; a local solver started
    // from one pose may end in a joint limit for a few of them.
    EXPECT_GE(solved, 40);
}

TEST(KatanaEvaluation, TargetsAreSeededReachableAndCollisionFree) {
    SimulatedKatana arm;
    KatanaEvaluation evaluation;
    evaluation.setTargetCount(30);
    const auto a = evaluation.targets(arm), b = evaluation.targets(arm);
    ASSERT_EQ(a.size(), 30u);
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].x, b[k].x);
        EXPECT_LE(std::hypot(a[k].x, std::hypot(a[k].y, a[k].z)), katana::reach);
        EXPECT_GE(a[k].z, -katana::basePlateDepth + arm.collisionLimits().tableMargin);
    }
    evaluation.setTargetSeed(2);
    EXPECT_NE(evaluation.targets(arm)[0].x, a[0].x);
}

TEST(KatanaEvaluation, TheBaselineReachesAndTheMetricsCountIt) {
    SimulatedKatana arm;
    arm.createStandardVariables(10);
    KatanaEvaluation evaluation;
    evaluation.setTargetCount(10);
    KdlBaseline kdl;
    const KatanaEvaluation::Result r = evaluation.run(arm, kdl);
    ASSERT_EQ(r.trials.size(), 10u);
    int reached = 0;
    for (const KatanaEvaluation::Trial& t : r.trials) {
        // The final tip is KNI's formula of the final angles.
        EXPECT_LT(katana::distance(katana::tipPosition(t.finalAngles), t.finalTip), 1e-9);
        EXPECT_NEAR(t.errorMillimetres, katana::distance(t.finalTip, t.target), 1e-9);
        if (t.reached) {
            ++reached;
            EXPECT_LE(t.errorMillimetres, evaluation.toleranceMillimetres());
            EXPECT_FALSE(t.stoppedEarly);
        }
        EXPECT_LE(t.seconds, evaluation.secondsPerTarget() + 0.5);
        // Every trial's trace spans the whole interval (fixedInterval).
        EXPECT_NEAR(t.trace.back().seconds, evaluation.secondsPerTarget(), arm.stepSeconds());
    }
    const QJsonObject m = KatanaEvaluation::metrics(r, arm);
    EXPECT_EQ(m.value("targets").toInt(), 10);
    EXPECT_DOUBLE_EQ(m.value("fraction_reached").toDouble(), reached / 10.0);
    // A reached target is within 5 mm, far inside one bin (> 80 mm).
    EXPECT_GE(m.value("fraction_within_one_bin").toDouble(), reached / 10.0);
    EXPECT_GE(reached, 7);
}

// A small trained setup: 6000 points of reaching movements, the radial
// graph, 60 EM rounds (15 updates per factor).
struct TrainedArm {
    FWRoot root;
    SimulatedKatana* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    KatanaGraphParts parts;
    KatanaController* controller = new KatanaController(QStringLiteral("controller"), &root);
    TrainedArm() {
        parts = buildKatanaGraph(root, *arm, {10, 20, 15, 11});
        arm->recordReachingMovements(6000, 3);
        parts.trainer->train(60);
        controller->setGraph(parts.graph);
        controller->setArm(arm);
    }
};

TEST(KatanaController, TrainedOnReachingMovementsItSteersTowardsTheTarget) {
    TrainedArm t;
    KatanaEvaluation evaluation;
    evaluation.setTargetCount(12);
    const KatanaEvaluation::Result r = evaluation.run(*t.arm, *t.controller);
    // Progress: the median final distance is well below the median
    // distance the arm started each trial from (the previous target).
    std::vector<double> start, final;
    for (const KatanaEvaluation::Trial& trial : r.trials) {
        start.push_back(trial.trace.front().distance);
        final.push_back(trial.errorMillimetres);
    }
    std::sort(start.begin(), start.end());
    std::sort(final.begin(), final.end());
    EXPECT_LT(final[6], 0.6 * start[6]) << "median start " << start[6] << " mm, final " << final[6] << " mm";
    EXPECT_FALSE(t.controller->lastDecisionFailed());
    // Fig. 3.21's messages: seven inputs and outputs of 10 states.
    ASSERT_EQ(t.controller->lastMessages().outputs.size(), 7u);
    for (const auto& m : t.controller->lastMessages().outputs) EXPECT_EQ(m.size(), 10u);
    // After a decision the graph is left without the controller's evidence.
    for (VariableNode* node : t.parts.graph->variables()) EXPECT_TRUE(node->localEvidence().empty());
}

TEST(KatanaController, IteratingMovesTheDecisionFurtherThanOnePass) {
    TrainedArm t;
    const katana::Point target{300, 200, 100};
    const katana::JointAngles home = katana::homePose();
    t.controller->setIterations(1);
    const katana::JointAngles once = t.controller->decide(target, home);
    t.controller->setIterations(5);
    const katana::JointAngles five = t.controller->decide(target, home);
    // The one-pass result is biased towards the current pose by its
    // population code; feeding the predicted pose back moves it away.
    EXPECT_GT(katana::largestChange(five, home), katana::largestChange(once, home) * 0.99);
    EXPECT_NE(once, five);
}

TEST(KatanaController, ALinearTargetCodeWeighsTheTwoNearestStatesAndIsSaved) {
    TrainedArm t;
    const katana::Point target{300, 200, 100};
    const katana::JointAngles single = t.controller->decide(target, katana::homePose());
    // Single-state: one entry of each Cartesian input.
    for (int k = 0; k < 3; ++k) {
        const std::vector<double>& in = t.controller->lastMessages().inputs[static_cast<std::size_t>(k)];
        EXPECT_EQ(std::count_if(in.begin(), in.end(), [](double p) { return p > 0; }), 1) << k;
    }
    t.controller->setTargetEncoding(KatanaController::TargetEncoding::Linear);
    const katana::JointAngles linear = t.controller->decide(target, katana::homePose());
    const char* names[] = {"X", "Y", "Z"};
    const double values[] = {target.x, target.y, target.z};
    for (int k = 0; k < 3; ++k) {
        const DataVariable* v = t.arm->variable(QLatin1String(names[k]));
        EXPECT_EQ(t.controller->lastMessages().inputs[static_cast<std::size_t>(k)],
                  v->encode(values[k], DataVariable::Encoding::Linear, 1))
            << names[k];
    }
    EXPECT_NE(single, linear);  // the position inside the bin changes the decision
    // The soft evidence is taken off again, as the clamped values are.
    for (VariableNode* node : t.parts.graph->variables()) EXPECT_TRUE(node->localEvidence().empty());
    for (const char* name : names) EXPECT_FALSE(t.arm->variable(QLatin1String(name))->hasValue());

    auto loaded = roundTrip(t.root);
    auto* back = dynamic_cast<KatanaController*>(loaded->findByName(QStringLiteral("controller")));
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->targetEncoding(), KatanaController::TargetEncoding::Linear);
}

TEST(KatanaController, BrokenLinksAndMismatchedVariablesAreNamed) {
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    auto* controller = new KatanaController(QStringLiteral("controller"), &root);
    EXPECT_NE(messageOf([&] { controller->validate(); }).find("no factor graph is linked"), std::string::npos);
    const KatanaGraphParts parts = buildKatanaGraph(root, *arm, {10, 12, 12, 1});
    controller->setGraph(parts.graph);
    controller->setArm(arm);
    controller->validate();
    arm->variable(QStringLiteral("A3"))->setStates(12);
    const std::string m = messageOf([&] { controller->validate(); });
    EXPECT_NE(m.find("variable node 'A3' has 10 states, but data variable 'A3' encodes 12"), std::string::npos) << m;
    EXPECT_NE(messageOf([&] { controller->decide({0, 0, 300}, katana::homePose()); }), "(no error)");
    EXPECT_NE(messageOf([&] { controller->setIterations(0); }).find("iterations"), std::string::npos);
    arm->variable(QStringLiteral("A3"))->setStates(10);
    const std::string far = messageOf([&] { controller->decide({700, 0, 0}, katana::homePose()); });
    EXPECT_NE(far.find("the target (700 mm, 0 mm, 0 mm) is 700 mm from the shoulder, beyond the arm's reach of 631.8 mm"),
              std::string::npos)
        << far;
    const std::string low = messageOf([&] { controller->decide({300, 0, -190}, katana::homePose()); });
    EXPECT_NE(low.find("lies below the lowest height"), std::string::npos) << low;
}

TEST(KatanaGraphBuilder, BuildsAnyAdmissibleWiringAndRefusesTheOthers) {
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    KatanaGraphShape shape{10, 12, 8, 1, QString::fromLatin1(separatedWiring)};
    const KatanaGraphParts parts = buildKatanaGraph(root, *arm, shape);
    ASSERT_EQ(parts.graph->factors().size(), 4u);
    EXPECT_EQ(parts.graph->variableByName(QStringLiteral("H1"))->states(), 12);
    EXPECT_EQ(parts.graph->variableByName(QStringLiteral("Z"))->connectedFactors().front()->name(), "F2");
    EXPECT_EQ(parts.trainer->trainers().size(), 4u);
    const std::size_t children = root.children().size();
    for (const auto& [wiring, problem] : std::vector<std::pair<const char*, const char*>>{
             {"X,Y,Z,H1; H1,A1,A2,A3,A4", "joins 4 variables in one factor"},
             {"X,Y,H1; H1,A1,H3; H2,Z,A2; H2,A3,A4", "names 'H3'"},
             {"X,X,H1; H1,A1,H2; H2,Z,A2; H2,A3,A4", "repeats 'X'"},
             {"X,Y,H1; H1,A1,H2; H2,Z,A2; H2,A3", "leaves 'A4' out"},
             {"X,Y,H1; H1,A1,Z; H2,A2,A3; H2,A4", "is not connected"}}) {
        shape.wiring = QString::fromLatin1(wiring);
        const std::string m = messageOf([&] { buildKatanaGraph(root, *arm, shape); });
        EXPECT_NE(m.find(problem), std::string::npos) << m;
        EXPECT_EQ(root.children().size(), children) << wiring;  // nothing added
    }
}

TEST(KatanaExperiment, RunsRecordsTrainsEvaluatesAndSavesItsParameters) {
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    const KatanaGraphParts parts = buildKatanaGraph(root, *arm, {10, 10, 10, 1});
    auto* controller = new KatanaController(QStringLiteral("controller"), &root);
    controller->setGraph(parts.graph);
    controller->setArm(arm);
    auto* evaluation = new KatanaEvaluation(QStringLiteral("evaluation"), &root);
    evaluation->setTargetCount(3);
    auto* e = new KatanaExperiment(QStringLiteral("experiment"), &root);
    e->setArm(arm);
    e->setGraph(parts.graph);
    e->setTrainer(parts.trainer);
    e->setController(controller);
    e->setEvaluation(evaluation);
    e->setTrainingPoints(1500);
    e->setTrainingRounds(4);
    e->run();
    EXPECT_EQ(arm->recordedSteps(), 1500);
    EXPECT_EQ(parts.trainer->stepsDone(), 4);
    const QJsonObject m = e->metrics();
    for (const char* key : {"mean_final_error_mm", "median_final_error_mm", "fraction_stopped_early",
                            "fraction_within_one_bin", "training_points", "training_seconds", "baseline_kdl"})
        EXPECT_TRUE(m.contains(QLatin1String(key))) << key;
    EXPECT_EQ(m.value("training_points").toInt(), 1500);
    EXPECT_EQ(e->controllerResult().trials.size(), 3u);
    EXPECT_EQ(e->baselineResult().trials.size(), 3u);

    auto loaded = roundTrip(root);
    auto* back = dynamic_cast<KatanaExperiment*>(loaded->findByName(QStringLiteral("experiment")));
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->trainingPoints(), 1500);
    ASSERT_NE(back->controller(), nullptr);
    EXPECT_EQ(back->controller()->graph()->name(), parts.graph->name());
    EXPECT_EQ(back->evaluation()->targetCount(), 3);

    // A trace with an angle outside its range is refused before training.
    std::vector<double> row(arm->trace().begin(), arm->trace().begin() + 11);
    row[3] = 0.2;  // A4 below 1.108
    arm->appendDataPoint(row);
    e->setSkipTrainingIfTrained(false);
    e->setTrainingPoints(1501);
    const std::string why = messageOf([&] { e->run(); });
    EXPECT_NE(why.find("recorded step 1500: angle A4 = 0.2 rad lies outside the joint range"), std::string::npos)
        << why;
    EXPECT_TRUE(e->metrics().isEmpty());
}

}  // namespace
