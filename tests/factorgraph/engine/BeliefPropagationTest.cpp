#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/FactorMessageRule.h"

#include "RandomModels.h"
#include "factorgraph/engine/ExactInference.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace {

using Schedule = std::string;
const Schedule kSequential = "seq", kParallel = "parallel", kResidual = "residual";

void expectNear(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b, double tol) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].size(), b[i].size()) << "item " << i;
        for (std::size_t k = 0; k < a[i].size(); ++k) EXPECT_NEAR(a[i][k], b[i][k], tol) << "item " << i << " entry " << k;
    }
}

// A rows x cols grid of pairwise factors plus unary factors (loopy).
DiscreteModel grid(int rows, int cols, int states, unsigned seed) {
    std::mt19937 rng(seed);
    DiscreteModel m;
    for (int i = 0; i < rows * cols; ++i) m.variables.push_back({"g" + std::to_string(i), states});
    auto add = [&](std::vector<int> vars) {
        DiscreteFactor f;
        f.variables = std::move(vars);
        f.table = testmodels::randomTable(rng, m.tableSize(f));
        m.factors.push_back(std::move(f));
    };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int v = r * cols + c;
            add({v});
            if (c + 1 < cols) add({v, v + 1});
            if (r + 1 < rows) add({v, v + cols});
        }
    return m;
}

Evidence randomEvidence(const DiscreteModel& m, unsigned seed, bool hard) {
    std::mt19937 rng(seed);
    Evidence ev(m.variables.size());
    for (std::size_t v = 0; v < ev.size(); v += 3) {
        const auto n = static_cast<std::size_t>(m.variables[v].states);
        if (hard) {
            ev[v].assign(n, 0.0);
            ev[v][rng() % n] = 1.0;
        } else {
            ev[v] = testmodels::randomTable(rng, n);
        }
    }
    return ev;
}

TEST(BeliefPropagation, TreeMarginalsFactorBeliefsAndLogZEqualEnumeration) {
    for (unsigned seed = 1; seed <= 12; ++seed) {
        const DiscreteModel m = testmodels::randomTree(seed, 8);
        CompiledGraph g(m);
        ASSERT_TRUE(g.isForest());
        BeliefPropagation bp(g);
        const InferenceResult r = bp.run();
        const ExactResult ex = ExactInference::run(m);
        EXPECT_TRUE(r.exact);
        EXPECT_TRUE(r.converged);
        EXPECT_EQ(r.iterations, 1);
        expectNear(r.marginals, ex.marginals, 1e-9);
        expectNear(r.factorBeliefs, ex.factorBeliefs, 1e-9);
        EXPECT_NEAR(r.logZ, ex.logZ, 1e-9) << "seed " << seed;
    }
}

TEST(BeliefPropagation, IterativeSchedulesOnTreesConvergeToTheExactMarginals) {
    const DiscreteModel m = testmodels::randomTree(7, 10);
    CompiledGraph g(m);
    const ExactResult ex = ExactInference::run(m);
    for (Schedule s : {kSequential, kParallel}) {
        BPOptions o;
        o.exactOnTrees = false;
        o.schedule = s;
        BeliefPropagation bp(g, o);
        const InferenceResult r = bp.run();
        EXPECT_TRUE(r.converged);
        EXPECT_FALSE(r.exact);
        expectNear(r.marginals, ex.marginals, 1e-8);
        EXPECT_NEAR(r.logZ, ex.logZ, 1e-8);  // the Bethe free energy is exact on trees
    }
}

TEST(BeliefPropagation, LoopyFixedPointSatisfiesItsOwnMessageEquations) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const DiscreteModel m = testmodels::randomLoopy(seed, 8, 5);
        CompiledGraph g(m);
        ASSERT_FALSE(g.isForest());
        for (Schedule s : {kSequential, kParallel}) {
            BPOptions o;
            o.schedule = s;
            o.tolerance = 1e-12;
            o.damping = s == kParallel ? 0.3 : 0.0;
            BeliefPropagation bp(g, o);
            const InferenceResult r = bp.run();
            ASSERT_TRUE(r.converged) << "seed " << seed;
            for (int f = 0; f < g.factorCount(); ++f) {
                const DiscreteFactor& fac = m.factors[static_cast<std::size_t>(f)];
                const int d = g.degree(f);
                for (int k = 0; k < d; ++k) {
                    // eq. A.8 by direct summation from the final incoming messages.
                    std::vector<double> msg(static_cast<std::size_t>(g.factorDims(f)[k]), 0.0);
                    std::vector<int> st(static_cast<std::size_t>(d), 0);
                    for (double t : fac.table) {
                        double w = t;
                        for (int a = 0; a < d; ++a)
                            if (a != k) w *= bp.variableToFactor(bp.edgeOf(f, a))[static_cast<std::size_t>(st[static_cast<std::size_t>(a)])];
                        msg[static_cast<std::size_t>(st[static_cast<std::size_t>(k)])] += w;
                        for (int a = 0; a < d && ++st[static_cast<std::size_t>(a)] == g.factorDims(f)[a]; ++a)
                            st[static_cast<std::size_t>(a)] = 0;
                    }
                    double s = 0.0;
                    for (double x : msg) s += x;
                    const MessageView have = bp.factorToVariable(bp.edgeOf(f, k));
                    for (std::size_t x = 0; x < msg.size(); ++x) EXPECT_NEAR(have[x], msg[x] / s, 1e-9);
                }
            }
            // eq. A.7: each variable->factor message is the normalised product of the others.
            for (int v = 0; v < g.variableCount(); ++v)
                for (const int* e = g.variableEdgesBegin(v); e != g.variableEdgesEnd(v); ++e) {
                    std::vector<double> p(static_cast<std::size_t>(g.states(v)), 1.0);
                    for (const int* o2 = g.variableEdgesBegin(v); o2 != g.variableEdgesEnd(v); ++o2)
                        if (o2 != e)
                            for (std::size_t x = 0; x < p.size(); ++x) p[x] *= bp.factorToVariable(*o2)[x];
                    double s = 0.0;
                    for (double x : p) s += x;
                    for (std::size_t x = 0; x < p.size(); ++x) EXPECT_NEAR(bp.variableToFactor(*e)[x], p[x] / s, 1e-12);
                }
        }
    }
}

