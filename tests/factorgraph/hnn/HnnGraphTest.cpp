// The hierarchical navigation network as an ordinary factor graph: belief
// propagation with the HNN nodes' rules reproduces HnnNetwork::propagate,
// the binding converts between the graph and the compiled network, and
// incomplete graphs are refused with messages that say what is wrong.
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "factorgraph/engine/InferenceSettings.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnGraphBuilder.h"
#include "factorgraph/hnn/HnnNetwork.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableFactory.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace {

std::vector<double> normalised(std::vector<double> x) {
    const double sum = std::accumulate(x.begin(), x.end(), 0.0);
    for (double& v : x) v /= sum;
    return x;
}

void expectNear(const std::vector<double>& actual, const std::vector<double>& expected, double tol,
                const std::string& what) {
    ASSERT_EQ(actual.size(), expected.size()) << what;
    for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tol) << what << " entry " << i;
}

// Random tables (entries in (0, 1]) in every map, instructor and G.
void fillRandomTables(const HnnGraphBinding& b, std::uint64_t seed) {
    for (int h = -1; h + 1 < b.levelCount(); ++h) {
        b.positionMap(h)->fillRandom(seed++);
        b.destinationMap(h)->fillRandom(seed++);
    }
    for (int h = 0; h + 1 < b.levelCount(); ++h) b.instructor(h)->fillRandom(seed++);
    b.actionInstructor()->fillRandom(seed++);
}

void expectSameNetwork(const HnnNetwork& a, const HnnNetwork& b) {
    ASSERT_EQ(a.shape().levels, b.shape().levels);
    ASSERT_EQ(a.shape().positions, b.shape().positions);
    ASSERT_EQ(a.shape().actions, b.shape().actions);
    EXPECT_EQ(a.destinationWeight(), b.destinationWeight());
    for (int h = -1; h + 1 < a.levelCount(); ++h) {
        EXPECT_EQ(a.positionMap(h).weights, b.positionMap(h).weights) << "V(" << h << ")";
        EXPECT_EQ(a.destinationMap(h).weights, b.destinationMap(h).weights) << "W(" << h << ")";
    }
    for (int h = 0; h + 1 < a.levelCount(); ++h) EXPECT_EQ(a.instructor(h), b.instructor(h)) << "F(" << h << ")";
    EXPECT_EQ(a.actionInstructor(), b.actionInstructor());
}

// The compiled network computing every term, as the node rules do: the
// default drops the terms below HnnNetwork::defaultRelativeCutoff.
HnnNetwork compiledWithEveryTerm(const HnnGraphBinding& b) {
    HnnNetwork network = b.compile();
    network.setRelativeCutoff(0);
    return network;
}

// BP's messages and beliefs against one directed pass of the compiled
// network, for one position and destination.
void expectGraphMatchesNetwork(FactorGraph& graph, const HnnGraphBinding& b, const HnnNetwork& network, int position,
                               int destination, double tol, bool trained = true) {
    const std::string pair = "position " + std::to_string(position) + ", destination " + std::to_string(destination);
    HnnGraphBinding(graph).setPositionAndDestination(position, destination);
    const InferenceResult& r = graph.runInference();
    EXPECT_TRUE(r.converged) << pair;
    // The factors are in the flow's order: one sweep, and one to confirm.
    EXPECT_EQ(r.iterations, 2) << pair;
    HnnNetwork::Messages m;
    network.propagate(position, destination, m);
    const std::vector<double> a = normalised(m.a);
    if (trained) {
        // A comparison that means something: the network prefers some actions.
        const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
        EXPECT_GT(*hi - *lo, 1e-3) << pair;
    }
    expectNear(normalised(graph.factorToVariableMessage(b.actionInstructor(), b.action())), a, tol, "G -> A, " + pair);
    expectNear(graph.marginal(b.action()), a, tol, "A's belief, " + pair);
    for (int h = 0; h < b.levelCount(); ++h) {
        const std::string level = " at level " + std::to_string(h) + ", " + pair;
        expectNear(graph.marginal(b.position(h)), normalised(m.p[static_cast<std::size_t>(h)]), tol, "p" + level);
        expectNear(graph.marginal(b.destination(h)), normalised(m.d[static_cast<std::size_t>(h)]), tol, "d" + level);
        expectNear(graph.marginal(b.subgoal(h)), normalised(m.s[static_cast<std::size_t>(h)]), tol, "s" + level);
        // What each variable forwards is what reached it from upstream.
        expectNear(graph.variableToFactorMessage(b.subgoal(h), h == 0 ? static_cast<FactorNode*>(b.actionInstructor())
                                                                      : b.instructor(h - 1)),
                   normalised(m.s[static_cast<std::size_t>(h)]), tol, "S -> below" + level);
        if (h + 1 < b.levelCount())
            expectNear(normalised(graph.factorToVariableMessage(b.instructor(h), b.instruction(h))),
                       normalised(m.g[static_cast<std::size_t>(h)]), tol, "g" + level);
    }
}

