#include "TrainingSetup.h"

#include "trainers/CountingTrainer.h"

#include <gtest/gtest.h>

#include <numeric>

namespace {

const std::vector<double> knownJpd = {0.02, 0.10, 0.08,  //
                                      0.15, 0.05, 0.10,  //
                                      0.01, 0.04, 0.20,  //
                                      0.12, 0.03, 0.10};  // X (3 states) fastest, Y (4 states)

TEST(CountingTrainer, RecoversAKnownDistributionFromSamples) {
    TrainingSetup setup({"x", "y"});
    VariableNode* x = setup.observed("x", 3);
    VariableNode* y = setup.observed("y", 4);
    FactorNode* f = setup.graph->addFactor("f", {x, y});
    auto* counting = new CountingTrainer("count", setup.trainer);
    counting->setFactor(f);
    TableSampler sampler(knownJpd, {3, 4}, 7);
    const int samples = 20000;
    for (int i = 0; i < samples; ++i) setup.append(sampler.next());

    const GraphTrainer::RoundReport report = setup.trainer->trainRound();
    EXPECT_EQ(report.points, samples);
    EXPECT_TRUE(report.exact);
    const std::vector<double>& learned = f->table();
    ASSERT_EQ(learned.size(), knownJpd.size());
    EXPECT_NEAR(std::accumulate(learned.begin(), learned.end(), 0.0), 1.0, 1e-12);
    for (std::size_t i = 0; i < learned.size(); ++i)
        EXPECT_NEAR(learned[i], knownJpd[i], 0.01) << "entry " << i;  // ~3.5 standard errors at most
}

TEST(CountingTrainer, CountsExactFrequenciesAndAddsThePseudoCount) {
    TrainingSetup setup({"x", "y"});
    VariableNode* x = setup.observed("x", 2);
    VariableNode* y = setup.observed("y", 2);
    FactorNode* f = setup.graph->addFactor("f", {x, y});
    auto* counting = new CountingTrainer("count", setup.trainer);
    counting->setFactor(f);
    for (const std::vector<int>& p : {std::vector<int>{0, 0}, {0, 0}, {1, 0}, {1, 1}}) setup.append(p);

    setup.trainer->trainRound();
    EXPECT_EQ(f->table(), std::vector<double>({0.5, 0.25, 0.0, 0.25}));  // (x, y) = 00, 10, 01, 11

    counting->setPseudoCount(1.0);  // a uniform prior: (count + 1) / (4 + 4)
    setup.trainer->trainRound();
    EXPECT_EQ(f->table(), std::vector<double>({3.0 / 8, 2.0 / 8, 1.0 / 8, 2.0 / 8}));
    EXPECT_THROW(counting->setPseudoCount(-1), FWError);
}

}  // namespace
