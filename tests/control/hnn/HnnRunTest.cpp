// A whole training run of §4.6 on small worlds, and batches of them.
#include "control/hnn/HnnBatch.h"
#include "control/hnn/HnnExperiment.h"
#include "control/hnn/HnnExplorer.h"
#include "control/hnn/HnnWorldRun.h"
#include "datasources/worlds/PortableRandom.h"
#include "datasources/worlds/WorldGenerators.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace {
// An open 3 x 3 grid (the border is a wall: a self-edge).
NavigationGraph openGrid() { return mazeNavigationGraph(generateMaze(3, 3, 1.0, 1)); }

HnnRunSettings smallRun(long steps) {
    HnnRunSettings s;
    s.levels = {9, 4, 2};
    s.trainingSteps = steps;
    s.evaluationInterval = steps / 4;
    s.learning.phaseTwoStart = steps / 2;
    s.exploration.stepsPerGoal = 20;
    return s;
}
}  // namespace

TEST(HnnExplorer, ChoosesGoalsAmongVisitedPositionsOnly) {
    const NavigationGraph world = openGrid();
    HnnNetwork net(HnnShape{9, {9, 4, 2}, 4});
    HnnExplorer explorer(world, HnnExplorer::Settings{2, 5}, 4);
    PortableRandom random(3);
    std::set<int> visited{4};
    for (int t = 0; t < 500; ++t) {
        const int action = explorer.chooseAction(net, random);
        ASSERT_GE(action, 0);
        ASSERT_LT(action, 4);
        const int next = world.nextOf(explorer.position(), action);
        visited.insert(next);
        explorer.moved(next, random);
        if (explorer.goal() >= 0) {
            EXPECT_TRUE(visited.count(explorer.goal())) << explorer.goal();
        }
    }
}

TEST(HnnRun, IsDeterministicInItsSeed) {
    const NavigationGraph world = openGrid();
    const HnnRunResult a = runHnnWorld(world, smallRun(2000), 5);
    const HnnRunResult b = runHnnWorld(world, smallRun(2000), 5);
    const HnnRunResult c = runHnnWorld(world, smallRun(2000), 6);
    EXPECT_EQ(a.policy, b.policy);
    EXPECT_EQ(a.meanPenalty, b.meanPenalty);
    EXPECT_NE(a.policy, c.policy);
    EXPECT_EQ(a.evaluationSteps, (std::vector<long>{500, 1000, 1500, 2000}));
}

TEST(HnnRun, TheMessageCutoffIsTheRunsSettingAndChangesTheRun) {
    const NavigationGraph world = openGrid();
    HnnRunSettings settings = smallRun(2000);
    EXPECT_EQ(settings.messageCutoff, HnnNetwork::defaultRelativeCutoff);
    HnnNetwork network(HnnShape{9, {9, 4, 2}, 4});
    settings.messageCutoff = 0;
    const HnnRunResult everyTerm = runHnnTraining(network, world, settings, 5);
    EXPECT_EQ(network.relativeCutoff(), 0.0);
    // The cut drops terms that the run with every term adds: another policy.
    EXPECT_NE(everyTerm.policy, runHnnWorld(world, smallRun(2000), 5).policy);

    HnnExperiment experiment(QStringLiteral("e"));
    experiment.setMessageCutoff(0.01);
    EXPECT_EQ(experiment.runSettings().messageCutoff, 0.01);
    try {
        experiment.setMessageCutoff(0.6);
        ADD_FAILURE() << "a cutoff above the maximum was accepted";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("messageCutoff"), std::string::npos) << e.what();
    }
    EXPECT_EQ(experiment.messageCutoff(), 0.01);
}

TEST(HnnRun, AStepObserverSeesEveryStepAndChangesNothing) {
    const NavigationGraph world = openGrid();
    HnnNetwork watched(HnnShape{9, {9, 4, 2}, 4});
    HnnNetwork plain(HnnShape{9, {9, 4, 2}, 4});
    std::vector<long> steps;
    std::vector<int> positions;
    int badGoals = 0;
    const HnnRunResult a = runHnnTraining(watched, world, smallRun(800), 3, nullptr, {},
                                          [&](long step, int position, int goal) {
                                              steps.push_back(step);
                                              positions.push_back(position);
                                              if (goal < -1 || goal >= world.positions) ++badGoals;
                                          });
    const HnnRunResult b = runHnnTraining(plain, world, smallRun(800), 3);
    ASSERT_EQ(steps.size(), 800u);
    for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i], long(i) + 1);
    // Each observed position is one move away from the one before.
    for (std::size_t i = 1; i < positions.size(); ++i) {
        bool oneMove = false;
        for (int k = 0; k < world.actions; ++k) oneMove = oneMove || world.nextOf(positions[i - 1], k) == positions[i];
        EXPECT_TRUE(oneMove) << i;
    }
    EXPECT_EQ(badGoals, 0);
    EXPECT_EQ(a.policy, b.policy);
    EXPECT_EQ(a.meanPenalty, b.meanPenalty);
}