TEST(HnnGraph, BeliefPropagationReproducesTheCompiledNetworksPass) {
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("hnn"), &root);
    buildHnnGraph(*graph, 9, 4, {9, 4, 2});
    HnnGraphBinding b(*graph);
    fillRandomTables(b, 7);
    const HnnNetwork network = compiledWithEveryTerm(b);
    EXPECT_EQ(network.destinationWeight(), 0.9);
    for (const auto& [position, destination] :
         std::vector<std::pair<int, int>>{{0, 8}, {4, 4}, {8, 0}, {2, 6}, {5, 1}, {3, 7}})
        expectGraphMatchesNetwork(*graph, b, network, position, destination, 1e-9);
}

TEST(HnnGraph, OtherShapesAndDestinationWeightsMatchToo) {
    struct Case {
        int positions, actions;
        std::vector<int> levels;
        double alpha;
    };
    for (const Case& c : {Case{6, 3, {6}, 0.9}, Case{12, 5, {8, 5, 3, 2}, 0.6}, Case{7, 2, {3, 7}, 1.0},
                          Case{10, 4, {10, 6}, 0.0}}) {
        FactorGraph graph(QStringLiteral("hnn"));
        buildHnnGraph(graph, c.positions, c.actions, c.levels, c.alpha);
        HnnGraphBinding b(graph);
        fillRandomTables(b, 100 + static_cast<std::uint64_t>(c.levels.size()));
        const HnnNetwork network = compiledWithEveryTerm(b);
        EXPECT_EQ(network.destinationWeight(), c.levels.size() > 1 ? c.alpha : 0.9);
        for (int x = 0; x < c.positions; x += 3)
            expectGraphMatchesNetwork(graph, b, network, x, c.positions - 1 - x, 1e-9);
    }
}

TEST(HnnGraph, MaxProductSendsTheSameMessages) {
    FactorGraph graph(QStringLiteral("hnn"));
    buildHnnGraph(graph, 9, 4, {9, 4, 2});
    HnnGraphBinding b(graph);
    fillRandomTables(b, 21);
    b.setPositionAndDestination(1, 7);
    graph.runInference();
    const std::vector<double> sumProduct = graph.factorToVariableMessage(b.actionInstructor(), b.action());
    graph.setInference("maxprod[schedule=seq,loopy=1,tol=1e-12,maxiter=200]");
    graph.runInference();
    expectNear(graph.factorToVariableMessage(b.actionInstructor(), b.action()), sumProduct, 1e-12, "G -> A");
}

TEST(HnnGraph, TheParallelScheduleOnTwoThreadsReachesTheSameFixedPoint) {
    FactorGraph graph(QStringLiteral("hnn"));
    buildHnnGraph(graph, 9, 4, {9, 4, 2});
    HnnGraphBinding b(graph);
    fillRandomTables(b, 33);
    b.setPositionAndDestination(6, 2);
    graph.runInference();
    const std::vector<double> sequential = graph.factorToVariableMessage(b.actionInstructor(), b.action());
    graph.setInference("bp[schedule=parallel,threads=2,loopy=1,tol=1e-12,maxiter=200]");
    const InferenceResult& r = graph.runInference();
    EXPECT_TRUE(r.converged);
    expectNear(graph.factorToVariableMessage(b.actionInstructor(), b.action()), sequential, 1e-12, "G -> A");
}

