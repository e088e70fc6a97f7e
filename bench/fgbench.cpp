// fgbench: timings of the inference engine, comparable with the libDAI
// figures in tests/data/libdai/TIMINGS.md (see docs/performance.md).
//
// Counter "ns_per_em" = nanoseconds per table entry per outgoing message
// = time / (sweeps x sum over factors of table size x degree).

#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/FactorKernels.h"
#include "factorgraph/engine/ThreadPool.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

double uniform(std::mt19937_64& rng) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }

std::vector<double> randomTable(std::mt19937_64& rng, std::size_t n) {
    std::vector<double> t(n);
    for (double& x : t) x = std::exp(2.0 * uniform(rng) - 1.0);  // gen_fg.py random_table
    return t;
}

std::size_t product(const std::vector<int>& d) {
    std::size_t n = 1;
    for (int x : d) n *= static_cast<std::size_t>(x);
    return n;
}

// ---- one factor, all outgoing messages -------------------------------------

const std::vector<std::vector<int>> kSweepShapes{
    {10, 10},       {5, 5, 4},      {3, 3, 3, 3, 3}, {4, 4, 4, 4},       {100, 100},     {22, 22, 21},
    {10, 10, 10, 10}, {6, 6, 6, 6, 6}, {1000, 1000},  {100, 100, 100},   {32, 32, 32, 32}, {16, 16, 16, 16, 16}};

std::string shapeName(const std::vector<int>& d) {
    std::string s;
    for (int x : d) s += (s.empty() ? "" : "x") + std::to_string(x);
    return s;
}

void factorMessages(benchmark::State& state, const std::vector<int>& dims, bool maxProduct) {
    std::mt19937_64 rng(7);
    const std::size_t n = product(dims);
    const int d = static_cast<int>(dims.size());
    const std::vector<double> table = randomTable(rng, n);
    std::vector<std::vector<double>> in, out;
    std::vector<const double*> ip;
    std::vector<double*> op;
    for (int c : dims) {
        in.push_back(randomTable(rng, static_cast<std::size_t>(c)));
        out.emplace_back(static_cast<std::size_t>(c));
    }
    for (int a = 0; a < d; ++a) {
        ip.push_back(in[static_cast<std::size_t>(a)].data());
        op.push_back(out[static_cast<std::size_t>(a)].data());
    }
    std::vector<double> scratch(FactorKernels::scratchSize(dims.data(), d) + 1);
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        if (maxProduct)
            FactorKernels::maxProduct(table.data(), dims.data(), d, ip.data(), op.data(), scratch.data());
        else
            FactorKernels::sumProduct(table.data(), dims.data(), d, ip.data(), op.data(), scratch.data());
        benchmark::DoNotOptimize(op[0][0]);
        benchmark::ClobberMemory();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    const double em = static_cast<double>(n) * d;
    state.counters["entries"] = static_cast<double>(n);
    state.counters["ns_per_em"] = seconds * 1e9 / (em * static_cast<double>(state.iterations()));
}

// ---- the machine's read bandwidth --------------------------------------------
//
// A streaming sum over a buffer far larger than the caches (1 GiB of doubles
// by default): the limit for any kernel that must read every table entry
// once. Sixteen independent partial sums keep the loop from waiting on the
// latency of one addition chain, so it is limited by memory, not by the
// adder, even with SSE2 code. Counter "GB_per_s" = bytes read / time.

double streamingSum(const double* p, std::size_t n) {
    constexpr std::size_t kLanes = 16;
    double acc[kLanes] = {};
    std::size_t i = 0;
    for (; i + kLanes <= n; i += kLanes)
        for (std::size_t j = 0; j < kLanes; ++j) acc[j] += p[i + j];  // lane j: no reassociation needed
    double s = 0.0;
    for (; i < n; ++i) s += p[i];
    for (double a : acc) s += a;
    return s;
}

void readBandwidth(benchmark::State& state, std::size_t bytes) {
    const std::size_t n = bytes / sizeof(double);
    std::vector<double> buffer(n, 1.0);  // written once: every page is mapped before timing
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const double s = streamingSum(buffer.data(), n);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        benchmark::DoNotOptimize(s);
    }
    const double read = static_cast<double>(n * sizeof(double)) * static_cast<double>(state.iterations());
    state.counters["GB_per_s"] = read / seconds * 1e-9;
    state.counters["MiB"] = static_cast<double>(bytes) / (1 << 20);
}