TEST(BeliefPropagation, DampingConvergesToTheSameFixedPoint) {
    const DiscreteModel m = testmodels::randomLoopy(11, 7, 4);
    CompiledGraph g(m);
    BPOptions o;
    o.tolerance = 1e-12;
    const InferenceResult plain = BeliefPropagation(g, o).run();
    o.damping = 0.6;
    const InferenceResult damped = BeliefPropagation(g, o).run();
    ASSERT_TRUE(plain.converged);
    ASSERT_TRUE(damped.converged);
    EXPECT_GT(damped.iterations, plain.iterations);
    expectNear(damped.marginals, plain.marginals, 1e-9);
    EXPECT_NEAR(damped.logZ, plain.logZ, 1e-9);
}

TEST(BeliefPropagation, SequentialAndParallelSchedulesReachTheSameFixedPoint) {
    const DiscreteModel m = grid(5, 5, 3, 4);
    CompiledGraph g(m);
    BPOptions o;
    o.tolerance = 1e-12;
    const InferenceResult a = BeliefPropagation(g, o).run();
    o.schedule = kParallel;
    const InferenceResult b = BeliefPropagation(g, o).run();
    ASSERT_TRUE(a.converged && b.converged);
    expectNear(a.marginals, b.marginals, 1e-9);
    expectNear(a.factorBeliefs, b.factorBeliefs, 1e-9);
    EXPECT_NEAR(a.logZ, b.logZ, 1e-9);
}

// The three ways to have factor beliefs: none; computed once after the last
// sweep (the default); computed every sweep and part of the stopping rule
// (libDAI's rule).
enum { kNoFactorBeliefs, kFactorBeliefsAtEnd, kFactorBeliefsEverySweep };
void setFactorBeliefs(BPOptions& o, int beliefs) {
    o.factorBeliefs = beliefs != kNoFactorBeliefs;
    o.factorBeliefsEverySweep = beliefs == kFactorBeliefsEverySweep;
}
std::string factorBeliefsName(int beliefs) {
    return beliefs == kNoFactorBeliefs ? "" : beliefs == kFactorBeliefsAtEnd ? ", factor beliefs" : ", factor beliefs every sweep";
}

// Runs `g` with 1 thread and with `threads`, expecting every output to be
// bit-identical: results, iteration counts, stopping state and the final
// messages.
void expectSameWithThreads(const CompiledGraph& g, BPOptions o, int threads, const std::string& what) {
    SCOPED_TRACE(what + ", " + std::to_string(threads) + " threads");
    o.threads = 1;
    BeliefPropagation one(g, o);
    const InferenceResult r1 = one.run();
    o.threads = threads;
    BeliefPropagation many(g, o);
    const InferenceResult r2 = many.run();
    EXPECT_EQ(r1.converged, r2.converged);
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_EQ(r1.marginals, r2.marginals);
    EXPECT_EQ(r1.factorBeliefs, r2.factorBeliefs);
    EXPECT_EQ(r1.logZ, r2.logZ);
    EXPECT_EQ(r1.maxDiff, r2.maxDiff);
    EXPECT_EQ(r1.map, r2.map);
    for (int e = 0; e < g.edgeCount(); ++e) {
        const MessageView a = one.factorToVariable(e), b = many.factorToVariable(e);
        ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin())) << "edge " << e;
    }
    // A second run on the same object (buffers reused) gives the same again.
    const InferenceResult again = many.run();
    EXPECT_EQ(again.iterations, r1.iterations);
    EXPECT_EQ(again.marginals, r1.marginals);
}

TEST(BeliefPropagation, ThreadsGiveBitIdenticalResultsInEveryConfiguration) {
    // Pairwise grids take the small-factor paths, the random loopy graph
    // (factors of degree 1..3, 2..4 states) the generic kernels.
    const std::vector<std::pair<std::string, DiscreteModel>> models = {
        {"binary grid", grid(12, 12, 2, 9)},
        {"ternary grid", grid(10, 10, 3, 5)},
        {"random loopy", testmodels::randomLoopy(17, 120, 90)},
    };
    for (const auto& [name, m] : models) {
        CompiledGraph g(m);
        for (int threads : {2, 3})
            for (double damping : {0.0, 0.2})
                for (bool maxProduct : {false, true})
                    for (int beliefs : {kNoFactorBeliefs, kFactorBeliefsAtEnd, kFactorBeliefsEverySweep})
                        for (int maxIterations : {1, 4, 200}) {  // stopped early; converged or not
                            BPOptions o;
                            o.schedule = kParallel;
                            o.damping = damping;
                            o.maxProduct = maxProduct;
                            setFactorBeliefs(o, beliefs);
                            o.maxIterations = maxIterations;
                            expectSameWithThreads(g, o, threads,
                                                  name + " damping " + std::to_string(damping) +
                                                      (maxProduct ? " max" : " sum") + factorBeliefsName(beliefs) +
                                                      " max-iter " + std::to_string(maxIterations));
                        }
    }
}