TEST(HnnGraph, TheBuilderLaysOutNamesAndInitialisesAsTheCompiledNetwork) {
    FactorGraph graph(QStringLiteral("hnn"));
    buildHnnGraph(graph, 9, 4, {9, 4, 2}, 0.75);
    EXPECT_EQ(graph.inference().method(), "bp");
    EXPECT_EQ(graph.inference().toString(),
              InferenceRegistry::canonical(InferenceSettings::parse(hnnGraphInference)).toString());
    HnnGraphBinding b(graph);
    EXPECT_EQ(b.position(-1)->name(), QStringLiteral("position"));
    EXPECT_EQ(b.destination(-1)->name(), QStringLiteral("destination"));
    EXPECT_EQ(b.instructor(1)->name(), QStringLiteral("F(1)"));
    EXPECT_EQ(b.sum(2)->name(), QStringLiteral("+(2)"));
    EXPECT_EQ(b.sum(2)->dimensionality(), 2);
    EXPECT_EQ(b.sum(0)->dimensionality(), 3);
    EXPECT_EQ(b.positionMap(-1)->name(), QStringLiteral("V(-1)"));
    EXPECT_EQ(b.action()->name(), QStringLiteral("A"));
    EXPECT_EQ(b.actionInstructor()->name(), QStringLiteral("G"));
    EXPECT_EQ(HnnGraphBinding::label(*b.position(-1)), QStringLiteral("P(-1)"));
    EXPECT_EQ(HnnGraphBinding::label(*b.instruction(1)), QStringLiteral("g(1)"));

    // The initial tables are HnnNetwork's.
    HnnShape shape;
    shape.positions = 9;
    shape.actions = 4;
    shape.levels = {9, 4, 2};
    HnnNetwork fresh(shape);
    fresh.setDestinationWeight(0.75);
    expectSameNetwork(b.compile(), fresh);
    for (int h = 0; h < 3; ++h)
        for (double x : b.sum(h)->table()) EXPECT_EQ(x, 1.0);

    // No two node items overlap (items are about 100 x 50; 40 units apart
    // at least in one direction).
    std::vector<Node*> nodes;
    for (FWSerializable* c : graph.children()) nodes.push_back(dynamic_cast<Node*>(c));
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = i + 1; j < nodes.size(); ++j) {
            const QPointF d = nodes[i]->position() - nodes[j]->position();
            EXPECT_TRUE(std::abs(d.x()) >= 140 || std::abs(d.y()) >= 90)
                << nodes[i]->name().toStdString() << " and " << nodes[j]->name().toStdString();
        }
    // The position side left of the destination side, higher levels above.
    EXPECT_LT(b.position(1)->position().x(), b.destination(1)->position().x());
    EXPECT_LT(b.position(2)->position().y(), b.position(1)->position().y());
    EXPECT_GT(b.action()->position().y(), b.position(0)->position().y());
}

