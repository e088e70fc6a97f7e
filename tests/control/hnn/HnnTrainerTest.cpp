// The HNN of a setup trained through its HnnTrainer (the dock's path).
#include "control/hnn/HnnGraphTraining.h"
#include "datasources/worlds/MazeWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnGraphBuilder.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "trainers/hnn/HnnTrainer.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

namespace {
struct SmallSetup {
    FWRoot root;
    MazeWorld* maze;
    FactorGraph* graph;
    HnnTrainer* trainer;
    SmallSetup() {
        maze = new MazeWorld(QStringLiteral("maze"), &root);
        maze->setGeneration(3, 3, 0.5, 2);
        graph = new FactorGraph(QStringLiteral("hnn"), &root);
        buildHnnGraph(*graph, 9, 4, {9, 4, 2});
        trainer = new HnnTrainer(QStringLiteral("trainer"), &root);
        trainer->setGraph(graph);
        trainer->setWorld(maze);
        trainer->setTrainingSteps(3000);
        trainer->setEvaluationInterval(1000);
        trainer->setPhaseTwoStart(1500);
        trainer->createNodeTrainers();
    }
};

std::vector<std::vector<double>> tablesOf(const FactorGraph& g) {
    std::vector<std::vector<double>> t;
    for (const FactorNode* f : g.factors()) t.push_back(f->table());
    return t;
}
}  // namespace

TEST(HnnTrainer, OneNodeTrainerPerLearningNode) {
    SmallSetup s;
    // V and W at levels -1, 0, 1; F at 0, 1; G.
    EXPECT_EQ(s.trainer->children().size(), 3u * 2u + 2u + 1u);
    const HnnGraphBinding binding(*s.graph);
    const HnnLearningSettings settings = s.trainer->learningSettings(binding);
    EXPECT_DOUBLE_EQ(settings.destinationMap(-1).decay[0], 0.1);  // W(-1): gamma 0.1 (§4.6)
    EXPECT_DOUBLE_EQ(settings.positionMap(0).decay[1], 0.4);
    EXPECT_DOUBLE_EQ(settings.instructorRate(1), 3e-3);
    EXPECT_EQ(settings.phaseTwoStart, 1500);
}

TEST(HnnTrainer, TrainsACopyThatTheBindingStores) {
    SmallSetup s;
    const auto before = tablesOf(*s.graph);
    const HnnGraphTraining trained = trainHnnGraph(*s.trainer);
    EXPECT_EQ(tablesOf(*s.graph), before);  // the graph itself is not changed
    EXPECT_EQ(trained.result.evaluationSteps, (std::vector<long>{1000, 2000, 3000}));
    HnnGraphBinding(*s.graph).store(trained.network);
    EXPECT_NE(tablesOf(*s.graph), before);
    // What was stored compiles back to the trained network.
    const HnnNetwork again = HnnGraphBinding(*s.graph).compile();
    EXPECT_EQ(again.actionInstructor(), trained.network.actionInstructor());
    EXPECT_EQ(again.instructor(0), trained.network.instructor(0));
    // A second run continues from the stored tables and another seed.
    s.trainer->addStepsTrained(3000);
    const HnnGraphTraining more = trainHnnGraph(*s.trainer);
    EXPECT_NE(more.network.actionInstructor(), trained.network.actionInstructor());
}

TEST(HnnTrainer, ADisabledNodeTrainerKeepsItsNodeAsItWas) {
    SmallSetup s;
    const HnnGraphBinding binding(*s.graph);
    for (FWSerializable* child : s.trainer->children()) {
        auto* t = static_cast<HnnNodeTrainer*>(child);
        if (t->node() == binding.actionInstructor() || t->node() == binding.positionMap(0)) t->setEnabled(false);
    }
    const HnnNetwork untrained = binding.compile();
    const HnnGraphTraining trained = trainHnnGraph(*s.trainer);
    EXPECT_EQ(trained.network.actionInstructor(), untrained.actionInstructor());
    EXPECT_EQ(trained.network.positionMap(0).weights, untrained.positionMap(0).weights);
    EXPECT_NE(trained.network.positionMap(-1).weights, untrained.positionMap(-1).weights);
}

TEST(HnnTrainer, RefusesAWorldTheNetworkDoesNotFit) {
    SmallSetup s;
    s.maze->setGeneration(4, 4, 0.5, 2);  // 16 positions, the HNN takes 9
    const std::string message = messageOf([&] { trainHnnGraph(*s.trainer); });
    EXPECT_NE(message.find("the HNN takes 9 positions and 4 actions, the world has 16 and 4"), std::string::npos)
        << message;
    s.trainer->setWorld(nullptr);
    EXPECT_NE(messageOf([&] { trainHnnGraph(*s.trainer); }).find("no world"), std::string::npos);
}

TEST(HnnTrainer, SavesAndLoadsWithItsNodeTrainers) {
    SmallSetup s;
    static_cast<HnnInstructorTrainer*>(s.trainer->children().back())->setRate(0.25);
    auto loaded = roundTrip(s.root);
    auto* t = static_cast<HnnTrainer*>(loaded->findByType(QStringLiteral("HnnTrainer")).front());
    ASSERT_EQ(t->children().size(), s.trainer->children().size());
    EXPECT_DOUBLE_EQ(static_cast<HnnInstructorTrainer*>(t->children().back())->rate(), 0.25);
    EXPECT_NE(static_cast<HnnNodeTrainer*>(t->children().back())->node(), nullptr);
    EXPECT_EQ(t->trainingSteps(), 3000);
    EXPECT_NO_THROW(trainHnnGraph(*t));
}
