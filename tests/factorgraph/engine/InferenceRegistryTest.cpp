// The one inference seam: settings text, the registry's checks, and that
// every method created through it gives exactly what the engine class
// behind it gives.
#include "factorgraph/engine/InferenceRegistry.h"

#include "RandomModels.h"
#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/JunctionTree.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>

namespace {

std::string problemOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(InferenceSettings, TextRoundTripsAndIgnoresCaseAndSpaces) {
    const InferenceSettings s = InferenceSettings::parse(" BP [ Schedule = seq , tol=1e-9 ]");
    EXPECT_EQ(s.method(), "bp");
    ASSERT_EQ(s.values().size(), 2u);
    EXPECT_EQ(*s.find("schedule"), "seq");
    EXPECT_EQ(*s.find("tol"), "1e-9");
    EXPECT_EQ(s.toString(), "bp[schedule=seq,tol=1e-9]");
    EXPECT_EQ(InferenceSettings::parse(s.toString()), s);
    EXPECT_EQ(InferenceSettings::parse("exact").toString(), "exact");
    EXPECT_EQ(InferenceSettings::parse("exact[]").toString(), "exact");
}

TEST(InferenceSettings, MalformedTextIsRefusedWithItsProblem) {
    for (const auto& [text, problem] : std::vector<std::pair<std::string, std::string>>{
             {"", "no method name"},
             {"[tol=1]", "no method name"},
             {"bp[tol=1", "no ']'"},
             {"bp[tol=1]x", "text after ']'"},
             {"bp[tol]", "'tol' is not key=value"},
             {"bp[=1]", "an entry without a key"},
             {"bp[tol=1,TOL=2]", "'tol' is given twice"},
             {"bp[a=[1]]", "brackets inside"},
         }) {
        const std::string m = problemOf([&] { InferenceSettings::parse(text); });
        EXPECT_NE(m.find("inference settings '" + text + "'"), std::string::npos) << m;
        EXPECT_NE(m.find(problem), std::string::npos) << text << ": " << m;
    }
}

TEST(InferenceSettings, NumbersAreWrittenShortestAndReadBackExactly) {
    for (double x : {0.0, 1e-9, 0.1, 1.0 / 3.0, 12345.678, 1e300}) {
        double back = -1;
        ASSERT_TRUE(InferenceSettings::parseNumber(InferenceSettings::formatNumber(x), back));
        EXPECT_EQ(back, x);
    }
    EXPECT_EQ(InferenceSettings::formatNumber(0.25), "0.25");
    double x = 0;
    EXPECT_FALSE(InferenceSettings::parseNumber("1,5", x));
    EXPECT_FALSE(InferenceSettings::parseNumber("", x));
    EXPECT_FALSE(InferenceSettings::parseNumber("2x", x));
}

TEST(InferenceRegistry, CanonicalFormHasEveryKeyInOrderWithDefaults) {
    EXPECT_EQ(InferenceRegistry::canonical("bp").toString(),
              "bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]");
    EXPECT_EQ(InferenceRegistry::canonical("maxprod[damping=.50,schedule=sequential,maxiter=20]").toString(),
              "maxprod[schedule=seq,tol=1e-09,maxiter=20,damping=0.5,threads=1,loopy=0]");
    EXPECT_EQ(InferenceRegistry::canonical("exact").toString(), "exact[maxentries=0]");
    EXPECT_EQ(InferenceRegistry::canonical("exact-map[maxentries=1e6]").toString(), "exact-map[maxentries=1000000]");
    // Canonical is a fixed point.
    for (const InferenceRegistry::Method& m : InferenceRegistry::methods()) {
        const InferenceSettings c = InferenceRegistry::canonical(m.name);
        EXPECT_EQ(InferenceRegistry::canonical(c.toString()), c) << m.name;
    }
}

TEST(InferenceRegistry, UnknownMethodsKeysAndValuesAreNamed) {
    for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
             {"gibbs", "unknown inference method 'gibbs' (known: bp, maxprod, exact, exact-map)"},
             {"bp[sweeps=3]", "inference method bp has no setting 'sweeps' (its settings: schedule, tol,"},
             {"exact[schedule=seq]", "inference method exact has no setting 'schedule' (its settings: maxentries)"},
             {"bp[schedule=random]", "schedule='random' is not seq, parallel or residual"},
             {"bp[damping=1]", "damping='1' is not a number in [0, 1)"},
             {"bp[tol=-1]", "tol='-1' is not a number >= 0"},
             {"bp[tol=nan]", "tol='nan' is not a number >= 0"},
             {"bp[maxiter=0]", "maxiter='0' is not an integer in [1, 2147483647]"},
             {"bp[threads=1.5]", "threads='1.5' is not an integer in [1, 64]"},
             {"bp[loopy=maybe]", "loopy='maybe' is not 0 or 1"},
             {"exact[maxentries=-1]", "maxentries='-1' is not an integer in [0, 1e+15]"},
         }) {
        const std::string m = problemOf([&] { InferenceRegistry::canonical(text); });
        EXPECT_NE(m.find(expected), std::string::npos) << text << ": " << m;
    }
}