TEST(HnnGraph, CompileAndStoreRoundTripAndTheSetupFileKeepsTheNetwork) {
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("hnn"), &root);
    buildHnnGraph(*graph, 9, 4, {9, 4, 2});
    HnnGraphBinding b(*graph);
    fillRandomTables(b, 3);
    HnnNetwork learned = b.compile();
    // "Learning": change every table and the weight.
    for (int h = -1; h + 1 < learned.levelCount(); ++h) {
        for (double& x : learned.positionMap(h).weights) x *= 0.5;
        for (double& x : learned.destinationMap(h).weights) x = x * x;
    }
    for (int h = 0; h + 1 < learned.levelCount(); ++h) learned.instructor(h)[3] = 0.0;
    learned.actionInstructor()[0] = 2.5;
    learned.setDestinationWeight(0.8);
    b.store(learned);
    expectSameNetwork(b.compile(), learned);
    for (int h = 0; h < 3; ++h) EXPECT_EQ(b.sum(h)->destinationWeight(), 0.8);
    expectSameNetwork(HnnGraphBinding(*graph).compile(), learned);

    auto loaded = roundTrip(root);
    auto* loadedGraph = dynamic_cast<FactorGraph*>(loaded->findByName(QStringLiteral("hnn")));
    ASSERT_NE(loadedGraph, nullptr);
    EXPECT_EQ(loadedGraph->inference().toString(), graph->inference().toString());
    HnnGraphBinding again(*loadedGraph);
    expectSameNetwork(again.compile(), learned);
    EXPECT_EQ(again.instructor(1)->level(), 1);
    EXPECT_EQ(again.positionMap(-1)->level(), -1);
    EXPECT_EQ(again.instructor(0)->getType(), QStringLiteral("HnnInstructorNode"));
    // And the loaded graph infers what the network computes.
    expectGraphMatchesNetwork(*loadedGraph, again, learned, 2, 7, 1e-9);

    // A network of another shape is refused, the graph keeps its tables.
    HnnShape other = learned.shape();
    other.levels[1] = 5;
    const std::string m = messageOf([&] { b.store(HnnNetwork(other)); });
    EXPECT_NE(m.find("another shape"), std::string::npos) << m;
    expectSameNetwork(b.compile(), learned);
}

TEST(HnnGraph, TheBindingRefusesIncompleteOrMiswiredGraphs) {
    auto fresh = [](FactorGraph& g) { buildHnnGraph(g, 9, 4, {9, 4, 2}); };
    auto bindError = [](FactorGraph& g) { return messageOf([&] { HnnGraphBinding b(g); }); };
    auto expectContains = [](const std::string& message, const std::string& part) {
        EXPECT_NE(message.find(part), std::string::npos) << "expected '" << part << "' in: " << message;
    };
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        delete HnnGraphBinding(g).instructor(1);
        const std::string m = bindError(g);
        expectContains(m, "graph 'maze'");
        expectContains(m, "lacks F(1)");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        HnnGraphBinding b(g);
        delete b.action();
        delete b.subgoal(0);
        expectContains(bindError(g), "lacks S(0), A");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        EXPECT_NE(bindError(g).find("no P(0), D(0) or S(0)"), std::string::npos);
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        auto* twin = new HnnInstructorNode(QStringLiteral("another F"), &g);
        twin->setLevel(0);
        expectContains(bindError(g), "two nodes are F(0) and F(0) ('another F')");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        auto* stray = new HnnInstructorNode(QStringLiteral("F(2)"), &g);
        stray->setLevel(2);
        expectContains(bindError(g), "F(2) lies outside the network");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        HnnGraphBinding(g).destination(1)->setStates(5);
        expectContains(bindError(g), "D(1) has 5 states, but P(1) has 4");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        HnnGraphBinding(g).positionMap(0)->reorderAxes({1, 0});
        expectContains(bindError(g), "V(0) must connect P(1), P(0) in this order (the output first), but connects P(0), P(1)");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        HnnGraphBinding b(g);
        b.sum(0)->disconnect(b.instruction(0));
        expectContains(bindError(g), "+(0) must connect S(0), D(0), g(0)");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        g.addFactor(QStringLiteral("prior"), {HnnGraphBinding(g).position(0)});
        expectContains(bindError(g), "'prior' is connected to P(0) but is not a node of the network");
    }
    {
        // Other nodes may share the graph.
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        g.addFactor(QStringLiteral("unrelated"), {g.addVariable(QStringLiteral("x"), 2)});
        EXPECT_EQ(bindError(g), "(no error)");
    }
    {
        FactorGraph g(QStringLiteral("maze"));
        fresh(g);
        HnnGraphBinding b(g);
        b.sum(1)->setDestinationWeight(0.5);
        const std::string m = messageOf([&] { b.compile(); });
        expectContains(m, "+(1) has the destination weight 0.5");
        EXPECT_NE(messageOf([&] { b.setPositionAndDestination(9, 0); }).find("P(-1) ('position') has no state 9"),
                  std::string::npos);
    }
}

