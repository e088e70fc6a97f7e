#include "FactorGraphTestUtil.h"

#include "factorgraph/engine/ExactInference.h"
#include "factorgraph/engine/FactorMessageRule.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <numeric>

namespace {

// A node type with its own message rule (Table 2.3): its messages say
// "state 0, three to one", whatever its table holds.
class InsistentFactor : public FactorNode {
    struct Rule : FactorMessageRule {
        void messages(const double*, const int* dims, int degree, const double* const*, double* const* out,
                      int onlyAxis, bool) const override {
            for (int a = 0; a < degree; ++a)
                if (onlyAxis < 0 || onlyAxis == a)
                    for (int x = 0; x < dims[a]; ++x) out[a][x] = x == 0 ? 3.0 : 1.0;
        }
    };

public:
    using FactorNode::FactorNode;
    std::shared_ptr<const FactorMessageRule> messageRule() const override { return std::make_shared<Rule>(); }
};

TEST(FactorGraphInference, ANodeTypeWithItsOwnMessageRuleIsUsedByInference) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 3);
    auto* f = new InsistentFactor("insistent", &g);
    f->connect(a);
    f->connect(b);
    g.runInference();
    EXPECT_NEAR(g.marginal(a)[0], 0.75, 1e-12);
    EXPECT_NEAR(g.marginal(b)[0], 0.6, 1e-12);  // 3 / (3 + 1 + 1)
}

TEST(FactorGraphEditing, ConnectingAVariableKeepsTheGlobalFunction) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        FactorGraph g;
        buildRandomGraph(g, 5, 5, seed);
        std::mt19937 rng(seed);
        FactorNode* f = g.factors()[rng() % g.factors().size()];
        VariableNode* extra = nullptr;
        for (VariableNode* v : g.variables())
            if (f->axisOf(v) < 0) extra = v;
        if (!extra) continue;
        std::vector<std::map<const VariableNode*, int>> points;
        std::vector<double> before;
        for (int k = 0; k < 30; ++k) {
            points.push_back(randomAssignment(g, rng));
            before.push_back(globalFunction(g, points.back()));
        }
        const std::vector<double> oldTable = f->table();
        const std::vector<VariableNode*> oldVars = f->variables();
        f->connect(extra, static_cast<int>(rng() % static_cast<unsigned>(f->dimensionality() + 1)));
        // The global function at every full assignment is what it was ...
        for (std::size_t k = 0; k < points.size(); ++k)
            EXPECT_DOUBLE_EQ(globalFunction(g, points[k]), before[k]) << "seed " << seed;
        // ... because the factor is constant along the new axis.
        for (std::size_t k = 0; k < points.size(); ++k) {
            std::vector<int> oldStates;
            for (VariableNode* v : oldVars) oldStates.push_back(points[k].at(v));
            std::size_t index = 0, stride = 1;
            for (std::size_t i = 0; i < oldVars.size(); ++i) {
                index += static_cast<std::size_t>(oldStates[i]) * stride;
                stride *= static_cast<std::size_t>(oldVars[i]->states());
            }
            for (int st = 0; st < extra->states(); ++st) {
                std::vector<int> states;
                for (VariableNode* v : f->variables()) states.push_back(v == extra ? st : points[k].at(v));
                EXPECT_EQ(f->entry(states), oldTable[index]);
            }
        }
    }
}

TEST(FactorGraphEditing, DisconnectingSumsTheAxisOut) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 3);
    FactorNode* f = g.addFactor("f", {a, b});
    f->setTable({1, 2, 3, 4, 5, 6});  // f(a, b) = 1 + a + 2b
    f->disconnect(b);
    EXPECT_EQ(f->dimensionality(), 1);
    EXPECT_EQ(f->table(), std::vector<double>({1 + 3 + 5, 2 + 4 + 6}));
}

TEST(FactorGraphEditing, ResizingAVariableResamplesEveryConnectedFactor) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 4);
    VariableNode* b = g.addVariable("b", 2);
    FactorNode* f1 = g.addFactor("f1", {a, b});
    FactorNode* f2 = g.addFactor("f2", {b, a});
    f1->fillRandom(1);
    f2->fillRandom(2);
    const std::vector<double> t1 = f1->table();
    a->setStates(8);
    EXPECT_EQ(f1->dims(), std::vector<int>({8, 2}));
    EXPECT_EQ(f2->dims(), std::vector<int>({2, 8}));
    EXPECT_EQ(f1->tableSize(), 16u);
    a->setStates(4);  // back: linear interpolation at the old centres is not exact, but close
    for (std::size_t i = 0; i < t1.size(); ++i) EXPECT_NEAR(f1->table()[i], t1[i], 0.5);
    EXPECT_THROW(a->setStates(0), FWError);
    // A table that is linear along the axis keeps its values between the outer centres.
    FactorNode* lin = g.addFactor("lin", {a});
    lin->setTable({1, 2, 3, 4});
    a->setStates(7);
    const std::vector<double>& t = lin->table();
    // The outermost new centres lie beyond the old ones and are clamped.
    for (std::size_t i = 2; i + 2 < t.size(); ++i) EXPECT_NEAR(t[i + 1] - t[i], t[i] - t[i - 1], 1e-12);
}

