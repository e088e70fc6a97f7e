// The GraphTrainer runs each distinct one-hot evidence pattern once and hands
// the trainers its belief with the number of points that share it. These
// tests compare that with the point-by-point pass (grouping switched off):
// the expected counts, the log-likelihood and the trained tables must agree
// to rounding, on forests with and without hidden variables, on a loopy
// graph, and with evidence that is not one-hot (run point by point anyway).

#include "TrainingSetup.h"

#include "datasources/DataVariable.h"
#include "trainers/AbstractTrainer.h"
#include "trainers/EMTrainer.h"
#include "trainers/FactorBelief.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace {

// Records what a trainer is told in a batch: sum_i p(X_a | Y^i) as a dense
// table, the number of dataPoint calls and of points. Never changes its factor.
class RecordingTrainer : public AbstractTrainer {
public:
    using AbstractTrainer::AbstractTrainer;
    QString getType() const override { return QStringLiteral("RecordingTrainer"); }
    bool isBatchTrainer() const override { return false; }
    void beginBatch(int) override {
        expectedCounts.assign(factor()->tableSize(), 0.0);
        calls = 0;
        points = 0;
    }
    void dataPoint(const InferenceResult&, const FactorBelief& belief, int count) override {
        belief.addTo(expectedCounts.data(), count);
        ++calls;
        points += count;
    }
    void endBatch(const MessageView&) override {}

    std::vector<double> expectedCounts;
    int calls = 0;
    int points = 0;
};

// Largest |a - b| relative to the largest |b| (both tables of one size).
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
    EXPECT_EQ(a.size(), b.size());
    double largest = 0.0, difference = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        largest = std::max(largest, std::abs(b[i]));
        difference = std::max(difference, std::abs(a[i] - b[i]));
    }
    return largest > 0.0 ? difference / largest : difference;
}

constexpr double kTolerance = 1e-12;  // summation order only

struct Round {
    std::vector<std::vector<double>> expectedCounts;  // per recorded factor
    std::vector<int> calls;
    std::vector<int> points;
    double logLikelihood = 0.0;
};

Round recordRound(TrainingSetup& setup, const std::vector<RecordingTrainer*>& recorders, bool grouped) {
    setup.trainer->setFastPaths(grouped);
    Round round;
    round.logLikelihood = setup.trainer->trainRound().logLikelihood;
    for (RecordingTrainer* r : recorders) {
        round.expectedCounts.push_back(r->expectedCounts);
        round.calls.push_back(r->calls);
        round.points.push_back(r->points);
    }
    return round;
}

TEST(GroupedEvidence, HiddenVariableForestGivesThePointByPointExpectedCounts) {
    HiddenVariableModel model;
    std::vector<RecordingTrainer*> recorders;
    for (FactorNode* f : {model.f1, model.f2}) {
        auto* r = new RecordingTrainer(QStringLiteral("record ") + f->name(), model.setup.trainer);
        r->setFactor(f);
        recorders.push_back(r);
    }
    const Round single = recordRound(model.setup, recorders, false);
    const Round grouped = recordRound(model.setup, recorders, true);
    for (std::size_t k = 0; k < recorders.size(); ++k) {
        EXPECT_EQ(single.calls[k], 1500);
        EXPECT_EQ(grouped.calls[k], static_cast<int>(model.patterns.size()));  // one run per pattern
        EXPECT_LT(grouped.calls[k], 1500);
        EXPECT_EQ(grouped.points[k], 1500);
        EXPECT_LE(relativeDifference(grouped.expectedCounts[k], single.expectedCounts[k]), kTolerance);
        // The slice of the observed states only, never the whole table: zeros stay zeros.
        for (std::size_t x = 0; x < single.expectedCounts[k].size(); ++x)
            EXPECT_EQ(grouped.expectedCounts[k][x] == 0.0, single.expectedCounts[k][x] == 0.0) << "entry " << x;
    }
    EXPECT_NEAR(grouped.logLikelihood, single.logLikelihood, kTolerance * std::abs(single.logLikelihood));
}

TEST(GroupedEvidence, EmTrainsTheSameTablesGroupedAndPointByPoint) {
    std::vector<std::vector<double>> tables[2];
    std::vector<double> history[2];
    for (int grouped = 0; grouped < 2; ++grouped) {
        HiddenVariableModel model;
        for (FactorNode* f : {model.f1, model.f2})
            (new EMTrainer(QStringLiteral("em ") + f->name(), model.setup.trainer))->setFactor(f);
        model.setup.trainer->setFastPaths(grouped == 1);
        model.setup.trainer->train(10);
        tables[grouped] = {model.f1->table(), model.f2->table()};
        history[grouped] = model.setup.trainer->logLikelihoodHistory();
    }
    for (std::size_t k = 0; k < 2; ++k) EXPECT_LE(relativeDifference(tables[1][k], tables[0][k]), 1e-10);
    ASSERT_EQ(history[0].size(), 10u);
    ASSERT_EQ(history[1].size(), 10u);
    for (std::size_t r = 0; r < history[0].size(); ++r)
        EXPECT_NEAR(history[1][r], history[0][r], 1e-10 * std::abs(history[0][r])) << "round " << r;
    EXPECT_GT(history[1].back(), history[1].front() + 100);  // it did train
}