TEST(HnnGraph, AnUntrainedNetworkRunsAndProposesEveryActionAlike) {
    FactorGraph graph(QStringLiteral("hnn"));
    buildHnnGraph(graph, 9, 4, {9, 4, 2});
    HnnGraphBinding b(graph);
    b.setPositionAndDestination(0, 8);
    const InferenceResult& r = graph.runInference();
    EXPECT_TRUE(r.converged);
    EXPECT_TRUE(std::isfinite(r.logZ));
    expectNear(normalised(graph.factorToVariableMessage(b.actionInstructor(), b.action())),
               std::vector<double>(4, 0.25), 1e-15, "G -> A");
    expectNear(graph.marginal(b.action()), std::vector<double>(4, 0.25), 1e-15, "A");
    // The compiled network agrees wherever it sends something: its + nodes
    // count the all-zero instructions as uniform too.
    const HnnNetwork network = b.compile();
    HnnNetwork::Messages m;
    network.propagate(0, 8, m);
    for (double x : m.a) EXPECT_EQ(x, 0.0);
    for (int h = 0; h < 3; ++h)
        expectNear(graph.marginal(b.subgoal(h)), normalised(m.s[static_cast<std::size_t>(h)]), 1e-12,
                   "s at level " + std::to_string(h));
}

TEST(HnnGraph, NodeParametersAreValidatedAndTheBuilderRefusesBadShapes) {
    FactorGraph graph(QStringLiteral("hnn"));
    auto* s = new HnnSubgoalNode(QStringLiteral("S"), &graph);
    EXPECT_NE(messageOf([&] { s->setLevel(-1); }).find("parameter 'level': the level must lie in [0, 255], not -1"),
              std::string::npos);
    auto* p = new HnnPositionNode(QStringLiteral("P"), &graph);
    p->setLevel(-1);
    EXPECT_EQ(p->level(), -1);
    auto* plus = new HnnSumNode(QStringLiteral("+"), &graph);
    EXPECT_EQ(plus->destinationWeight(), 0.9);
    EXPECT_NE(messageOf([&] { plus->setDestinationWeight(1.5); }).find("destinationWeight"), std::string::npos);
    EXPECT_EQ(plus->destinationWeight(), 0.9);
    EXPECT_NE(messageOf([&] { buildHnnGraph(graph, 9, 4, {9}); }).find("holds HNN nodes already"), std::string::npos);

    FactorGraph empty(QStringLiteral("maze"));
    const std::string shape = messageOf([&] { buildHnnGraph(empty, 9, 4, {9, 0}); });
    EXPECT_NE(shape.find("graph 'maze'"), std::string::npos) << shape;
    EXPECT_NE(shape.find("level 1 must have between 1 and 4096 states"), std::string::npos) << shape;
    EXPECT_NE(messageOf([&] { buildHnnGraph(empty, 9, 4, {9}, -0.1); }).find("destination weight"), std::string::npos);
    EXPECT_NE(messageOf([&] { buildHnnGraph(empty, 9, 4, {2000, 2}); }).find("+(0) would have"), std::string::npos);
    EXPECT_TRUE(empty.children().empty());

    // Every type is registered under its own name, below VariableNode or FactorNode.
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    for (const char* type : {"HnnPositionNode", "HnnDestinationNode", "HnnSubgoalNode", "HnnInstructionNode",
                             "HnnActionNode"})
        EXPECT_TRUE(factory.isA(QLatin1String(type), QStringLiteral("VariableNode"))) << type;
    for (const char* type : {"HnnPositionMapNode", "HnnDestinationMapNode", "HnnInstructorNode", "HnnSumNode",
                             "HnnActionInstructorNode"})
        EXPECT_TRUE(factory.isA(QLatin1String(type), QStringLiteral("FactorNode"))) << type;
    EXPECT_TRUE(factory.isAbstract(QStringLiteral("HnnVariableNode")));
    EXPECT_TRUE(factory.isAbstract(QStringLiteral("HnnFactorNode")));
}

}  // namespace
