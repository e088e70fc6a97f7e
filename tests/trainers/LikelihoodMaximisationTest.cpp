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

// The factorisation of Fig. 3.9 / eq. 3.6: F(A, A+1, H) G(H, S, M), H hidden,
// with small state counts; the data follow a noisy pendulum-like rule
// A+1 = A + S + M - 2 (mod 5).
TEST(LikelihoodMaximisation, EmNeverLowersTheLogLikelihoodWithHiddenVariables) {
    TrainingSetup setup({"a", "a1", "s", "m"});
    VariableNode* a = setup.observed("a", 5);
    VariableNode* a1 = setup.observed("a1", 5);
    VariableNode* s = setup.observed("s", 3);
    VariableNode* m = setup.observed("m", 3);
    VariableNode* h = setup.hidden("h", 3);
    FactorNode* f1 = setup.graph->addFactor("F", {a, a1, h});
    FactorNode* f2 = setup.graph->addFactor("G", {h, s, m});
    f1->fillRandom(1);  // symmetric starts would leave the hidden states indistinguishable
    f2->fillRandom(2);
    std::mt19937 random(5);
    std::uniform_int_distribution<int> state5(0, 4), state3(0, 2), noise(0, 9);
    for (int i = 0; i < 1500; ++i) {
        const int av = state5(random), sv = state3(random), mv = state3(random);
        int next = (av + sv + mv - 2 + 5) % 5;
        if (noise(random) == 0) next = state5(random);
        setup.append({av, next, sv, mv});
    }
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