TEST(FactorGraphEditing, ReorderingAxesPermutesTheTable) {
    FactorGraph g;
    buildRandomGraph(g, 3, 0, 7);
    auto vars = g.variables();
    FactorNode* f = g.addFactor("f", {vars[0], vars[1], vars[2]});
    f->fillRandom(3);
    std::vector<double> old = f->table();
    std::vector<int> oldDims = f->dims();
    f->reorderAxes({2, 0, 1});
    EXPECT_EQ(f->variables(), std::vector<VariableNode*>({vars[2], vars[0], vars[1]}));
    for (int x = 0; x < oldDims[0]; ++x)
        for (int y = 0; y < oldDims[1]; ++y)
            for (int z = 0; z < oldDims[2]; ++z)
                EXPECT_EQ(f->entry({z, x, y}), old[static_cast<std::size_t>(x + oldDims[0] * (y + oldDims[1] * z))]);
    EXPECT_THROW(f->reorderAxes({0, 0, 1}), FWError);
}

TEST(FactorGraphEditing, DeletingAVariableDeletesItsConnections) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 3);
    FactorNode* f = g.addFactor("f", {a, b});
    f->setTable({1, 2, 3, 4, 5, 6});
    delete b;
    EXPECT_EQ(f->variables(), std::vector<VariableNode*>({a}));
    EXPECT_EQ(f->table(), std::vector<double>({9, 12}));
    delete f;
    EXPECT_EQ(g.factors().size(), 0u);
    EXPECT_EQ(g.variables().size(), 1u);
}

TEST(FactorGraphEditing, RefusesBadEdits) {
    FactorGraph g, other;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* foreign = other.addVariable("x", 2);
    FactorNode* f = g.addFactor("f", {a});
    EXPECT_THROW(f->connect(a), FWError);
    EXPECT_THROW(f->connect(foreign), FWError);
    EXPECT_THROW(f->setTable({1, 2, 3}), FWError);
    EXPECT_THROW(f->setTable({1, -2}), FWError);
    EXPECT_THROW(f->setTable({1, std::nan("")}), FWError);
    EXPECT_THROW(f->setEntry({5}, 1.0), FWError);
    EXPECT_THROW(a->clamp(2), FWError);
    EXPECT_THROW(a->setSoftEvidence({0, 0}), FWError);
    EXPECT_THROW(a->setSoftEvidence({1, 2, 3}), FWError);
}

TEST(FactorGraphEditing, NormaliseAlongAnAxisMakesACpd) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 3);
    FactorNode* f = g.addFactor("f", {a, b});
    f->setTable({1, 3, 0, 0, 2, 2});
    f->normalizeAlong(0);
    EXPECT_EQ(f->table(), std::vector<double>({0.25, 0.75, 0, 0, 0.5, 0.5}));  // the unseen slice stays zero
    f->normalize();
    EXPECT_NEAR(std::accumulate(f->table().begin(), f->table().end(), 0.0), 1.0, 1e-15);
}

TEST(FactorGraphInference, ObjectsGiveTheEnginesExactMarginalsOnATree) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 3);
    VariableNode* c = g.addVariable("c", 2);
    g.addFactor("fab", {a, b})->fillRandom(1);
    g.addFactor("fbc", {b, c})->fillRandom(2);
    g.addFactor("fa", {a})->fillRandom(3);
    c->clamp(1);
    const InferenceResult& r = g.runInference();
    const ExactResult exact = ExactInference::run(g.toDiscreteModel(), g.collectEvidence());
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t s = 0; s < exact.marginals[i].size(); ++s)
            EXPECT_NEAR(r.marginals[i][s], exact.marginals[i][s], 1e-12);
    EXPECT_NEAR(r.logZ, exact.logZ, 1e-12);
    EXPECT_EQ(g.marginal(c), std::vector<double>({0, 1}));
    // Messages are there for the message display, normalised.
    const std::vector<double> m = g.factorToVariableMessage(g.factors()[0], b);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_NEAR(m[0] + m[1] + m[2], 1.0, 1e-12);
    EXPECT_EQ(g.variableToFactorMessage(b, g.factors()[0]).size(), 3u);
}

TEST(FactorGraphInference, ATableEditInvalidatesTheResultButNotTheStructure) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    FactorNode* f = g.addFactor("f", {a});
    f->setTable({1, 3});
    g.runInference();
    EXPECT_NEAR(g.marginal(a)[1], 0.75, 1e-15);
    f->setTable({3, 1});
    EXPECT_TRUE(g.marginal(a).empty());
    g.runInference();
    EXPECT_NEAR(g.marginal(a)[1], 0.25, 1e-15);
}

TEST(FactorGraphInference, ExactAndMaxProductMethods) {
    FactorGraph g;
    VariableNode* a = g.addVariable("a", 2);
    VariableNode* b = g.addVariable("b", 2);
    g.addFactor("f", {a, b})->setTable({1, 2, 3, 10});
    g.setInference("exact");
    EXPECT_NEAR(g.runInference().marginals[0][1], 12.0 / 16.0, 1e-15);
    g.setInference("maxprod");
    EXPECT_EQ(g.runInference().map, std::vector<int>({1, 1}));
}

}  // namespace