TEST(InferenceRegistry, BpOptionsAndSettingsConvertBothWays) {
    BPOptions o;
    o.schedule = "residual";
    o.damping = 0.125;
    o.tolerance = 1e-12;
    o.maxIterations = 77;
    o.threads = 3;
    o.exactOnTrees = false;
    o.maxProduct = true;
    const InferenceSettings s = InferenceRegistry::fromBpOptions(o);
    EXPECT_EQ(s.toString(), "maxprod[schedule=residual,tol=1e-12,maxiter=77,damping=0.125,threads=3,loopy=1]");
    const BPOptions back = InferenceRegistry::bpOptions(s);
    EXPECT_EQ(back.schedule, o.schedule);
    EXPECT_EQ(back.damping, o.damping);
    EXPECT_EQ(back.tolerance, o.tolerance);
    EXPECT_EQ(back.maxIterations, o.maxIterations);
    EXPECT_EQ(back.threads, o.threads);
    EXPECT_EQ(back.exactOnTrees, o.exactOnTrees);
    EXPECT_EQ(back.maxProduct, o.maxProduct);
}

// Through the registry, each method gives the bits of the engine class behind it.
TEST(InferenceRegistry, EveryMethodGivesWhatItsEngineGives) {
    const DiscreteModel model = testmodels::randomLoopy(5, 8, 4);
    const CompiledGraph graph(model);
    for (const char* text : {"bp", "bp[schedule=parallel,threads=2]", "maxprod[damping=0.2]", "bp[schedule=residual]"}) {
        SCOPED_TRACE(text);
        const InferenceSettings settings = InferenceRegistry::canonical(text);
        InferenceControl control;
        control.factorBeliefs = true;
        const InferenceResult viaRegistry = InferenceRegistry::create(settings, graph)->run({}, control);
        BeliefPropagation bp(graph, InferenceRegistry::bpOptions(settings));
        const InferenceResult direct = bp.run();
        EXPECT_EQ(viaRegistry.marginals, direct.marginals);
        EXPECT_EQ(viaRegistry.factorBeliefs, direct.factorBeliefs);
        EXPECT_EQ(viaRegistry.logZ, direct.logZ);
        EXPECT_EQ(viaRegistry.map, direct.map);
        EXPECT_EQ(viaRegistry.iterations, direct.iterations);
        // Without factor beliefs asked for, none are computed; nothing else changes.
        control.factorBeliefs = false;
        const InferenceResult without = InferenceRegistry::create(settings, graph)->run({}, control);
        EXPECT_TRUE(without.factorBeliefs.empty());
        EXPECT_EQ(without.marginals, direct.marginals);
        EXPECT_EQ(without.logZ, direct.logZ);
        EXPECT_EQ(without.map, direct.map);
        EXPECT_EQ(without.iterations, direct.iterations);
    }
    const JunctionTree tree(model);
    const ExactResult sum = tree.run({}, JunctionTree::Mode::SumProduct, true);
    const InferenceResult exact = InferenceRegistry::create(InferenceRegistry::canonical("exact"), graph)->run({}, {});
    EXPECT_EQ(exact.marginals, sum.marginals);
    EXPECT_EQ(exact.logZ, sum.logZ);
    EXPECT_TRUE(exact.map.empty());
    const ExactResult max = tree.run({}, JunctionTree::Mode::MaxProduct, false);
    const InferenceResult map = InferenceRegistry::create(InferenceRegistry::canonical("exact-map"), graph)->run({}, {});
    EXPECT_EQ(map.marginals, max.maxMarginals);
    EXPECT_EQ(map.map, max.map);
    EXPECT_TRUE(map.exact);
}

TEST(InferenceRegistry, MessagesOnlyFromMessagePassingMethods) {
    const DiscreteModel model = testmodels::randomLoopy(2, 5, 2);
    const CompiledGraph graph(model);
    auto bp = InferenceRegistry::create(InferenceRegistry::canonical("bp"), graph);
    bp->run({});
    ASSERT_TRUE(bp->hasMessages());
    EXPECT_EQ(bp->factorToVariable(0).size, static_cast<std::size_t>(graph.edgeStates(0)));
    auto exact = InferenceRegistry::create(InferenceRegistry::canonical("exact"), graph);
    exact->run({});
    EXPECT_FALSE(exact->hasMessages());
    EXPECT_EQ(exact->factorToVariable(0).size, 0u);
}

// A trainer replaces tables in place between runs: every method sees them.
TEST(InferenceRegistry, RunsSeeTablesReplacedInThePlaceOfTheGraph) {
    DiscreteModel model;
    model.variables = {{"a", 2}, {"b", 2}};
    model.factors.push_back({{0, 1}, {1, 2, 3, 4}});
    CompiledGraph graph(model);
    for (const char* m : {"bp", "exact"}) {
        auto algorithm = InferenceRegistry::create(InferenceRegistry::canonical(m), graph);
        const double before = algorithm->run({}).marginals[0][0];
        const double t[] = {4, 3, 2, 1};
        graph.setFactorTable(0, t);
        const double after = algorithm->run({}).marginals[0][0];
        EXPECT_DOUBLE_EQ(before, 4.0 / 10.0) << m;
        EXPECT_DOUBLE_EQ(after, 6.0 / 10.0) << m;
        const double back[] = {1, 2, 3, 4};
        graph.setFactorTable(0, back);
    }
}

TEST(InferenceRegistry, AStopFlagEndsABpRunAfterItsSweep) {
    const DiscreteModel model = testmodels::randomLoopy(9, 10, 6);
    const CompiledGraph graph(model);
    std::atomic<bool> stop{true};
    InferenceControl control;
    control.stop = &stop;
    const InferenceResult r =
        InferenceRegistry::create(InferenceRegistry::canonical("bp[tol=0,maxiter=1000]"), graph)->run({}, control);
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.iterations, 1);
}

}  // namespace