// ---- thread pool: cost of one fork/join ---------------------------------------
//
// Each iteration is one ThreadPool::run whose jobs do `work` cheap steps per
// thread; with work = 0 the time is the hand-over itself.

void poolHandOver(benchmark::State& state, int threads, int work) {
    ThreadPool pool(threads);
    std::vector<double> sink(static_cast<std::size_t>(threads) * 8, 1.0);  // a cache line per thread
    const auto job = [&](int t) {
        double x = sink[static_cast<std::size_t>(t) * 8];
        for (int i = 0; i < work; ++i) x = x * 0.999999 + 1e-9;
        sink[static_cast<std::size_t>(t) * 8] = x;
    };
    for (auto _ : state) pool.run(job);
    benchmark::DoNotOptimize(sink.data());
}

// ---- whole graphs, built like gen_fg.py's `big` graphs -------------------------

DiscreteModel gridModel(int rows, int cols, int card, double J, double h, unsigned seed) {
    std::mt19937_64 rng(seed);
    DiscreteModel m;
    for (int i = 0; i < rows * cols; ++i) m.variables.push_back({std::to_string(i), card});
    std::vector<double> spin(static_cast<std::size_t>(card));
    for (int k = 0; k < card; ++k) spin[static_cast<std::size_t>(k)] = -1.0 + 2.0 * k / (card - 1);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int v = r * cols + c;
            const double hi = h * (2.0 * uniform(rng) - 1.0);
            DiscreteFactor u;
            u.variables.push_back(v);
            for (int k = 0; k < card; ++k)
                u.table.push_back(std::exp(hi * spin[static_cast<std::size_t>(k)] +
                                           (card > 2 ? 0.1 * (2.0 * uniform(rng) - 1.0) : 0.0)));
            m.factors.push_back(u);
            std::vector<int> nbrs;
            if (c + 1 < cols) nbrs.push_back(v + 1);
            if (r + 1 < rows) nbrs.push_back(v + cols);
            for (int w : nbrs) {
                const double Jij = J * (2.0 * uniform(rng) - 1.0);
                DiscreteFactor p;
                p.variables.push_back(v);
                p.variables.push_back(w);
                for (int b = 0; b < card; ++b)
                    for (int a = 0; a < card; ++a)
                        p.table.push_back(std::exp(Jij * spin[static_cast<std::size_t>(a)] * spin[static_cast<std::size_t>(b)] +
                                                   (card > 2 ? 0.1 * (2.0 * uniform(rng) - 1.0) : 0.0)));
                m.factors.push_back(p);
            }
        }
    return m;
}

DiscreteModel treeModel(int factors, int cmin, int cmax, unsigned seed) {
    std::mt19937_64 rng(seed);
    auto card = [&] { return cmin + static_cast<int>(rng() % static_cast<unsigned>(cmax - cmin + 1)); };
    DiscreteModel m;
    m.variables.push_back({"0", card()});
    for (int k = 0; k < factors; ++k) {
        std::vector<int> vs{static_cast<int>(rng() % m.variables.size())};
        for (int j = 0; j < 2; ++j) {
            vs.push_back(static_cast<int>(m.variables.size()));
            m.variables.push_back({std::to_string(m.variables.size()), card()});
        }
        std::shuffle(vs.begin(), vs.end(), rng);
        DiscreteFactor f;
        f.variables = std::move(vs);
        m.factors.push_back(std::move(f));
    }
    for (DiscreteFactor& f : m.factors) f.table = randomTable(rng, m.tableSize(f));
    return m;
}

DiscreteModel singleModel(const std::vector<int>& cards, unsigned seed) {
    std::mt19937_64 rng(seed);
    DiscreteModel m;
    DiscreteFactor f;
    for (int c : cards) {
        f.variables.push_back(static_cast<int>(m.variables.size()));
        m.variables.push_back({std::to_string(m.variables.size()), c});
    }
    f.table = randomTable(rng, product(cards));
    m.factors.push_back(f);
    return m;
}