// Factor beliefs computed once after the last sweep are those computed
// every sweep (the same code on the same final messages); only the stopping
// rule differs: without the factor beliefs it tests the variable beliefs
// alone, so a run's reported change is never larger and it never needs more
// sweeps. Without them SEQFIX and residual BP also skip the messages in the
// belief pass between sweeps: the results must still be the same bits.
// Sum- and max-product, every schedule, small and generic factors and
// variables (the 10-state grid has no small ones).
TEST(BeliefPropagation, FactorBeliefsAtTheEndEqualThoseComputedEverySweep) {
    const std::vector<std::pair<std::string, DiscreteModel>> models = {
        {"ternary grid", grid(6, 6, 3, 21)},
        {"random loopy", testmodels::randomLoopy(23, 60, 45)},
        {"10-state grid", grid(4, 4, 10, 31)},
    };
    for (const auto& [name, m] : models) {
        CompiledGraph g(m);
        for (Schedule schedule : {kSequential, kParallel, kResidual})
            for (bool maxProduct : {false, true}) {
                SCOPED_TRACE(name + " " + schedule + (maxProduct ? " max" : " sum"));
                BPOptions o;
                o.schedule = schedule;
                o.maxProduct = maxProduct;
                o.tolerance = 0.0;  // the same sweeps in both modes
                o.maxIterations = 6;
                setFactorBeliefs(o, kFactorBeliefsAtEnd);
                const InferenceResult atEnd = BeliefPropagation(g, o).run();
                setFactorBeliefs(o, kFactorBeliefsEverySweep);
                const InferenceResult everySweep = BeliefPropagation(g, o).run();
                // 6 sweeps, or fewer where residual BP meets an exact fixed point.
                ASSERT_EQ(atEnd.iterations, everySweep.iterations);
                EXPECT_LE(atEnd.iterations, 6);
                ASSERT_EQ(atEnd.factorBeliefs.size(), m.factors.size());
                EXPECT_EQ(atEnd.factorBeliefs, everySweep.factorBeliefs);
                EXPECT_EQ(atEnd.marginals, everySweep.marginals);
                EXPECT_EQ(atEnd.logZ, everySweep.logZ);
                EXPECT_LE(atEnd.maxDiff, everySweep.maxDiff);
                // To convergence: the variable rule stops no later.
                o.tolerance = 1e-9;
                o.maxIterations = 1000;
                setFactorBeliefs(o, kFactorBeliefsAtEnd);
                const InferenceResult a = BeliefPropagation(g, o).run();
                setFactorBeliefs(o, kFactorBeliefsEverySweep);
                const InferenceResult b = BeliefPropagation(g, o).run();
                ASSERT_TRUE(a.converged && b.converged);
                EXPECT_LE(a.iterations, b.iterations);
                expectNear(a.marginals, b.marginals, 1e-8);
                expectNear(a.factorBeliefs, b.factorBeliefs, 1e-8);
            }
    }
}

// The message and belief buffers are allocated without zero-filling and
// first written by BPCore::resetMessages, also when a later run needs a
// buffer the earlier ones did not (factor beliefs, the parallel schedule's
// second buffer) or another thread count: whatever ran before on an
// object, a run equals that of a fresh object bit for bit.
TEST(BeliefPropagation, ReusedObjectsGiveWhatFreshOnesGiveWhateverRanBefore) {
    const DiscreteModel m = testmodels::randomLoopy(23, 80, 60);
    CompiledGraph g(m);
    BPOptions first;
    first.factorBeliefs = false;
    first.maxIterations = 3;
    BeliefPropagation reused(g, first);
    reused.run();  // sequential, one thread: no factor beliefs, no second buffer
    for (int threads : {2, 1, 3}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        BPOptions o;
        o.schedule = kParallel;
        o.threads = threads;
        o.maxIterations = 200;
        reused.setOptions(o);
        const InferenceResult a = reused.run();
        const InferenceResult b = BeliefPropagation(g, o).run();
        EXPECT_EQ(a.iterations, b.iterations);
        EXPECT_EQ(a.marginals, b.marginals);
        EXPECT_EQ(a.factorBeliefs, b.factorBeliefs);
        EXPECT_EQ(a.logZ, b.logZ);
        EXPECT_EQ(a.maxDiff, b.maxDiff);
        ASSERT_EQ(a.factorBeliefs.size(), static_cast<std::size_t>(g.factorCount()));
    }
}

TEST(BeliefPropagation, OnSweepReportsEverySweepAndStopsTheRunWhenAsked) {
    const DiscreteModel m = grid(10, 10, 3, 12);
    CompiledGraph g(m);
    for (Schedule schedule : {kSequential, kParallel})
        for (int threads : {1, 2})
            for (int beliefs : {kNoFactorBeliefs, kFactorBeliefsAtEnd, kFactorBeliefsEverySweep}) {
                if (schedule == kSequential && threads > 1) continue;
                SCOPED_TRACE(std::string(schedule == kParallel ? "parallel" : "sequential") + ", " +
                             std::to_string(threads) + " threads" + factorBeliefsName(beliefs));
                BPOptions o;
                o.schedule = schedule;
                o.threads = threads;
                setFactorBeliefs(o, beliefs);
                o.tolerance = 1e-12;
                // Every sweep is reported, in order, with the run's changes.
                std::vector<std::pair<int, double>> calls;
                o.onSweep = [&](int it, double diff) {
                    calls.emplace_back(it, diff);
                    return true;
                };
                const InferenceResult full = BeliefPropagation(g, o).run();
                ASSERT_TRUE(full.converged);
                EXPECT_FALSE(full.stopped);
                ASSERT_EQ(calls.size(), static_cast<std::size_t>(full.iterations));
                for (std::size_t k = 0; k < calls.size(); ++k) EXPECT_EQ(calls[k].first, static_cast<int>(k) + 1);
                EXPECT_EQ(calls.back().second, full.maxDiff);
                // Stopping after 4 sweeps gives what a 4-sweep limit gives.
                o.onSweep = [](int it, double) { return it < 4; };
                const InferenceResult stopped = BeliefPropagation(g, o).run();
                o.onSweep = nullptr;
                o.maxIterations = 4;
                const InferenceResult limited = BeliefPropagation(g, o).run();
                EXPECT_TRUE(stopped.stopped);
                EXPECT_FALSE(stopped.converged);
                EXPECT_FALSE(limited.stopped);
                EXPECT_EQ(stopped.iterations, 4);
                EXPECT_EQ(stopped.marginals, limited.marginals);
                EXPECT_EQ(stopped.factorBeliefs, limited.factorBeliefs);
                EXPECT_EQ(stopped.logZ, limited.logZ);
                EXPECT_EQ(stopped.maxDiff, limited.maxDiff);
            }
}