TEST(HnnRun, TrainingBeatsTheUntrainedNetworkOnAnOpenGrid) {
    // Untrained, A's message is zero: the evaluation controller walks at
    // random. After training it must be clearly better than that walk.
    const NavigationGraph world = openGrid();
    HnnRunSettings untrained = smallRun(1);
    untrained.evaluationInterval = 0;
    const HnnRunResult before = runHnnWorld(world, untrained, 1);
    const HnnRunResult after = runHnnWorld(world, smallRun(20000), 1);
    ASSERT_TRUE(after.converged);
    EXPECT_LT(after.final.mean, 0.5 * before.final.mean) << before.final.mean << " -> " << after.final.mean;
    // Neighbours are found almost directly.
    EXPECT_LT(after.final.groupMean[0], 1.5);
}

TEST(HnnBatch, ResultsDoNotDependOnThreadsOrShards) {
    HnnBatchJob job;
    job.worlds = {0, 1, 2, 3};
    job.world = [](int index) { return mazeNavigationGraph(generateMaze(3, 3, 0.5, static_cast<std::uint64_t>(index))); };
    job.settings = smallRun(1000);
    job.seed = 9;
    job.threads = 1;
    const std::vector<HnnWorldSummary> one = runHnnBatch(job);
    job.threads = 2;
    const std::vector<HnnWorldSummary> two = runHnnBatch(job);
    job.worlds = {3, 1};
    const std::vector<HnnWorldSummary> shard = runHnnBatch(job);
    ASSERT_EQ(one.size(), 4u);
    ASSERT_EQ(shard.size(), 2u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(one[i].world, static_cast<int>(i));
        EXPECT_EQ(one[i].toJson(), two[i].toJson());
    }
    EXPECT_EQ(shard[0].toJson(), one[1].toJson());  // sorted by world
    EXPECT_EQ(shard[1].toJson(), one[3].toJson());
    // The metrics of the merged shards equal those of the whole batch.
    std::vector<HnnWorldSummary> merged{shard[0], shard[1]};
    job.worlds = {0, 2};
    for (const HnnWorldSummary& s : runHnnBatch(job)) merged.push_back(s);
    EXPECT_EQ(hnnBatchMetrics(merged, 1000, 0.0), hnnBatchMetrics(one, 1000, 0.0));
}

TEST(HnnBatch, SummariesSurviveJsonIncludingInfinitePenalties) {
    HnnWorldSummary s;
    s.world = 7;
    s.converged = false;
    s.meanPenalty = HUGE_VAL;
    s.groupPenalty = std::vector<double>(distanceGroups().size(), std::nan(""));
    s.groupPenalty[0] = 1.25;
    s.groupPenalty[5] = HUGE_VAL;
    s.steps = {2000};
    s.curveMean = {HUGE_VAL};
    s.curveGroups = {s.groupPenalty};
    const HnnWorldSummary back = HnnWorldSummary::fromJson(s.toJson(), "test");
    EXPECT_EQ(back.toJson(), s.toJson());
    EXPECT_TRUE(std::isinf(back.meanPenalty));
    EXPECT_TRUE(std::isnan(back.groupPenalty[1]));
    QJsonObject broken = s.toJson();
    broken.remove(QStringLiteral("steps"));
    EXPECT_THROW(HnnWorldSummary::fromJson(broken, "shard.json"), FWError);
}

TEST(HnnBatch, ThereIsNoConvergedRunToAverageWhenNoneConverged) {
    HnnWorldSummary s;
    s.groupPenalty = std::vector<double>(distanceGroups().size(), 1.0);
    const QJsonObject m = hnnBatchMetrics({s}, 10, 0.0);
    EXPECT_EQ(m.value(QStringLiteral("runs")).toInt(), 1);
    EXPECT_EQ(m.value(QStringLiteral("runs_converged")).toInt(), 0);
    EXPECT_TRUE(m.value(QStringLiteral("final_penalty")).isNull());
}