// gen_hidden: F1(A, B, H), F2(H, D, C) with (A, B, D, C) = (36, 36, 11, 21), |H| = 11.
DiscreteModel hiddenModel(unsigned seed) {
    std::mt19937_64 rng(seed);
    DiscreteModel m;
    m.variables = {{"A", 36}, {"B", 36}, {"H", 11}, {"D", 11}, {"C", 21}};
    for (int first : {0, 2}) {
        DiscreteFactor f;
        for (int k = 0; k < 3; ++k) f.variables.push_back(first + k);
        f.table = randomTable(rng, m.tableSize(f));
        m.factors.push_back(std::move(f));
    }
    return m;
}

double entryMessages(const CompiledGraph& g) {
    double s = 0.0;
    for (int f = 0; f < g.factorCount(); ++f) s += static_cast<double>(g.tableSize(f)) * g.degree(f);
    return s;
}

// smallPaths = false: every factor through the generic kernels (the engine
// before the small-factor paths), for old/new comparisons in one run.
// everySweep: libDAI's stopping rule (factor beliefs after every sweep), the
// engine's default before it computed them once at the end.
void wholeGraph(benchmark::State& state, const DiscreteModel& (*modelFn)(), const std::string& schedule, int threads,
                bool exactOnTrees, int maxSweeps, bool smallPaths = true, bool maxProduct = false,
                bool everySweep = false) {
    CompiledGraph g(modelFn());  // models are built on first use, not at start-up
    BPOptions o;
    o.schedule = schedule;
    o.threads = threads;
    o.exactOnTrees = exactOnTrees;
    o.tolerance = 0.0;  // run exactly `sweeps` sweeps
    o.maxIterations = maxSweeps;
    o.maxProduct = maxProduct;
    o.factorBeliefsEverySweep = everySweep;
    o.returnFactorBeliefs = false;  // computed but not copied out, as libDAI's run()
    BeliefPropagation bp(g, o);
    bp.setSmallFactorPaths(smallPaths);
    // One untimed run first: its buffers' first-touch page faults (tens of
    // milliseconds for the tree's 53 MB of factor beliefs on this VM, and
    // the noisiest part of a run) would otherwise fall on the first timed
    // iteration, a different share at every iteration count.
    benchmark::DoNotOptimize(bp.run().logZ);
    int done = 0;
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const InferenceResult r = bp.run();  // includes set-up, beliefs, logZ and copying the results
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        done = r.iterations;
        benchmark::DoNotOptimize(r.logZ);
    }
    // Plain counters (not rates) so that the printed numbers are ms and ns.
    const double sweeps = static_cast<double>(done) * static_cast<double>(state.iterations());
    state.counters["sweeps"] = done;
    state.counters["ms_per_sweep"] = seconds * 1e3 / sweeps;
    state.counters["ns_per_em"] = seconds * 1e9 / (sweeps * entryMessages(g));
    state.counters["sum_table_x_degree"] = entryMessages(g);
}

const DiscreteModel& gridBin() {
    static const DiscreteModel m = gridModel(100, 100, 2, 0.5, 0.2, 101);
    return m;
}
const DiscreteModel& gridTer() {
    static const DiscreteModel m = gridModel(50, 50, 3, 0.5, 0.3, 102);
    return m;
}
const DiscreteModel& bigTree() {
    static const DiscreteModel m = treeModel(2000, 10, 20, 103);
    return m;
}
const DiscreteModel& single() {
    static const DiscreteModel m = singleModel({36, 36, 11, 21}, 104);
    return m;
}
const DiscreteModel& pendulum() {
    static const DiscreteModel m = singleModel({12, 12, 9, 13}, 1);
    return m;
}
const DiscreteModel& hidden() {
    static const DiscreteModel m = hiddenModel(105);
    return m;
}