TEST(BeliefPropagation, ThreadsReportTheSameErrorAsOneThread) {
    // Clamping v to state 0 of a factor whose state-0 row is zero makes BP
    // meet probability zero; with such factors in both threads' halves the
    // error must still be the one a single thread meets first.
    DiscreteModel m = grid(8, 8, 2, 3);
    Evidence ev(m.variables.size());
    for (DiscreteFactor& f : m.factors)
        if (f.variables.size() == 2 && (f.variables[0] == 10 || f.variables[0] == 50)) {
            f.table[0] = 0.0;  // first variable varies fastest: entries (0, 0) and (0, 1)
            f.table[2] = 0.0;
            ev[static_cast<std::size_t>(f.variables[0])] = {1.0, 0.0};
        }
    CompiledGraph g(m);
    for (int beliefs : {kNoFactorBeliefs, kFactorBeliefsAtEnd, kFactorBeliefsEverySweep}) {
        BPOptions o;
        o.schedule = kParallel;
        setFactorBeliefs(o, beliefs);
        std::string expected;
        try {
            BeliefPropagation(g, o).run(ev);
        } catch (const FWError& e) {
            expected = e.what();
        }
        ASSERT_NE(expected, "") << "one thread did not fail";
        for (int threads : {2, 3}) {
            o.threads = threads;
            try {
                BeliefPropagation(g, o).run(ev);
                ADD_FAILURE() << threads << " threads did not fail";
            } catch (const FWError& e) {
                EXPECT_EQ(std::string(e.what()), expected) << threads << " threads";
            }
        }
    }
}

TEST(BeliefPropagation, MaxProductMapOnTreesHasTheOptimalScoreEvenWithTies) {
    for (unsigned seed = 1; seed <= 12; ++seed) {
        DiscreteModel m = testmodels::randomTree(seed, 7);
        if (seed % 2 == 0)  // tables of 1s and 2s: many tied optima
            for (DiscreteFactor& f : m.factors)
                for (double& x : f.table) x = x < 0.5 ? 1.0 : 2.0;
        CompiledGraph g(m);
        BPOptions o;
        o.maxProduct = true;
        const InferenceResult r = BeliefPropagation(g, o).run();
        const ExactResult ex = ExactInference::run(m);
        ASSERT_EQ(r.map.size(), m.variables.size());
        EXPECT_NEAR(ExactInference::logScore(m, {}, r.map), ex.mapLogScore, 1e-9) << "seed " << seed;
        EXPECT_NEAR(r.logZ, ex.mapLogScore, 1e-9);
        expectNear(r.marginals, ex.maxMarginals, 1e-9);
    }
}

TEST(BeliefPropagation, ClampingEvidenceEqualsConditioningByEnumeration) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const DiscreteModel m = testmodels::randomTree(seed, 6);
        const Evidence ev = randomEvidence(m, seed, true);
        CompiledGraph g(m);
        const InferenceResult r = BeliefPropagation(g).run(ev);
        const ExactResult ex = ExactInference::run(m, ev);
        expectNear(r.marginals, ex.marginals, 1e-9);
        expectNear(r.factorBeliefs, ex.factorBeliefs, 1e-9);
        EXPECT_NEAR(r.logZ, ex.logZ, 1e-9);  // log of Z * p(evidence)
    }
}

TEST(BeliefPropagation, SoftEvidenceMultipliesLikelihoodsIntoTheVariables) {
    const DiscreteModel m = testmodels::randomTree(21, 6);
    const Evidence ev = randomEvidence(m, 5, false);
    CompiledGraph g(m);
    const InferenceResult r = BeliefPropagation(g).run(ev);
    const ExactResult ex = ExactInference::run(m, ev);
    expectNear(r.marginals, ex.marginals, 1e-9);
    EXPECT_NEAR(r.logZ, ex.logZ, 1e-9);
    // Loopy graph: sequential BP with soft evidence still reaches a fixed
    // point close to the exact marginals.
    const DiscreteModel lm = testmodels::randomLoopy(3, 7, 3);
    CompiledGraph lg(lm);
    const InferenceResult lr = BeliefPropagation(lg).run(randomEvidence(lm, 8, false));
    EXPECT_TRUE(lr.converged);
    expectNear(lr.marginals, ExactInference::run(lm, randomEvidence(lm, 8, false)).marginals, 0.05);
}

TEST(BeliefPropagation, CpdFactorGivesTheExpectedConditionalOfEquation37) {
    // Fig. 3.10: P(A, B) with A in 4 states, B in 3; the input message on A
    // activates states 2 and 3 (1-based) by 50 %.
    DiscreteModel m;
    m.variables = {{"A", 4}, {"B", 3}};
    const std::vector<double> joint{0.10, 0.00, 0.05, 0.00,   // B = 0, A = 0..3
                                    0.05, 0.20, 0.05, 0.10,   // B = 1
                                    0.00, 0.20, 0.00, 0.20};  // B = 2
    m.factors.push_back({{0, 1}, joint, true});
    Evidence ev(2);
    ev[0] = {0.0, 0.5, 0.5, 0.0};
    CompiledGraph g(m);
    const InferenceResult r = BeliefPropagation(g).run(ev);
    // eq. 3.7: sum_i m(i) P(B | A = a_i), P(B | A) the row-normalised table.
    std::vector<double> expected(3, 0.0);
    for (int a = 0; a < 4; ++a) {
        double row = 0.0;
        for (int b = 0; b < 3; ++b) row += joint[static_cast<std::size_t>(a + 4 * b)];
        for (int b = 0; b < 3; ++b) expected[static_cast<std::size_t>(b)] += ev[0][static_cast<std::size_t>(a)] * joint[static_cast<std::size_t>(a + 4 * b)] / row;
    }
    // = 0.5 * (0, 0.5, 0.5) + 0.5 * (0.5, 0.5, 0) = (0.25, 0.5, 0.25)
    EXPECT_NEAR(expected[0], 0.25, 1e-15);
    for (std::size_t b = 0; b < 3; ++b) EXPECT_NEAR(r.marginals[1][b], expected[b], 1e-12);
    // Without CPD mode BP weights by P(A) (eq. 3.9):
    // (0.025, 0.125, 0.1) / 0.25 = (0.1, 0.5, 0.4).
    m.factors[0].cpd = false;
    CompiledGraph plain(m);
    const InferenceResult p = BeliefPropagation(plain).run(ev);
    EXPECT_NEAR(p.marginals[1][0], 0.1, 1e-12);
    EXPECT_NEAR(p.marginals[1][2], 0.4, 1e-12);
}