TEST(GroupedEvidence, FullyObservedFactorGivesThePointByPointCounts) {
    TrainingSetup setup({"x", "y", "z"});
    VariableNode* x = setup.observed("x", 3);
    VariableNode* y = setup.observed("y", 4);
    VariableNode* z = setup.observed("z", 2);
    FactorNode* f = setup.graph->addFactor("f", {x, y, z});
    f->fillRandom(7);
    std::vector<double> truth(24);
    for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = 1.0 + static_cast<double>((i * 7) % 5);
    TableSampler sampler(truth, {3, 4, 2}, 11);
    std::vector<double> histogram(24, 0.0);
    for (int i = 0; i < 2000; ++i) {
        const std::vector<int> states = sampler.next();
        setup.append(states);
        histogram[static_cast<std::size_t>(states[0] + 3 * states[1] + 12 * states[2])] += 1.0;
    }
    auto* recorder = new RecordingTrainer("record", setup.trainer);
    recorder->setFactor(f);
    const Round single = recordRound(setup, {recorder}, false);
    const Round grouped = recordRound(setup, {recorder}, true);
    const auto distinct = static_cast<int>(std::count_if(histogram.begin(), histogram.end(), [](double c) { return c > 0; }));
    EXPECT_EQ(grouped.calls[0], distinct);
    EXPECT_EQ(single.calls[0], 2000);
    // All axes observed: the expected counts are the histogram (b = f / f, to rounding).
    EXPECT_LE(relativeDifference(grouped.expectedCounts[0], histogram), kTolerance);
    EXPECT_LE(relativeDifference(single.expectedCounts[0], histogram), kTolerance);
    EXPECT_NEAR(grouped.logLikelihood, single.logLikelihood, kTolerance * std::abs(single.logLikelihood));
}

// x observed in a loop x - h1 - h2 - x (loopy BP, the engine's factor beliefs).
TEST(GroupedEvidence, LoopyGraphGivesThePointByPointExpectedCounts) {
    TrainingSetup setup({"x", "y"});
    VariableNode* x = setup.observed("x", 3);
    VariableNode* y = setup.observed("y", 2);
    VariableNode* h1 = setup.hidden("h1", 2);
    VariableNode* h2 = setup.hidden("h2", 3);
    FactorNode* f = setup.graph->addFactor("f", {x, h1});
    FactorNode* g = setup.graph->addFactor("g", {h1, h2, y});
    FactorNode* k = setup.graph->addFactor("k", {h2, x});
    f->fillRandom(1);
    g->fillRandom(2);
    k->fillRandom(3);
    for (int i = 0; i < 90; ++i) setup.append({(i * 7) % 3, (i / 5) % 2});
    std::vector<RecordingTrainer*> recorders;
    for (FactorNode* factor : {f, g, k}) {
        auto* r = new RecordingTrainer(QStringLiteral("record ") + factor->name(), setup.trainer);
        r->setFactor(factor);
        recorders.push_back(r);
    }
    const Round single = recordRound(setup, recorders, false);
    const Round grouped = recordRound(setup, recorders, true);
    for (std::size_t r = 0; r < recorders.size(); ++r) {
        EXPECT_EQ(grouped.calls[r], 6);  // 3 x 2 patterns
        EXPECT_EQ(grouped.points[r], 90);
        EXPECT_LE(relativeDifference(grouped.expectedCounts[r], single.expectedCounts[r]), kTolerance);
    }
    EXPECT_NEAR(grouped.logLikelihood, single.logLikelihood, kTolerance * std::abs(single.logLikelihood));
}

// A population-coded variable: no point is one-hot, so each is run alone
// (the messages into the other leaves are still narrowed to their evidence).
TEST(GroupedEvidence, EvidenceThatIsNotOneHotIsRunPointByPoint) {
    HiddenVariableModel model;
    for (DataVariable* v : model.setup.model->variables())
        if (v->quantity() == QStringLiteral("s")) v->setEncoding(DataVariable::Encoding::PopulationCode);
    auto* recorder = new RecordingTrainer("record", model.setup.trainer);
    recorder->setFactor(model.f2);
    const Round single = recordRound(model.setup, {recorder}, false);
    const Round grouped = recordRound(model.setup, {recorder}, true);
    EXPECT_EQ(grouped.calls[0], 1500);
    EXPECT_LE(relativeDifference(grouped.expectedCounts[0], single.expectedCounts[0]), kTolerance);
    EXPECT_NEAR(grouped.logLikelihood, single.logLikelihood, kTolerance * std::abs(single.logLikelihood));
}

}  // namespace
