// The update rules of the trainers driven directly through their hooks, with
// chosen batch averages <p(x|Y^i)> and marginals p(x).

#include "TrainingSetup.h"

#include "trainers/EMTrainer.h"
#include "trainers/FactorBelief.h"
#include "trainers/GradientAscentTrainer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

struct OneFactor {
    TrainingSetup setup{QStringList{"x"}};
    FactorNode* factor = nullptr;
    OneFactor() { factor = setup.graph->addFactor("f", {setup.observed("x", 2)}); }
};

void presentBatch(AbstractTrainer& trainer, const std::vector<double>& averageBelief,
                  const std::vector<double>& marginal) {
    FactorBelief belief;
    belief.setDense(averageBelief.data(), averageBelief.size());
    trainer.beginBatch(1);
    trainer.dataPoint(InferenceResult(), belief, 1);
    trainer.endBatch(MessageView{marginal.data(), marginal.size()});
}

TEST(FactorUpdateRule, EmMultipliesByTheRatioOfClampedToUnclampedBelief) {
    OneFactor g;
    g.factor->setTable({0.25, 0.75});
    auto* em = new EMTrainer("em", g.setup.trainer);
    em->setFactor(g.factor);
    presentBatch(*em, {0.5, 0.5}, {0.25, 0.75});  // eq. 3.5: f * <p(x|Y)> / p(x) = (0.5, 0.5)
    EXPECT_NEAR(g.factor->table()[0], 0.5, 1e-15);
    EXPECT_NEAR(g.factor->table()[1], 0.5, 1e-15);
    presentBatch(*em, {1.0, 0.0}, {0.5, 0.5});  // the second entry would become 0: bounded
    EXPECT_NEAR(g.factor->table()[1], 1e-9, 1e-15);
    EXPECT_NEAR(g.factor->table()[0] + g.factor->table()[1], 1.0, 1e-15);
}

TEST(FactorUpdateRule, GradientAscentAdaptsTheLearningRateByEquation3_4) {
    OneFactor g;
    g.factor->setTable({0.5, 0.5});
    auto* gradient = new GradientAscentTrainer("gradient", g.setup.trainer);
    gradient->setFactor(g.factor);
    gradient->setLearningRate(0.1);
    gradient->setFilterConstant(1.0);  // no low-pass: the step follows D_t

    // D_1 = (1, -1)/sqrt 2; step 0.1 * ||f||_2 = 0.1/sqrt 2 along it.
    presentBatch(*gradient, {1.0, 0.0}, {0.5, 0.5});
    EXPECT_NEAR(g.factor->table()[0], 0.55, 1e-12);
    EXPECT_NEAR(gradient->learningRate(), 0.1, 1e-15);  // no previous gradient yet

    // The gradient turns back: gamma > 90 deg, eta shrinks towards eta / b.
    presentBatch(*gradient, {0.0, 1.0}, {0.5, 0.5});
    const double gx = -0.5 / 0.55, gy = 0.5 / 0.45;
    const double cosGamma = (gx - gy) / std::sqrt(2.0) / std::hypot(gx, gy);
    EXPECT_LT(cosGamma, -0.99);
    const double eta2 = 0.1 * (1 + (1 - 1 / 3.0) * cosGamma);
    EXPECT_NEAR(gradient->learningRate(), eta2, 1e-12);

    // Same direction again: gamma < 90 deg, eta grows towards eta * a.
    presentBatch(*gradient, {0.0, 1.0}, {0.5, 0.5});
    EXPECT_GT(gradient->learningRate(), eta2 * 1.09);
    EXPECT_LE(gradient->learningRate(), eta2 * 1.1 + 1e-15);
}

}  // namespace
