#include "TrainingSetup.h"

#include "framework/FWError.h"
#include "framework/FWSetupFile.h"
#include "trainers/CountingTrainer.h"
#include "trainers/CpdConversion.h"
#include "trainers/EMTrainer.h"
#include "trainers/GradientAscentTrainer.h"

#include <gtest/gtest.h>

#include <atomic>

namespace {

std::string messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// x (3) observed, f(x, h) with h (2) hidden, g(h, y) with y (2) observed.
struct Chain {
    TrainingSetup setup{QStringList{"x", "y"}};
    VariableNode *x, *h, *y;
    FactorNode *f, *g;
    Chain() {
        x = setup.observed("x", 3);
        y = setup.observed("y", 2);
        h = setup.hidden("h", 2);
        f = setup.graph->addFactor("f", {x, h});
        g = setup.graph->addFactor("g", {h, y});
        f->fillRandom(3);
        g->fillRandom(4);
        for (int i = 0; i < 60; ++i) setup.append({i % 3, (i / 3) % 2});
    }
};

TEST(GraphTrainer, ATrainerWithoutObservedVariablesIsAClearError) {
    TrainingSetup setup({"x"});
    VariableNode* a = setup.hidden("a", 2);
    VariableNode* b = setup.hidden("b", 2);
    FactorNode* f = setup.graph->addFactor("f", {a, b});
    setup.model->addVariable("X", "x", 2, 0, 2);
    setup.append({1});
    (new EMTrainer("em", setup.trainer))->setFactor(f);
    const std::string m = messageOf([&] { setup.trainer->trainRound(); });
    EXPECT_TRUE(contains(m, "trainer 'em': the graph has no observed variable; nothing to learn")) << m;

    // Observed variables elsewhere, but none reachable from the factor.
    VariableNode* c = setup.observed("x", 2);
    setup.graph->addFactor("other", {c});
    const std::string m2 = messageOf([&] { setup.trainer->trainRound(); });
    EXPECT_TRUE(contains(m2, "factor 'f' is connected to no observed variable anywhere in the graph; nothing to learn"))
        << m2;
}

TEST(GraphTrainer, AnEmptyDataModelIsAClearError) {
    TrainingSetup setup({"x"});
    VariableNode* x = setup.observed("x", 2);
    (new CountingTrainer("count", setup.trainer))->setFactor(setup.graph->addFactor("f", {x}));
    const std::string m = messageOf([&] { setup.trainer->trainRound(); });
    EXPECT_TRUE(contains(m, "data model 'data' has no data points")) << m;
}

TEST(GraphTrainer, StateCountMismatchNamesTheDataPointAndTheNode) {
    TrainingSetup setup({"x"});
    DataVariable* dv = setup.model->addVariable("X", "x", 4, 0, 4);
    VariableNode* node = setup.graph->addVariable("x node", 3);
    node->setObserved(true);
    node->setEvidenceSource(dv);
    (new CountingTrainer("count", setup.trainer))->setFactor(setup.graph->addFactor("f", {node}));
    setup.append({2});
    const std::string m = messageOf([&] { setup.trainer->trainRound(); });
    EXPECT_TRUE(contains(m, "data point 0, variable node 'x node':")) << m;
    EXPECT_TRUE(contains(m, "encodes 4 states")) << m;
}

TEST(GraphTrainer, AnObservedNodeWithoutDataVariableIsAClearError) {
    TrainingSetup setup({"x"});
    VariableNode* node = setup.graph->addVariable("lonely", 2);
    node->setObserved(true);
    (new CountingTrainer("count", setup.trainer))->setFactor(setup.graph->addFactor("f", {node}));
    setup.append({1});
    const std::string m = messageOf([&] { setup.trainer->trainRound(); });
    EXPECT_TRUE(contains(m, "observed variable node 'lonely' is not linked to a data variable")) << m;
}

TEST(GraphTrainer, MissingLinksAndBadRangesAreClearErrors) {
    Chain c;
    (new CountingTrainer("count", c.setup.trainer))->setFactor(c.f);
    c.setup.trainer->setDataModel(nullptr);
    EXPECT_TRUE(contains(messageOf([&] { c.setup.trainer->trainRound(); }), "no data model is linked"));
    c.setup.trainer->setDataModel(c.setup.model);
    c.setup.trainer->setDataPointRange(10, 100);
    EXPECT_TRUE(contains(messageOf([&] { c.setup.trainer->trainRound(); }), "is outside the 60 data points"));
    EXPECT_THROW(c.setup.trainer->setDataPointRange(5, 2), FWError);
    c.setup.trainer->setDataPointRange(10, 19);
    EXPECT_EQ(c.setup.trainer->trainRound().points, 10);
}

TEST(GraphTrainer, DisabledTrainersDoNotChangeTheirFactor) {
    Chain c;
    auto* onF = new EMTrainer("em f", c.setup.trainer);
    onF->setFactor(c.f);
    onF->setEnabled(false);
    auto* onG = new GradientAscentTrainer("gradient g", c.setup.trainer);
    onG->setFactor(c.g);
    const std::vector<double> fBefore = c.f->table(), gBefore = c.g->table();
    c.setup.trainer->train(3);
    EXPECT_EQ(c.f->table(), fBefore);
    EXPECT_NE(c.g->table(), gBefore);
    EXPECT_EQ(onF->updates(), 0);
    EXPECT_EQ(onG->updates(), 3);
}

TEST(GraphTrainer, EmUpdatesOneFactorPerRoundInTurn) {
    Chain c;
    auto* emF = new EMTrainer("em f", c.setup.trainer);
    emF->setFactor(c.f);
    auto* emG = new EMTrainer("em g", c.setup.trainer);
    emG->setFactor(c.g);
    std::vector<double> f = c.f->table(), g = c.g->table();
    c.setup.trainer->trainRound();
    EXPECT_NE(c.f->table(), f);
    EXPECT_EQ(c.g->table(), g);
    f = c.f->table();
    c.setup.trainer->trainRound();
    EXPECT_EQ(c.f->table(), f);
    EXPECT_NE(c.g->table(), g);
    EXPECT_EQ(emF->updates(), 1);
    EXPECT_EQ(emG->updates(), 1);
}

TEST(GraphTrainer, TrainReportsProgressAndStopsWhenCancelled) {
    Chain c;
    (new GradientAscentTrainer("gradient", c.setup.trainer))->setFactor(c.f);
    std::atomic<bool> cancel{false};
    int calls = 0;
    const auto reports = c.setup.trainer->train(
        5,
        [&](const GraphTrainer::RoundReport& report, int round, int rounds) {
            ++calls;
            EXPECT_EQ(round, calls);
            EXPECT_EQ(rounds, 5);
            EXPECT_EQ(report.points, 60);
            if (round == 2) cancel = true;
        },
        &cancel);
    EXPECT_EQ(reports.size(), 2u);
    EXPECT_EQ(c.setup.trainer->stepsDone(), 2);
    const std::vector<double> before = c.f->table();
    const GraphTrainer::RoundReport cancelled = c.setup.trainer->trainRound(&cancel);
    EXPECT_FALSE(cancelled.completed);
    EXPECT_EQ(c.f->table(), before);
    EXPECT_EQ(c.setup.trainer->stepsDone(), 2);
}

TEST(GraphTrainer, RoundTripsThroughSetupFilesWithTrainersAsChildrenAndLinksRelinked) {
    Chain c;
    auto* em = new EMTrainer("em", c.setup.trainer);
    em->setFactor(c.f);
    auto* gradient = new GradientAscentTrainer("gradient", c.setup.trainer);
    gradient->setFactor(c.g);
    gradient->setLearningRate(0.05);
    gradient->setFilterConstant(0.25);
    auto* counting = new CountingTrainer("counting", c.setup.trainer);
    counting->setFactor(c.g);
    counting->setPseudoCount(0.5);
    counting->setEnabled(false);
    c.setup.trainer->setDataPointRange(2, 40);
    c.setup.trainer->setRounds(7);
    c.setup.trainer->train(2);

    const QByteArray xml = FWSetupFile::toXml(*c.setup.root);
    auto loaded = FWSetupFile::fromXml(xml, "trainers.xml");
    FWSetupFile::dataFromBytes(*loaded, FWSetupFile::toData(*c.setup.root), "trainers.data");
    EXPECT_EQ(FWSetupFile::toXml(*loaded), xml);

    auto* trainer = dynamic_cast<GraphTrainer*>(loaded->findByName("trainer"));
    ASSERT_NE(trainer, nullptr);
    EXPECT_EQ(trainer->graph(), loaded->findByName("graph"));
    EXPECT_EQ(trainer->dataModel(), loaded->findByName("data"));
    EXPECT_EQ(trainer->firstDataPoint(), 2);
    EXPECT_EQ(trainer->lastDataPoint(), 40);
    EXPECT_EQ(trainer->rounds(), 7);
    EXPECT_EQ(trainer->stepsDone(), 2);
    EXPECT_EQ(trainer->logLikelihoodHistory(), c.setup.trainer->logLikelihoodHistory());
    const std::vector<AbstractTrainer*> children = trainer->trainers();
    ASSERT_EQ(children.size(), 3u);
    auto* lem = dynamic_cast<EMTrainer*>(children[0]);
    auto* lgradient = dynamic_cast<GradientAscentTrainer*>(children[1]);
    auto* lcounting = dynamic_cast<CountingTrainer*>(children[2]);
    ASSERT_TRUE(lem && lgradient && lcounting);
    EXPECT_EQ(lem->factor(), loaded->findByName("f"));
    EXPECT_EQ(lgradient->factor(), loaded->findByName("g"));
    EXPECT_EQ(lgradient->learningRate(), gradient->learningRate());
    EXPECT_EQ(lgradient->filterConstant(), 0.25);
    EXPECT_EQ(lcounting->pseudoCount(), 0.5);
    EXPECT_FALSE(lcounting->enabled());

    // The loaded setup trains like the original.
    c.setup.trainer->trainRound();
    const GraphTrainer::RoundReport report = trainer->trainRound();
    EXPECT_EQ(report.points, 39);
    EXPECT_EQ(trainer->logLikelihoodHistory(), c.setup.trainer->logLikelihoodHistory());
}

// A triangle of pairwise factors over three observed variables: loopy, so
// the beliefs come from the engine (not from the forest shortcut) and the
// log-likelihood is the Bethe approximation. With single-state evidence on
// every variable the clamped beliefs are still exact: counting gives the
// empirical pair frequencies.
TEST(GraphTrainer, CountingOnALoopyGraphGivesThePairFrequencies) {
    TrainingSetup setup({"x", "y", "z"});
    VariableNode* x = setup.observed("x", 2);
    VariableNode* y = setup.observed("y", 2);
    VariableNode* z = setup.observed("z", 3);
    FactorNode* xy = setup.graph->addFactor("xy", {x, y});
    setup.graph->addFactor("yz", {y, z});
    setup.graph->addFactor("zx", {z, x});
    (new CountingTrainer("count", setup.trainer))->setFactor(xy);
    for (const std::vector<int>& p : {std::vector<int>{0, 0, 0}, {0, 1, 2}, {1, 1, 1}, {1, 1, 0}}) setup.append(p);
    const GraphTrainer::RoundReport report = setup.trainer->trainRound();
    EXPECT_FALSE(report.exact);
    const std::vector<double>& t = xy->table();  // (x, y): x fastest
    EXPECT_NEAR(t[0], 0.25, 1e-9);
    EXPECT_NEAR(t[1], 0.0, 1e-9);
    EXPECT_NEAR(t[2], 0.25, 1e-9);
    EXPECT_NEAR(t[3], 0.5, 1e-9);
}

TEST(ConvertToCpd, NormalisesAlongTheOutputAxisAndSwitchesToCpdMode) {
    TrainingSetup setup({"x", "y"});
    VariableNode* x = setup.observed("x", 2);
    VariableNode* y = setup.observed("y", 3);
    FactorNode* f = setup.graph->addFactor("f", {x, y});
    f->setTable({1, 2, 3, 4, 0, 0});  // (x, y): x fastest
    convertToCpd(f, 0);               // P(x | y)
    EXPECT_TRUE(f->cpdMode());
    const std::vector<double>& t = f->table();
    EXPECT_DOUBLE_EQ(t[0], 1.0 / 3);
    EXPECT_DOUBLE_EQ(t[1], 2.0 / 3);
    EXPECT_DOUBLE_EQ(t[2], 3.0 / 7);
    EXPECT_DOUBLE_EQ(t[3], 4.0 / 7);
    EXPECT_DOUBLE_EQ(t[4], 0.0);  // never seen: stays zero, votes for nothing
    EXPECT_DOUBLE_EQ(t[5], 0.0);
    EXPECT_THROW(convertToCpd(f, 2), FWError);
    EXPECT_THROW(convertToCpd(nullptr, 0), FWError);
}

}  // namespace
