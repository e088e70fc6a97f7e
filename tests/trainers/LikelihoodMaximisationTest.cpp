#include "TrainingSetup.h"

#include "trainers/CountingTrainer.h"
#include "trainers/EMTrainer.h"
#include "trainers/GradientAscentTrainer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A fully observed graph with one factor over X (3), Y (4), Z (2): the
// maximum-likelihood factor is the normalised histogram (counting).
struct FullyObserved {
    TrainingSetup setup{QStringList{"x", "y", "z"}};
    FactorNode* factor = nullptr;

    FullyObserved() {
        VariableNode* x = setup.observed("x", 3);
        VariableNode* y = setup.observed("y", 4);
        VariableNode* z = setup.observed("z", 2);
        factor = setup.graph->addFactor("f", {x, y, z});
        std::vector<double> truth(24);
        for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = 1.0 + static_cast<double>((i * 7) % 5);
        TableSampler sampler(truth, {3, 4, 2}, 11);
        for (int i = 0; i < 2000; ++i) setup.append(sampler.next());
    }

    double countingOptimum() {
        const std::vector<double> before = factor->table();
        auto* counting = new CountingTrainer("count", setup.trainer);
        counting->setFactor(factor);
        setup.trainer->trainRound();
        const double optimum = setup.trainer->logLikelihood();
        delete counting;
        factor->setTable(before);
        setup.trainer->clearHistory();
        return optimum;
    }
};

TEST(LikelihoodMaximisation, EmRaisesTheLogLikelihoodOfAFullyObservedGraphToTheCountingOptimum) {
    FullyObserved g;
    const double optimum = g.countingOptimum();
    const double start = g.setup.trainer->logLikelihood();
    EXPECT_LT(start, optimum - 10);
    auto* em = new EMTrainer("em", g.setup.trainer);
    em->setFactor(g.factor);
    g.setup.trainer->train(3);
    const double after = g.setup.trainer->logLikelihood();
    EXPECT_NEAR(after, optimum, 1e-6 * std::abs(optimum));
    EXPECT_EQ(g.setup.trainer->stepsDone(), 3);
    ASSERT_EQ(g.setup.trainer->logLikelihoodHistory().size(), 3u);
    EXPECT_DOUBLE_EQ(g.setup.trainer->logLikelihoodHistory()[0], start);  // LL of the parameters the round saw
}

TEST(LikelihoodMaximisation, GradientAscentRaisesTheLogLikelihoodOfAFullyObservedGraphToTheCountingOptimum) {
    FullyObserved g;
    const double optimum = g.countingOptimum();
    auto* gradient = new GradientAscentTrainer("gradient", g.setup.trainer);
    gradient->setFactor(g.factor);
    EXPECT_EQ(gradient->increaseFactor(), 1.1);
    EXPECT_EQ(gradient->decreaseFactor(), 3.0);
    g.setup.trainer->train(200);
    const std::vector<double>& history = g.setup.trainer->logLikelihoodHistory();
    EXPECT_GT(history.back(), history.front());
    const double after = g.setup.trainer->logLikelihood();
    EXPECT_NEAR(after, optimum, 1e-4 * std::abs(optimum));
    EXPECT_LE(after, optimum + 1e-9 * std::abs(optimum));  // counting is the maximum
}

// The factorisation of Fig. 3.9 / eq. 3.6 (HiddenVariableModel).
TEST(LikelihoodMaximisation, EmNeverLowersTheLogLikelihoodWithHiddenVariables) {
    HiddenVariableModel model;
    TrainingSetup& setup = model.setup;
    FactorNode* f1 = model.f1;
    FactorNode* f2 = model.f2;
    for (FactorNode* f : {f1, f2}) {
        auto* em = new EMTrainer(QStringLiteral("em ") + f->name(), setup.trainer);
        em->setFactor(f);
    }
    setup.trainer->train(40);
    const std::vector<double>& history = setup.trainer->logLikelihoodHistory();
    ASSERT_EQ(history.size(), 40u);
    for (std::size_t r = 1; r < history.size(); ++r)
        EXPECT_GE(history[r], history[r - 1] - 1e-9 * std::abs(history[r - 1])) << "round " << r;
    EXPECT_GT(history.back(), history.front() + 100);
}

}  // namespace