TEST(BeliefPropagation, CpdFactorOfDegreeThreeUsesOneNormalisedTablePerOutputAxis) {
    // Fig. 3.11: F_C = F / sum_c F, etc.; messages into A and B are soft.
    DiscreteModel m;
    m.variables = {{"A", 2}, {"B", 3}, {"C", 2}};
    std::mt19937 rng(17);
    DiscreteFactor f;
    f.variables = {0, 1, 2};
    f.table = testmodels::randomTable(rng, 12);
    f.table[1 + 2 * 2] = 0.0;  // (a=1, b=2, c=0) = 0 ...
    f.table[1 + 2 * 2 + 6] = 0.0;  // ... and (a=1, b=2, c=1): a zero slice along C
    f.cpd = true;
    m.factors.push_back(f);
    Evidence ev(3);
    ev[0] = {0.3, 0.7};
    ev[1] = {0.2, 0.5, 0.3};
    CompiledGraph g(m);
    const InferenceResult r = BeliefPropagation(g).run(ev);
    std::vector<double> expected(2, 0.0);
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 3; ++b) {
            const double s = f.table[static_cast<std::size_t>(a + 2 * b)] + f.table[static_cast<std::size_t>(a + 2 * b + 6)];
            for (int c = 0; c < 2; ++c) {
                const double cond = s > 0.0 ? f.table[static_cast<std::size_t>(a + 2 * b + 6 * c)] / s : 0.0;  // zero slice stays zero
                expected[static_cast<std::size_t>(c)] += ev[0][static_cast<std::size_t>(a)] * ev[1][static_cast<std::size_t>(b)] * cond;
            }
        }
    EXPECT_NEAR(r.marginals[2][0], expected[0] / (expected[0] + expected[1]), 1e-12);
    // The zero slice contributes nothing, so eq. 3.7 sums to less than 1 here.
    EXPECT_LT(expected[0] + expected[1], 1.0);
}

TEST(BeliefPropagation, LongChainDoesNotUnderflow) {
    const int n = 10000;
    const double a = 0.01, b = 0.001;
    DiscreteModel m;
    for (int i = 0; i < n; ++i) m.variables.push_back({"x" + std::to_string(i), 2});
    for (int i = 0; i + 1 < n; ++i) m.factors.push_back({{i, i + 1}, {a, b, b, a}, false});
    CompiledGraph g(m);
    const InferenceResult r = BeliefPropagation(g).run();
    ASSERT_TRUE(std::isfinite(r.logZ));
    // Z = 2 (a + b)^(n - 1) for this symmetric chain.
    EXPECT_NEAR(r.logZ, std::log(2.0) + (n - 1) * std::log(a + b), 1e-6);
    for (const auto& p : r.marginals) {
        ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]));
        EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);
        EXPECT_NEAR(p[0], 0.5, 1e-12);
    }
    // Clamping one end propagates without underflow either.
    Evidence ev(static_cast<std::size_t>(n));
    ev[0] = {1.0, 0.0};
    const InferenceResult c = BeliefPropagation(g).run(ev);
    EXPECT_NEAR(c.marginals[1][0], a / (a + b), 1e-12);
    EXPECT_TRUE(std::isfinite(c.logZ));
}

TEST(BeliefPropagation, ZeroProbabilityEvidenceAndAllZeroFactorsAreClearErrors) {
    DiscreteModel m;
    m.variables = {{"a", 2}, {"b", 2}, {"c", 2}};
    m.factors.push_back({{0, 1}, {1, 0, 0, 1}, false});  // a == b
    m.factors.push_back({{1, 2}, {1, 1, 1, 1}, false});
    CompiledGraph g(m);
    Evidence ev(3);
    ev[0] = {1, 0};
    ev[1] = {0, 1};
    try {
        BeliefPropagation(g).run(ev);
        FAIL() << "no error";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("evidence has probability zero"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ExactInference::run(m, ev), FWError);
    Evidence zero(3);
    zero[2] = {0, 0};
    EXPECT_THROW(BeliefPropagation(g).run(zero), FWError);
    m.factors.push_back({{2}, {0, 0}, false});
    CompiledGraph gz(m);
    try {
        BeliefPropagation(gz).run();
        FAIL() << "no error";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("factor 2: the table is all zero"), std::string::npos) << e.what();
    }
    BPOptions loopy;
    loopy.exactOnTrees = false;
    EXPECT_THROW(BeliefPropagation(gz, loopy).run(), FWError);
}

TEST(BeliefPropagation, HandlesIsolatedVariablesAndConstantFactors) {
    DiscreteModel m = testmodels::randomTree(3, 4);
    m.variables.push_back({"alone", 3});
    m.factors.push_back({{}, {2.5}, false});
    CompiledGraph g(m);
    Evidence ev(m.variables.size());
    ev.back() = {1.0, 3.0, 0.0};
    const InferenceResult r = BeliefPropagation(g).run(ev);
    const ExactResult ex = ExactInference::run(m, ev);
    expectNear(r.marginals, ex.marginals, 1e-9);
    EXPECT_NEAR(r.logZ, ex.logZ, 1e-9);
}