void registerAll() {
    // 1 GiB: far beyond any cache (the memory limit); 32 MiB: about the
    // size of the last-level cache a VM of this kind sees.
    for (std::size_t mib : {1024u, 32u})
        benchmark::RegisterBenchmark(("memory/read_bandwidth/" + std::to_string(mib) + "MiB").c_str(),
                                     [mib](benchmark::State& s) { readBandwidth(s, mib << 20); })
            ->Unit(benchmark::kMillisecond);
    for (int t : {1, 2})
        for (int work : {0, 10000})
            benchmark::RegisterBenchmark(("pool/run/t" + std::to_string(t) + "/work" + std::to_string(work)).c_str(),
                                         [t, work](benchmark::State& s) { poolHandOver(s, t, work); });
    for (const auto& dims : kSweepShapes) {
        benchmark::RegisterBenchmark(("factor_sum/" + shapeName(dims)).c_str(),
                                     [dims](benchmark::State& s) { factorMessages(s, dims, false); });
        benchmark::RegisterBenchmark(("factor_max/" + shapeName(dims)).c_str(),
                                     [dims](benchmark::State& s) { factorMessages(s, dims, true); });
    }
    struct G {
        const char* name;
        const DiscreteModel& (*model)();
        int sweeps;
    };
    for (const G& gr : {G{"grid_bin_100x100", gridBin, 25}, G{"grid_ter_50x50", gridTer, 18}}) {
        const auto m = gr.model;
        const int sw = gr.sweeps;
        const std::string base = std::string("graph/") + gr.name;
        for (bool small : {true, false}) {
            const std::string suffix = small ? "" : "/generic";
            benchmark::RegisterBenchmark((base + "/seq/t1" + suffix).c_str(),
                                         [m, sw, small](benchmark::State& s) {
                                             wholeGraph(s, m, "seq", 1, true, sw, small);
                                         })
                ->Unit(benchmark::kMillisecond);
            for (int t : {1, 2})
                benchmark::RegisterBenchmark((base + "/par/t" + std::to_string(t) + suffix).c_str(),
                                             [m, sw, t, small](benchmark::State& s) {
                                                 wholeGraph(s, m, "parallel", t, true, sw, small);
                                             })
                    ->Unit(benchmark::kMillisecond);
        }
        benchmark::RegisterBenchmark((base + "/residual/t1").c_str(),
                                     [m, sw](benchmark::State& s) { wholeGraph(s, m, "residual", 1, true, sw); })
            ->Unit(benchmark::kMillisecond);
    }
    for (const G& gr : {G{"tree_2000x3_c10to20", bigTree, 7}, G{"single_36x36x11x21", single, 2},
                        G{"hidden_36x36x11x21_h11", hidden, 3}, G{"pendulum_12x12x9x13", pendulum, 2}}) {
        const auto m = gr.model;
        const int sw = gr.sweeps;
        // Forest pass (what run() does by default: exact, one sweep) ...
        benchmark::RegisterBenchmark((std::string("graph/") + gr.name + "/exact_pass").c_str(),
                                     [m](benchmark::State& s) { wholeGraph(s, m, "seq", 1, true, 1); })
            ->Unit(benchmark::kMillisecond);
        // ... and libDAI-style sequential sweeps, the like-for-like comparison;
        // "_libdai_rule": with libDAI's stopping rule (factor beliefs every
        // sweep), "max_": max-product, "_1": a run of one sweep (what a run
        // costs besides its sweeps: (T_n - T_1) / (n - 1) is one sweep alone).
        for (bool mp : {false, true}) {
            for (bool every : {false, true}) {
                const std::string name = std::string("graph/") + gr.name + "/" + (mp ? "max_" : "") + "seq_sweeps" +
                                         (every ? "_libdai_rule" : "");
                benchmark::RegisterBenchmark(name.c_str(),
                                             [m, sw, mp, every](benchmark::State& s) {
                                                 wholeGraph(s, m, "seq", 1, false, sw, true, mp, every);
                                             })
                    ->Unit(benchmark::kMillisecond);
            }
            const std::string one = std::string("graph/") + gr.name + "/" + (mp ? "max_" : "") + "seq_sweeps_1";
            benchmark::RegisterBenchmark(one.c_str(),
                                         [m, mp](benchmark::State& s) { wholeGraph(s, m, "seq", 1, false, 1, true, mp); })
                ->Unit(benchmark::kMillisecond);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    registerAll();
    benchmark::AddCustomContext("kernel_isa", FactorKernels::isaName(FactorKernels::activeIsa()));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