TEST(BeliefPropagation, SetFactorTableIsSeenByTheNextRun) {
    DiscreteModel m = testmodels::randomTree(2, 5);
    CompiledGraph g(m);
    BeliefPropagation bp(g);
    bp.run();
    std::mt19937 rng(99);
    m.factors[1].table = testmodels::randomTable(rng, m.factors[1].table.size());
    g.setFactorTable(1, m.factors[1].table.data());
    const InferenceResult r = bp.run();
    expectNear(r.marginals, ExactInference::run(m).marginals, 1e-9);
}

// A random loopy graph of small factors: unary factors on every variable,
// pairwise factors of 2..kSmallStates (and one larger) states in both axis
// orders, a few degree-3 factors (generic path), optionally CPD factors.
DiscreteModel smallFactorGraph(unsigned seed, bool cpd) {
    std::mt19937 rng(seed);
    DiscreteModel m = grid(4, 4, 2, seed);  // 2-state grid ...
    std::uniform_int_distribution<int> states(2, 5);
    for (int k = 0; k < 6; ++k) m.variables.push_back({"x" + std::to_string(k), k == 5 ? 10 : states(rng)});
    const int n = static_cast<int>(m.variables.size());
    for (int k = 16; k < n; ++k) {  // ... plus variables of other sizes tied into it
        testmodels::addFactor(m, rng, {k});
        testmodels::addFactor(m, rng, {k, static_cast<int>(rng() % 16)});
        testmodels::addFactor(m, rng, {k, k == 16 ? n - 1 : k - 1});
    }
    testmodels::addFactor(m, rng, {0, 17, 5});
    testmodels::addFactor(m, rng, {3, 18, 20});
    if (cpd)
        for (std::size_t f = 0; f < m.factors.size(); f += 3) m.factors[f].cpd = true;
    return m;
}

// sameSweeps: with tolerance 0 one path may hit an exact (bitwise) fixed
// point and stop while the other keeps changing in the last bit.
void expectSameResults(const InferenceResult& a, const InferenceResult& b, double tol, bool sameSweeps = true) {
    if (sameSweeps) {
        EXPECT_EQ(a.iterations, b.iterations);
        EXPECT_EQ(a.converged, b.converged);
    }
    expectNear(a.marginals, b.marginals, tol);
    expectNear(a.factorBeliefs, b.factorBeliefs, tol);
    EXPECT_NEAR(a.logZ, b.logZ, tol);
    EXPECT_EQ(a.map, b.map);
}

TEST(BeliefPropagation, SmallFactorPathsEqualTheGenericKernels) {
    int cases = 0;
    for (unsigned seed = 1; seed <= 4; ++seed)
        for (bool cpd : {false, true})
            for (Schedule s : {kSequential, kParallel})
                for (bool maxProduct : {false, true})
                    for (double damping : {0.0, 0.4})
                        for (bool withEvidence : {false, true}) {
                            const DiscreteModel m = smallFactorGraph(seed, cpd);
                            CompiledGraph g(m);
                            ASSERT_FALSE(g.isForest());
                            BPOptions o;
                            o.schedule = s;
                            o.maxProduct = maxProduct;
                            o.damping = damping;
                            o.maxIterations = 30;  // a fixed path, converged or not
                            o.tolerance = 0.0;
                            BeliefPropagation fast(g, o), generic(g, o);
                            generic.setSmallFactorPaths(false);
                            EXPECT_TRUE(fast.smallFactorPaths());
                            const Evidence ev = withEvidence ? randomEvidence(m, seed, seed % 2 == 0) : Evidence{};
                            const InferenceResult a = fast.run(ev), b = generic.run(ev);
                            SCOPED_TRACE("seed " + std::to_string(seed) + " cpd " + std::to_string(cpd) + " parallel " +
                                         std::to_string(s == kParallel) + " max " + std::to_string(maxProduct) +
                                         " damping " + std::to_string(damping) + " evidence " + std::to_string(withEvidence));
                            expectSameResults(a, b, 1e-12, false);
                            if (a.iterations == b.iterations) {
                                EXPECT_NEAR(a.maxDiff, b.maxDiff, 1e-12);
                            }
                            for (int e = 0; e < g.edgeCount(); ++e)
                                for (std::size_t x = 0; x < fast.factorToVariable(e).size; ++x) {
                                    EXPECT_NEAR(fast.factorToVariable(e)[x], generic.factorToVariable(e)[x], 1e-12);
                                    EXPECT_NEAR(fast.variableToFactor(e)[x], generic.variableToFactor(e)[x], 1e-12);
                                }
                            ++cases;
                        }
    EXPECT_EQ(cases, 4 * 2 * 2 * 2 * 2 * 2);
}

TEST(BeliefPropagation, SmallFactorPathsStopAtTheSameSweepOnTheGrids) {
    for (int states : {2, 3}) {
        const DiscreteModel m = grid(10, 10, states, 30 + static_cast<unsigned>(states));
        CompiledGraph g(m);
        for (Schedule s : {kSequential, kParallel}) {
            BPOptions o;
            o.schedule = s;
            o.tolerance = 1e-9;
            BeliefPropagation fast(g, o), generic(g, o);
            generic.setSmallFactorPaths(false);
            const InferenceResult a = fast.run(), b = generic.run();
            ASSERT_TRUE(a.converged);
            expectSameResults(a, b, 1e-12);
        }
    }
}

TEST(BeliefPropagation, SmallFactorPathsFallBackOnTinyProductsAndExtremeEvidence) {
    // Pairs of opposed unary factors (1e-200 : 1 and 1 : 1e-200) and tiny soft
    // evidence make the running products at some variables tiny: the careful
    // path (rescaling) must take over, with the same results as the generic
    // code; huge evidence switches the fast products off.
    DiscreteModel m = grid(6, 6, 2, 5);
    for (int v = 0; v < 36; v += 5) {
        m.factors.push_back({{v}, {1e-200, 1.0}, false});
        m.factors.push_back({{v}, {1.0, 1e-200}, false});
    }
    CompiledGraph g(m);
    for (Schedule s : {kSequential, kParallel}) {
        for (bool hugeEvidence : {false, true}) {
            BPOptions o;
            o.schedule = s;
            o.maxIterations = 20;
            o.tolerance = 0.0;
            BeliefPropagation fast(g, o), generic(g, o);
            generic.setSmallFactorPaths(false);
            Evidence ev(m.variables.size());
            ev[8] = {1e-40, 2e-40};
            if (hugeEvidence) ev[7] = {1e200, 3e200};
            const InferenceResult a = fast.run(ev), b = generic.run(ev);
            for (const auto& p : a.marginals)
                for (double x : p) ASSERT_TRUE(std::isfinite(x));
            expectSameResults(a, b, 1e-12, false);
        }
    }
}

TEST(BeliefPropagation, SmallFactorPathsReportZeroEvidenceClearly) {
    // a == b on a loop; clamping a and b to different states is impossible.
    DiscreteModel m;
    m.variables = {{"a", 2}, {"b", 2}, {"c", 2}};
    m.factors.push_back({{0, 1}, {1, 0, 0, 1}, false});
    m.factors.push_back({{1, 2}, {1, 1, 1, 1}, false});
    m.factors.push_back({{2, 0}, {1, 1, 1, 1}, false});
    m.factors.push_back({{0}, {0.3, 0.7}, false});
    CompiledGraph g(m);
    Evidence ev(3);
    ev[0] = {1, 0};
    ev[1] = {0, 1};
    for (Schedule s : {kSequential, kParallel}) {
        BPOptions o;
        o.schedule = s;
        try {
            BeliefPropagation(g, o).run(ev);
            FAIL() << "no error";
        } catch (const FWError& e) {
            EXPECT_NE(std::string(e.what()).find("evidence has probability zero"), std::string::npos) << e.what();
        }
    }
    m.factors.push_back({{1}, {0, 0}, false});
    CompiledGraph gz(m);
    try {
        BeliefPropagation(gz).run();
        FAIL() << "no error";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("factor 4: the table is all zero"), std::string::npos) << e.what();
    }
}

TEST(BeliefPropagation, RejectsInvalidOptions) {
    CompiledGraph g(testmodels::randomTree(1, 3));
    BPOptions o;
    o.damping = 1.0;
    EXPECT_THROW(BeliefPropagation(g, o), FWError);
    o.damping = 0.0;
    o.threads = 0;
    EXPECT_THROW(BeliefPropagation(g, o), FWError);
}

}  // namespace

namespace {
// A rule that ignores its table: every outgoing message prefers state 0
// three to one, whatever comes in.
class PreferFirstState : public FactorMessageRule {
public:
    mutable int calls = 0;
    void messages(const double*, const int* dims, int degree, const double* const*, double* const* out, int onlyAxis,
                  bool) const override {
        ++calls;
        for (int a = 0; a < degree; ++a) {
            if (onlyAxis >= 0 && a != onlyAxis) continue;
            for (int x = 0; x < dims[a]; ++x) out[a][x] = x == 0 ? 3.0 : 1.0;
        }
    }
};
}  // namespace

TEST(BeliefPropagation, AFactorWithItsOwnMessageRuleUsesIt) {
    // A small pairwise factor would normally take the fast path; with a rule
    // it must not, on trees and loopy graphs, in both schedules.
    for (bool loopy : {false, true})
        for (auto schedule : {kSequential, kParallel}) {
            DiscreteModel m;
            m.variables = {{"a", 2}, {"b", 2}, {"c", 2}};
            auto rule = std::make_shared<PreferFirstState>();
            DiscreteFactor custom;
            custom.variables = {0, 1};
            custom.table = {1, 1, 1, 1};
            DiscreteFactor link;
            link.variables = {1, 2};
            link.table = {1, 1, 1, 1};
            m.factors = {custom, link};
            m.rules = {rule, nullptr};
            if (loopy) {
                DiscreteFactor back;
                back.variables = {2, 0};
                back.table = {1, 1, 1, 1};
                m.factors.push_back(back);
            }
            CompiledGraph g(m);
            BPOptions o;
            o.schedule = schedule;
            const InferenceResult r = BeliefPropagation(g, o).run();
            EXPECT_GT(rule->calls, 0);
            EXPECT_NEAR(r.marginals[0][0], 0.75, 1e-12) << loopy;
            EXPECT_NEAR(r.marginals[1][0], 0.75, 1e-12) << loopy;
        }
}

TEST(BeliefPropagation, AFactorWithItsOwnRuleMayHaveAnAllZeroTable) {
    // The rule's messages carry the information; the table is all zero (an
    // instructor that has learnt nothing yet). Its belief is uniform rather
    // than refused, and logZ stays finite. A standard factor is still refused.
    for (bool loopy : {false, true})
        for (auto schedule : {kSequential, kParallel}) {
            DiscreteModel m;
            m.variables = {{"a", 2}, {"b", 3}};
            DiscreteFactor custom;
            custom.variables = {0, 1};
            custom.table.assign(6, 0.0);
            DiscreteFactor link;
            link.variables = {0, 1};
            link.table = {1, 2, 3, 4, 5, 6};
            m.factors = {custom, link};
            m.rules = {std::make_shared<PreferFirstState>(), nullptr};
            CompiledGraph g(m);
            BPOptions o;
            o.schedule = schedule;
            o.exactOnTrees = !loopy;
            const InferenceResult r = BeliefPropagation(g, o).run();
            ASSERT_EQ(r.factorBeliefs[0].size(), 6u);
            for (double x : r.factorBeliefs[0]) EXPECT_DOUBLE_EQ(x, 1.0 / 6) << loopy;
            EXPECT_TRUE(std::isfinite(r.logZ)) << loopy;
            m.rules.clear();
            CompiledGraph standard(m);
            EXPECT_THROW(BeliefPropagation(standard, o).run(), FWError) << loopy;
        }
}

namespace {

// Model (e)'s shape: F(A, A+1, H) G(H, S, M), A, A+1, S, M leaves.
// With `loop`, a second hidden K and two factors L(H, K), L'(K, H) close a loop.
DiscreteModel pendulumShape(unsigned seed, int angle, int hidden, int speed, int motor, bool loop = false) {
    std::mt19937 rng(seed);
    DiscreteModel m;
    for (const auto& [name, states] : {std::pair<const char*, int>{"A", angle}, {"A+1", angle}, {"S", speed},
                                        {"M", motor}, {"H", hidden}})
        m.variables.push_back({name, states});
    std::vector<std::vector<int>> factors{{0, 1, 4}, {4, 2, 3}};
    if (loop) {
        m.variables.push_back({"K", 5});
        factors.push_back({4, 5});
        factors.push_back({5, 4});
    }
    for (std::vector<int> variables : factors) {
        DiscreteFactor f;
        f.variables = std::move(variables);
        f.table = testmodels::randomTable(rng, m.tableSize(f), 0.1);
        m.factors.push_back(std::move(f));
    }
    return m;
}

// Checks that messagesToLeavesAtEvidence changes nothing but the messages
// into the leaves: beliefs, log Z, the variable->factor messages and the
// messages into variables of degree > 1 agree to rounding; the messages into
// leaves agree up to a scale wherever the leaf's evidence is non-zero.
void expectLeafMessagesChangeNothingElse(const DiscreteModel& m, const Evidence& ev, const std::string& schedule) {
    SCOPED_TRACE("schedule " + schedule);
    CompiledGraph g(m);
    BPOptions full;
    full.schedule = schedule;
    full.returnFactorBeliefs = true;
    BPOptions narrow = full;
    narrow.messagesToLeavesAtEvidence = true;
    BeliefPropagation a(g, full), b(g, narrow);
    const InferenceResult ra = a.run(ev), rb = b.run(ev);
    expectNear(rb.marginals, ra.marginals, 1e-13);
    expectNear(rb.factorBeliefs, ra.factorBeliefs, 1e-13);
    EXPECT_NEAR(rb.logZ, ra.logZ, 1e-12 * std::max(1.0, std::abs(ra.logZ)));
    int narrowed = 0;
    static const std::vector<double> free;
    for (int f = 0; f < g.factorCount(); ++f)
        for (int k = 0; k < g.degree(f); ++k) {
            const int e = a.edgeOf(f, k), v = g.factorVariables(f)[k];
            const std::vector<double>& evidence = ev.empty() ? free : ev[static_cast<std::size_t>(v)];
            auto allowed = [&](std::size_t x) { return evidence.empty() || evidence[x] != 0.0; };
            const MessageView va = a.variableToFactor(e), vb = b.variableToFactor(e);
            const MessageView ma = a.factorToVariable(e), mb = b.factorToVariable(e);
            // Into a leaf the message is right at the allowed states only,
            // up to its scale: compare it normalised over those.
            double sa = 0.0, sb = 0.0;
            for (std::size_t x = 0; x < ma.size; ++x)
                if (allowed(x)) {
                    sa += ma[x];
                    sb += mb[x];
                }
            const bool leaf = g.variableDegree(v) == 1;
            for (std::size_t x = 0; x < va.size; ++x) {
                EXPECT_NEAR(vb[x], va[x], 1e-13) << "variable->factor, edge " << e << " state " << x;
                if (!leaf)
                    EXPECT_NEAR(mb[x], ma[x], 1e-13) << "factor->variable, edge " << e << " state " << x;
                else if (allowed(x))
                    EXPECT_NEAR(mb[x] / sb, ma[x] / sa, 1e-13) << "factor->leaf, edge " << e << " state " << x;
                else if (mb[x] == 0.0 && ma[x] != 0.0)
                    ++narrowed;
            }
        }
    if (!ev.empty()) {
        EXPECT_GT(narrowed, 0);  // the path was taken
    }
}

}  // namespace

TEST(BeliefPropagation, MessagesToLeavesAtEvidenceChangeNothingButThoseMessages) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const DiscreteModel m = pendulumShape(seed, 36, 11, 11, 21);
        std::mt19937 rng(seed);
        for (int point = 0; point < 5; ++point) {
            Evidence ev(m.variables.size());
            for (std::size_t v = 0; v < 4; ++v) {
                const auto n = static_cast<std::size_t>(m.variables[v].states);
                ev[v].assign(n, 0.0);
                ev[v][rng() % n] = 1.0;
                if (point == 4 && v == 2) ev[v][(rng() % n + 1) % n] = 0.5;  // S: two states, soft
            }
            bool possible = true;
            try {
                CompiledGraph g(m);
                BeliefPropagation(g).run(ev);
            } catch (const FWError&) {
                possible = false;  // the table's zeros rule this evidence out
            }
            if (possible) {
                expectLeafMessagesChangeNothingElse(m, ev, kSequential);
            }
        }
    }
    // A loop behind the leaves: iterative schedules.
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const DiscreteModel m = pendulumShape(seed, 36, 11, 11, 21, true);
        CompiledGraph g(m);
        ASSERT_FALSE(g.isForest());
        std::mt19937 rng(seed);
        Evidence ev(m.variables.size());
        for (std::size_t v = 0; v < 4; ++v) {
            const auto n = static_cast<std::size_t>(m.variables[v].states);
            ev[v].assign(n, 0.0);
            ev[v][rng() % n] = 1.0;
        }
        for (const Schedule& s : {kSequential, kParallel}) expectLeafMessagesChangeNothingElse(m, ev, s);
    }
}
