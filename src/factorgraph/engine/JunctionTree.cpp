#include "factorgraph/engine/JunctionTree.h"

#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <set>
#include <tuple>

#include <sys/mman.h>
#include <unistd.h>

namespace {

std::size_t us(int i) { return static_cast<std::size_t>(i); }

// Walks a table `big` with axis sizes `dims` in memory order together with
// a table `small` over some of its axes: strides[a] is axis a's stride in
// `small` (0 where `small` lacks the axis). The fastest axes are grouped
// into blocks of up to kBlock entries whose offsets into `small` are worked
// out once; block(i, j, offsets, n) then handles big[i .. i+n) against
// small[j + offsets[e]], and the odometer runs once per block (binary
// variables would otherwise make it run every other entry).
constexpr std::size_t kBlock = 256;

// Contiguous: small runs along the block as big does (offsets[e] == e).
// Constant: small does not vary in the block. Periodic: small runs along
// its first `period` entries and then repeats them (offsets[e] == e %
// period), e.g. an item over the clique's fastest axis alone. Gather: any
// other offsets.
enum class BlockLayout { Gather, Contiguous, Constant, Periodic };

// The axes inside a block: the fastest ones, up to kBlock entries (at
// least one axis).
std::size_t innerAxes(const int* dims, std::size_t axes) {
    std::size_t inner = 0, n = 1;
    while (inner < axes && (inner == 0 || n * us(dims[inner]) <= kBlock)) n *= us(dims[inner++]);
    return inner;
}

// A small table's offsets within a block, and their layout.
struct BlockView {
    std::vector<std::size_t> offsets;
    BlockLayout layout = BlockLayout::Gather;
    std::size_t period = 0;  // Periodic only
};

BlockView blockView(const int* dims, const std::size_t* strides, std::size_t inner) {
    BlockView v;
    std::vector<std::size_t>& offsets = v.offsets;
    offsets.assign(1, 0);
    for (std::size_t a = 0; a < inner; ++a) {
        const std::size_t n = offsets.size();
        offsets.resize(n * us(dims[a]));
        for (std::size_t x = 1; x < us(dims[a]); ++x)
            for (std::size_t e = 0; e < n; ++e) offsets[x * n + e] = offsets[e] + x * strides[a];
    }
    const std::size_t n = offsets.size();
    // Layouts that get loops without the offset table: the small table
    // runs along the block as the big one does (then the loops vectorise),
    // or does not vary in it (then a reduction stays in a register instead
    // of going through memory every entry), or repeats a short run.
    v.layout = BlockLayout::Contiguous;
    for (std::size_t e = 0; e < n && v.layout == BlockLayout::Contiguous; ++e)
        if (offsets[e] != e) v.layout = BlockLayout::Gather;
    if (v.layout == BlockLayout::Gather && n > 1 &&
        std::all_of(offsets.begin(), offsets.end(), [](std::size_t o) { return o == 0; }))
        v.layout = BlockLayout::Constant;
    if (v.layout == BlockLayout::Gather) {
        // The period is the first e > 0 where the offsets start again at 0.
        std::size_t p = 1;
        while (p < n && offsets[p] == p) ++p;
        if (p < n && n % p == 0 && offsets[p] == 0) {
            bool repeats = true;
            for (std::size_t e = p; e < n && repeats; ++e) repeats = offsets[e] == offsets[e - p];
            if (repeats) {
                v.layout = BlockLayout::Periodic;
                v.period = p;
            }
        }
    }
    return v;
}

// Walks a table with axis sizes dims in memory order by blocks of the
// inner axes; step(j) is told each block's offset into a small table
// with the given strides (per axis; 0 where it lacks the axis).
template <class Step>
void forEachBlockStart(const int* dims, const std::size_t* strides, std::size_t axes, std::size_t inner, Step&& step) {
    std::vector<int> x(axes, 0);
    std::size_t j = 0;
    for (;;) {
        step(j);
        std::size_t axis = inner;
        for (; axis < axes; ++axis) {
            j += strides[axis];
            if (++x[axis] < dims[axis]) break;
            j -= strides[axis] * us(dims[axis]);
            x[axis] = 0;
        }
        if (axis >= axes) return;
    }
}

// Entries per block of a table with these axes.
std::size_t blockEntries(const int* dims, std::size_t axes) {
    std::size_t n = 1;
    for (std::size_t a = 0, inner = innerAxes(dims, axes); a < inner; ++a) n *= us(dims[a]);
    return n;
}

// b[e] *= s[offsets[e]] for e < n, by the view's layout.
[[gnu::always_inline]] inline void multiplyBlock(double* __restrict b, const double* __restrict s, const BlockView& v,
                                                 std::size_t n) {
    switch (v.layout) {
    case BlockLayout::Contiguous:
        for (std::size_t e = 0; e < n; ++e) b[e] *= s[e];
        break;
    case BlockLayout::Constant: {
        const double f = s[0];
        for (std::size_t e = 0; e < n; ++e) b[e] *= f;
        break;
    }
    case BlockLayout::Periodic:
        if (v.period == 2) {
            const double f0 = s[0], f1 = s[1];
            for (std::size_t e = 0; e < n; e += 2) {
                b[e] *= f0;
                b[e + 1] *= f1;
            }
            break;
        }
        if (v.period >= 8) {
            for (std::size_t e = 0; e < n; e += v.period)
                for (std::size_t x = 0; x < v.period; ++x) b[e + x] *= s[x];
            break;
        }
        [[fallthrough]];  // short runs: the inner loop would cost more than the gather
    case BlockLayout::Gather: {
        const std::size_t* off = v.offsets.data();
        for (std::size_t e = 0; e < n; ++e) b[e] *= s[off[e]];
        break;
    }
    }
}

// big *= small, aligned as in forEachBlock.
void multiplyAligned(const int* dims, const std::size_t* strides, std::size_t axes, double* big,
                     const double* small) {
    const std::size_t inner = innerAxes(dims, axes);
    const BlockView v = blockView(dims, strides, inner);
    const std::size_t n = v.offsets.size();
    double* b = big;
    forEachBlockStart(dims, strides, axes, inner, [&](std::size_t j) {
        multiplyBlock(b, small + j, v, n);
        b += n;
    });
}

// The table over axes dims[0..axes) that is `source` (over dims[1..axes),
// len / dims[0] entries; nullptr: all ones) repeated along a new fastest
// axis dims[0], times each of the small tables (factors[f] with
// strides[f]), in that order: the same products in the same order as
// expanding and then multiplying by each table in turn, in one pass, each
// block expanded and multiplied while it is in cache. Without a sink it is
// written to t; source may be t (in place: block by block from the back; a
// block's sources, t[i / dims[0] ...], lie at or below it, those of the
// blocks below it lie below it, and block 0's are copied out first). With
// a sink, t is not written and sink(i, block, n) is given the entries
// i .. i + n in memory order.
// One block of expandAndMultiply: sources[r] repeated ck times, times
// tables[f] (already at the block's offsets) in turn. Compiled for the
// baseline and for AVX2 (chosen at run time): copies and products only, no
// sums, so both give the same bits.
[[gnu::always_inline]] inline void buildBlockBody(double* __restrict block, const double* __restrict sources,
                                                  std::size_t perBlock, std::size_t ck, const double* const* tables,
                                                  const BlockView* views, std::size_t count, std::size_t n) {
    if (ck == 2)
        for (std::size_t r = 0; r < perBlock; ++r) block[2 * r] = block[2 * r + 1] = sources[r];
    else
        for (std::size_t r = 0; r < perBlock; ++r)
            for (std::size_t x = 0; x < ck; ++x) block[r * ck + x] = sources[r];
    for (std::size_t f = 0; f < count; ++f) multiplyBlock(block, tables[f], views[f], n);
}

using BuildBlock = void (*)(double*, const double*, std::size_t, std::size_t, const double* const*, const BlockView*,
                            std::size_t, std::size_t);

void buildBlockBaseline(double* block, const double* sources, std::size_t perBlock, std::size_t ck,
                        const double* const* tables, const BlockView* views, std::size_t count, std::size_t n) {
    buildBlockBody(block, sources, perBlock, ck, tables, views, count, n);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void buildBlockAvx2(double* block, const double* sources, std::size_t perBlock,
                                                    std::size_t ck, const double* const* tables,
                                                    const BlockView* views, std::size_t count, std::size_t n) {
    buildBlockBody(block, sources, perBlock, ck, tables, views, count, n);
}
#endif

BuildBlock chooseBuildBlock() {
#if defined(__x86_64__) && defined(__GNUC__)
    if (__builtin_cpu_supports("avx2")) return buildBlockAvx2;
#endif
    return buildBlockBaseline;
}

template <class Sink>
void expandAndMultiply(const int* dims, std::size_t axes, const double* source, double* t,
                       std::size_t len,  // len: after
                       const std::vector<const double*>& factors, const std::vector<const std::size_t*>& strides,
                       Sink* sink) {
    const std::size_t inner = innerAxes(dims, axes);
    const std::size_t ck = us(dims[0]);
    std::vector<BlockView> views;
    for (const std::size_t* st : strides) views.push_back(blockView(dims, st, inner));
    std::size_t n = 1;
    for (std::size_t a = 0; a < inner; ++a) n *= us(dims[a]);
    // Each table's offset at each block, in memory order.
    const std::size_t blocks = len / n;
    std::vector<std::size_t> starts(blocks * strides.size());
    for (std::size_t f = 0; f < strides.size(); ++f) {
        std::size_t b = 0;
        forEachBlockStart(dims, strides[f], axes, inner, [&](std::size_t j) { starts[b++ * strides.size() + f] = j; });
    }
    double firstSources[kBlock], streamed[kBlock], ones[kBlock];
    std::fill_n(ones, kBlock, 1.0);
    const std::size_t perBlock = n / ck;
    const bool inPlace = !sink && source == t;
    static const BuildBlock build = chooseBuildBlock();
    std::vector<const double*> tablesAt(factors.size());
    for (std::size_t step = 0; step < blocks; ++step) {
        const std::size_t b = inPlace ? blocks - 1 - step : step;
        double* block = sink ? streamed : t + b * n;
        // In place, only block 0 overlaps its own sources (for ck >= 2;
        // with ck == 1 the expansion copies each entry onto itself).
        const double* sources = source ? source + b * perBlock : ones;
        if (inPlace && b == 0 && ck > 1) sources = std::copy_n(sources, perBlock, firstSources) - perBlock;
        for (std::size_t f = 0; f < factors.size(); ++f) tablesAt[f] = factors[f] + starts[b * strides.size() + f];
        build(block, sources, perBlock, ck, tablesAt.data(), views.data(), factors.size(), n);
        if (sink) (*sink)(b * n, static_cast<const double*>(block), n);
    }
}

// s[offsets[e]] += b[e] (or max) for e < n, in e's order, by the view's
// layout.
inline void reduceBlock(const double* __restrict b, double* __restrict s, const BlockView& v, std::size_t n,
                        bool max) {
    const std::size_t* off = v.offsets.data();
    const std::size_t period = v.period;
    if (v.layout == BlockLayout::Contiguous) {
        if (max)
            for (std::size_t e = 0; e < n; ++e) s[e] = std::max(s[e], b[e]);
        else
            for (std::size_t e = 0; e < n; ++e) s[e] += b[e];
    } else if (v.layout == BlockLayout::Periodic && period == 2) {
        // Binary: both sums in registers, each in big's order.
        double a0 = s[0], a1 = s[1];
        if (max)
            for (std::size_t e = 0; e < n; e += 2) {
                a0 = std::max(a0, b[e]);
                a1 = std::max(a1, b[e + 1]);
            }
        else
            for (std::size_t e = 0; e < n; e += 2) {
                a0 += b[e];
                a1 += b[e + 1];
            }
        s[0] = a0;
        s[1] = a1;
    } else if (v.layout == BlockLayout::Periodic) {
        for (std::size_t e = 0; e < n; e += period)
            if (max)
                for (std::size_t x = 0; x < period; ++x) s[x] = std::max(s[x], b[e + x]);
            else
                for (std::size_t x = 0; x < period; ++x) s[x] += b[e + x];
    } else if (v.layout == BlockLayout::Constant) {
        double a = s[0];
        if (max)
            for (std::size_t e = 0; e < n; ++e) a = std::max(a, b[e]);
        else
            for (std::size_t e = 0; e < n; ++e) a += b[e];
        s[0] = a;
    } else if (max) {
        for (std::size_t e = 0; e < n; ++e) s[off[e]] = std::max(s[off[e]], b[e]);
    } else {
        for (std::size_t e = 0; e < n; ++e) s[off[e]] += b[e];
    }
}

// small += big summed (or maxed) over the axes small lacks. Every entry of
// small is added to in the order of big's entries, as in the plain loop,
// whatever the layout: the sums are the same bits.
void reduceAligned(const int* dims, const std::size_t* strides, std::size_t axes, const double* big, double* small,
                   bool max) {
    const std::size_t inner = innerAxes(dims, axes);
    const BlockView v = blockView(dims, strides, inner);
    const std::size_t n = v.offsets.size();
    const double* b = big;
    forEachBlockStart(dims, strides, axes, inner, [&](std::size_t j) {
        reduceBlock(b, small + j, v, n, max);
        b += n;
    });
}

// dst[q] = the sum (max) of src[q * width .. q * width + width), for q <
// count, each starting from 0 as the plain loop does (so 0 + x, not x:
// the same bits, -0 included). dst may be src (in place: dst[q] is written
// after everything it overwrites was read). Binary variables make width 2
// the common case, which gets a loop of its own.
void reduceRuns(const double* src, double* dst, std::size_t count, std::size_t width, bool max) {
    if (width == 2) {
        if (max)
            for (std::size_t q = 0; q < count; ++q) dst[q] = std::max(std::max(0.0, src[2 * q]), src[2 * q + 1]);
        else
            for (std::size_t q = 0; q < count; ++q) dst[q] = (0.0 + src[2 * q]) + src[2 * q + 1];
        return;
    }
    for (std::size_t q = 0; q < count; ++q) {
        const double* p = src + q * width;
        double r = 0.0;
        if (max)
            for (std::size_t i = 0; i < width; ++i) r = std::max(r, p[i]);
        else
            for (std::size_t i = 0; i < width; ++i) r += p[i];
        dst[q] = r;
    }
}

// The sum of p[0 .. n): eight partial sums (one chain of additions would
// wait on each one's latency; these are the normalisers of tables of up to
// millions of entries), combined in a fixed order, so the result does not
// depend on the instruction set.
double sumOf(const double* p, std::size_t n) {
    double a[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (std::size_t k = 0; k < 8; ++k) a[k] += p[i + k];
    double r = ((a[0] + a[4]) + (a[1] + a[5])) + ((a[2] + a[6]) + (a[3] + a[7]));
    for (; i < n; ++i) r += p[i];
    return r;
}

// The largest of 0 and p[0 .. n) (exact in any order).
double maxOf(const double* p, std::size_t n) {
    double a[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (std::size_t k = 0; k < 8; ++k) a[k] = std::max(a[k], p[i + k]);
    double r = std::max(std::max(std::max(a[0], a[4]), std::max(a[1], a[5])),
                        std::max(std::max(a[2], a[6]), std::max(a[3], a[7])));
    for (; i < n; ++i) r = std::max(r, p[i]);
    return r;
}

// u[j] = marginal[j] * inv / u[j], 0 where u[j] is 0. The message is in
// the product the marginal was taken from, so where it is 0 the marginal
// is exactly 0 too, and 0 / (the smallest positive double) is that 0: no
// branch, so the loop vectorises.
void ratioOverMessage(const double* __restrict marginal, double inv, double* __restrict u, std::size_t n) {
    constexpr double kTiny = std::numeric_limits<double>::denorm_min();
    for (std::size_t j = 0; j < n; ++j) u[j] = marginal[j] * inv / std::max(u[j], kTiny);
}

// The clique tables of a large tree are hundreds of MB that are written
// once per run: with 4 KiB pages, the first touch of each page (a page
// fault) took a quarter of a DBN_11 run. Ask Linux for transparent huge
// pages (2 MiB) for such buffers; elsewhere, or if refused, it is an
// ordinary allocation.
struct FreeDeleter {
    void operator()(double* p) const { std::free(p); }
};
using TableBuffer = std::unique_ptr<double[], FreeDeleter>;

TableBuffer allocateTables(std::size_t entries) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    const std::size_t bytes = std::max<std::size_t>(entries, 1) * sizeof(double);
    if (bytes < 4 * kHugePage) {
        auto* p = static_cast<double*>(std::malloc(bytes));
        if (!p) throw std::bad_alloc();
        return TableBuffer(p);
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    auto* p = static_cast<double*>(std::aligned_alloc(kHugePage, rounded));
    if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means small pages
#endif
    return TableBuffer(p);
}

// Whether a separator seen from its parent (the strides of the parent's
// axes in it) is the parent's whole table in the parent's order: then the
// parent's table is its own marginal on the separator.
bool isWholeClique(const std::vector<std::size_t>& strides, const std::vector<int>& dims) {
    std::size_t stride = 1;
    for (std::size_t a = 0; a < strides.size(); ++a) {
        if (strides[a] != stride) return false;
        stride *= us(dims[a]);
    }
    return true;
}

FWError zeroProbability() {
    return FWError("evidence has probability zero: every joint state has probability zero");
}

struct Elimination {
    std::vector<int> order;                    // variables in elimination order
    std::vector<std::vector<int>> neighbours;  // per step: the eliminated variable's neighbours then (ascending)
};

// Greedy elimination orders: fewest fill edges (ties: lower index), fewest
// fill edges then smallest clique table, or smallest clique table. Which is
// best depends on the graph, and each costs milliseconds, so the tree is
// built from the one with the smallest total table size.
enum class Heuristic { MinFill, MinFillThenSize, MinSize };

// Only the scores near an eliminated variable can change, so only those are
// recomputed.
Elimination greedyElimination(const DiscreteModel& model, Heuristic heuristic) {
    const std::size_t n = model.variables.size();
    std::vector<std::vector<int>> adj(n);
    for (const DiscreteFactor& f : model.factors)
        for (int a : f.variables)
            for (int b : f.variables)
                if (a != b) adj[us(a)].push_back(b);
    for (auto& list : adj) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    auto connected = [&](int a, int b) { return std::binary_search(adj[us(a)].begin(), adj[us(a)].end(), b); };
    using Score = std::tuple<long long, double, int>;  // fills, log clique size, variable
    auto score = [&](int v) {
        long long fills = 0;
        double logSize = std::log(static_cast<double>(model.variables[us(v)].states));
        const std::vector<int>& nb = adj[us(v)];
        for (std::size_t p = 0; p < nb.size(); ++p) {
            logSize += std::log(static_cast<double>(model.variables[us(nb[p])].states));
            for (std::size_t q = p + 1; q < nb.size(); ++q)
                if (!connected(nb[p], nb[q])) ++fills;
        }
        switch (heuristic) {
        case Heuristic::MinFill: return Score{fills, 0.0, v};
        case Heuristic::MinFillThenSize: return Score{fills, logSize, v};
        case Heuristic::MinSize: break;
        }
        return Score{0, logSize, v};
    };
    std::set<Score> queue;
    std::vector<Score> current(n);
    for (std::size_t v = 0; v < n; ++v) queue.insert(current[v] = score(static_cast<int>(v)));
    Elimination e;
    std::vector<int>& order = e.order;
    order.reserve(n);
    e.neighbours.reserve(n);
    std::vector<std::size_t> stamp(n, 0);
    while (!queue.empty()) {
        const int v = std::get<2>(*queue.begin());
        queue.erase(queue.begin());
        order.push_back(v);
        e.neighbours.push_back(adj[us(v)]);
        const std::vector<int>& nb = e.neighbours.back();
        // Connect the neighbours pairwise, then drop v.
        for (int a : nb) {
            std::vector<int>& la = adj[us(a)];
            la.erase(std::lower_bound(la.begin(), la.end(), v));
            std::vector<int> merged;
            merged.reserve(la.size() + nb.size());
            std::set_union(la.begin(), la.end(), nb.begin(), nb.end(), std::back_inserter(merged));
            merged.erase(std::remove(merged.begin(), merged.end(), a), merged.end());
            la.swap(merged);
        }
        adj[us(v)].clear();
        const std::size_t mark = order.size();
        auto rescore = [&](int u) {
            if (stamp[us(u)] == mark) return;
            stamp[us(u)] = mark;
            queue.erase(current[us(u)]);
            queue.insert(current[us(u)] = score(u));
        };
        for (int a : nb) {
            rescore(a);
            for (int b : adj[us(a)]) rescore(b);
        }
    }
    return e;
}

}  // namespace

double JunctionTree::defaultMaxTableEntries() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0) return 2e8;  // unknown machine: 1.6 GB of tables
    return std::floor(static_cast<double>(pages) * static_cast<double>(pageSize) / 2.0 / sizeof(double));
}

namespace {
std::string integerText(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
    return buffer;
}
}  // namespace

JunctionTree::JunctionTree(const DiscreteModel& model, double maxTableEntries) : model_(model) {
    if (!(maxTableEntries > 0)) maxTableEntries = defaultMaxTableEntries();
    model.validate();
    Elimination best;
    double bestEntries = std::numeric_limits<double>::infinity();
    for (Heuristic h : {Heuristic::MinFill, Heuristic::MinFillThenSize, Heuristic::MinSize}) {
        Elimination e = greedyElimination(model, h);
        double entries = 0.0;
        for (std::size_t k = 0; k < e.order.size(); ++k) {
            double size = model.variables[us(e.order[k])].states;
            for (int v : e.neighbours[k]) size *= model.variables[us(v)].states;
            entries += size;
        }
        if (entries < bestEntries) {
            bestEntries = entries;
            best = std::move(e);
        }
    }
    buildCliques(best.order, best.neighbours);
    if (!(entries_ <= std::min(maxTableEntries, 1e15))) {
        std::size_t largest = 0;
        for (const Clique& c : cliques_) largest = std::max(largest, c.size);
        throw FWError("exact inference refused: the junction tree needs " + integerText(entries_) +
                      " table entries (largest clique: " + std::to_string(width_ + 1) + " variables, " +
                      std::to_string(largest) + " entries; limit " + integerText(maxTableEntries) +
                      "; raise it with infer --max-entries or the setting maxentries, e.g. exact[maxentries=N])");
    }
}

void JunctionTree::buildCliques(const std::vector<int>& order, const std::vector<std::vector<int>>& neighbours) {
    const std::size_t n = model_.variables.size();
    std::vector<int> position(n);
    for (std::size_t k = 0; k < n; ++k) position[us(order[k])] = static_cast<int>(k);
    // Step k of the elimination gives the clique {order[k]} ∪ neighbours[k]
    // with separator neighbours[k] towards the clique of the neighbour
    // eliminated next.
    std::vector<std::vector<int>> members(n);
    std::vector<int> parent(n, -1), alias(n, -1);
    for (std::size_t k = 0; k < n; ++k) {
        const std::vector<int>& nb = neighbours[k];
        members[k] = nb;
        members[k].insert(std::lower_bound(members[k].begin(), members[k].end(), order[k]), order[k]);
        int parentPos = -1;
        for (int a : nb) parentPos = parentPos < 0 ? position[us(a)] : std::min(parentPos, position[us(a)]);
        parent[k] = parentPos;
    }
    // A parent whose variables all lie in its child can take over the
    // child's variables, and the child is dropped: on dense graphs most
    // elimination cliques are subsets of the one before, and every clique
    // and tree edge costs passes over the tables. The parent keeps its place
    // in the order (after all children) and its own separator. Merging makes
    // the parent's other children talk to a larger table, so it is done
    // only when that costs less than the passes it saves (each edge costs
    // about two passes over the parent's table, each clique two over its own).
    auto tableSize = [&](const std::vector<int>& vars) {
        double size = 1.0;
        for (int v : vars) size *= model_.variables[us(v)].states;
        return size;
    };
    std::vector<int> children(n, 0);
    for (std::size_t k = 0; k < n; ++k)
        if (parent[k] >= 0) ++children[us(parent[k])];
    for (std::size_t k = 0; k < n; ++k) {
        const int p = parent[k];
        if (p < 0) continue;
        const std::vector<int>& mp = members[us(p)];
        if (!std::includes(members[k].begin(), members[k].end(), mp.begin(), mp.end())) continue;
        const double sizeChild = tableSize(members[k]), sizeParent = tableSize(mp);
        const int others = children[us(p)] - 1;
        if (others * (sizeChild - sizeParent) > sizeChild + 2.0 * sizeParent) continue;
        members[us(p)] = members[k];
        children[us(p)] += children[k] - 1;
        alias[k] = p;
    }
    auto resolve = [&](int k) {
        while (k >= 0 && alias[us(k)] >= 0) k = alias[us(k)];
        return k;
    };
    std::vector<int> index(n, -1);
    cliques_.clear();
    for (std::size_t k = 0; k < n; ++k) {
        if (alias[k] >= 0) continue;
        index[k] = static_cast<int>(cliques_.size());
        Clique c;
        // Residual variables first (fastest), then the separator, so that
        // the separator index of an entry is its index / residualSize.
        const std::vector<int>& sep = neighbours[k];
        std::set_difference(members[k].begin(), members[k].end(), sep.begin(), sep.end(),
                            std::back_inserter(c.vars));
        c.residualAxes = static_cast<int>(c.vars.size());
        c.vars.insert(c.vars.end(), sep.begin(), sep.end());
        c.parent = parent[k];  // an elimination step for now
        cliques_.push_back(std::move(c));
    }
    for (Clique& c : cliques_)
        if (c.parent >= 0) c.parent = index[us(resolve(c.parent))];

    width_ = 0;
    entries_ = 0.0;
    largestClique_ = sepBuffer_ = 0;
    for (Clique& c : cliques_) {
        double size = 1.0;
        c.dims.clear();
        for (int v : c.vars) {
            c.dims.push_back(model_.variables[us(v)].states);
            size *= model_.variables[us(v)].states;
        }
        entries_ += size;
        width_ = std::max(width_, static_cast<int>(c.vars.size()) - 1);
    }
    // Refuse before any size_t product can overflow; the caller's limit is
    // checked by the constructor.
    if (entries_ > 1e15) return;
    for (Clique& c : cliques_) {
        c.size = 1;
        for (int d : c.dims) c.size *= us(d);
        largestClique_ = std::max(largestClique_, c.size);
        c.residualSize = 1;
        for (int a = 0; a < c.residualAxes; ++a) c.residualSize *= us(c.dims[us(a)]);
        c.sepOffset = sepBuffer_;
        sepBuffer_ += c.size / c.residualSize;
    }
    // Separator strides seen from the parent.
    for (Clique& c : cliques_) {
        if (c.parent < 0) continue;
        const Clique& p = cliques_[us(c.parent)];
        c.parentToSep.assign(p.vars.size(), 0);
        std::size_t stride = 1;
        for (std::size_t a = us(c.residualAxes); a < c.vars.size(); ++a) {
            const auto at = std::find(p.vars.begin(), p.vars.end(), c.vars[a]);
            c.parentToSep[us(static_cast<int>(at - p.vars.begin()))] = stride;
            stride *= us(c.dims[a]);
        }
    }
    children_.assign(cliques_.size(), {});
    for (std::size_t k = 0; k < cliques_.size(); ++k)
        if (cliques_[k].parent >= 0) children_[us(cliques_[k].parent)].push_back(static_cast<int>(k));
    // Each factor (and each variable's evidence and marginal) goes to the
    // smallest clique holding its scope: every product and marginal walks
    // that clique's whole table. The clique of the scope's first eliminated
    // variable always qualifies; the others are found through the variable
    // whose clique list is shortest.
    std::vector<std::vector<int>> cliquesWith(n);
    for (std::size_t k = 0; k < cliques_.size(); ++k)
        for (int v : cliques_[k].vars) cliquesWith[us(v)].push_back(static_cast<int>(k));
    auto place = [&](const std::vector<int>& scope, std::vector<std::size_t>& strides) {
        const std::vector<int>* candidates = &cliquesWith[us(scope[0])];
        for (int v : scope)
            if (cliquesWith[us(v)].size() < candidates->size()) candidates = &cliquesWith[us(v)];
        int best = -1;
        for (int k : *candidates) {
            const Clique& c = cliques_[us(k)];
            if (best >= 0 && c.size >= cliques_[us(best)].size) continue;
            bool holds = true;
            for (int v : scope) holds = holds && std::find(c.vars.begin(), c.vars.end(), v) != c.vars.end();
            if (holds) best = k;
        }
        const Clique& c = cliques_[us(best)];
        strides.assign(c.vars.size(), 0);
        std::size_t stride = 1;
        for (int v : scope) {
            const auto at = std::find(c.vars.begin(), c.vars.end(), v);
            strides[us(static_cast<int>(at - c.vars.begin()))] = stride;
            stride *= us(model_.variables[us(v)].states);
        }
        return best;
    };
    factorClique_.assign(model_.factors.size(), -1);
    factorStrides_.assign(model_.factors.size(), {});
    for (std::size_t f = 0; f < model_.factors.size(); ++f)
        if (!model_.factors[f].variables.empty())
            factorClique_[f] = place(model_.factors[f].variables, factorStrides_[f]);
    varClique_.assign(n, -1);
    varStrides_.assign(n, {});
    for (std::size_t v = 0; v < n; ++v) varClique_[v] = place({static_cast<int>(v)}, varStrides_[v]);

    // Per clique, what is attached to it, slowest first axis first.
    attached_.assign(cliques_.size(), {});
    auto firstAxis = [](const std::vector<std::size_t>& strides) {
        std::size_t a = 0;
        while (a + 1 < strides.size() && strides[a] == 0) ++a;
        return static_cast<int>(a);
    };
    for (std::size_t f = 0; f < model_.factors.size(); ++f)
        if (factorClique_[f] >= 0)
            attached_[us(factorClique_[f])].push_back({firstAxis(factorStrides_[f]), static_cast<int>(f), false});
    for (std::size_t v = 0; v < n; ++v)
        attached_[us(varClique_[v])].push_back({firstAxis(varStrides_[v]), static_cast<int>(v), true});
    for (auto& list : attached_)
        std::stable_sort(list.begin(), list.end(),
                         [](const Attached& a, const Attached& b) { return a.firstAxis > b.firstAxis; });
    groupPotentialItems();
}

void JunctionTree::groupPotentialItems() {
    // A group table is multiplied into the clique like one item, by a pass
    // over the part of the clique from its fastest axis on; building it
    // costs its size per member. Kept to a size that stays in cache.
    constexpr std::size_t kMaxGroupEntries = 4096;
    groups_.assign(cliques_.size(), {});
    largestGroup_ = 0;
    for (std::size_t ci = 0; ci < cliques_.size(); ++ci) {
        const Clique& c = cliques_[ci];
        const std::vector<Attached>& items = attached_[ci];
        auto stridesOf = [&](const Attached& item) -> const std::vector<std::size_t>& {
            return item.variable ? varStrides_[us(item.index)] : factorStrides_[us(item.index)];
        };
        std::vector<std::vector<char>> uses;  // per group, per clique axis
        std::size_t groupEntries = 0;         // of the groups of more than one item
        std::vector<PotentialGroup>& groups = groups_[ci];
        // Fastest first axis first: those items cost the longest passes.
        for (std::size_t m = items.size(); m-- > 0;) {
            const std::vector<std::size_t>& st = stridesOf(items[m]);
            int best = -1;
            std::size_t bestSize = 0;
            for (std::size_t g = 0; g < groups.size(); ++g) {
                std::size_t size = 1;
                for (std::size_t a = 0; a < c.dims.size(); ++a)
                    if (uses[g][a] || st[a] != 0) size *= us(c.dims[a]);
                if (size <= kMaxGroupEntries && (best < 0 || size < bestSize)) {
                    best = static_cast<int>(g);
                    bestSize = size;
                }
            }
            if (best < 0) {
                groups.emplace_back();
                uses.emplace_back(c.dims.size(), 0);
                best = static_cast<int>(groups.size()) - 1;
            }
            groups[us(best)].members.push_back(m);
            for (std::size_t a = 0; a < c.dims.size(); ++a)
                if (st[a] != 0) uses[us(best)][a] = 1;
        }
        for (std::size_t g = 0; g < groups.size(); ++g) {
            PotentialGroup& group = groups[g];
            group.cliqueStrides.assign(c.dims.size(), 0);
            for (std::size_t a = 0; a < c.dims.size(); ++a)
                if (uses[g][a]) {
                    group.cliqueStrides[a] = group.size;
                    group.axes.push_back(static_cast<int>(a));
                    group.size *= us(c.dims[a]);
                }
            group.firstAxis = group.axes.front();  // every item has a variable
            for (std::size_t m : group.members) {
                std::vector<std::size_t> ms;
                for (int a : group.axes) ms.push_back(stridesOf(items[m])[us(a)]);
                group.memberStrides.push_back(std::move(ms));
            }
            if (group.members.size() > 1) groupEntries += group.size;
        }
        largestGroup_ = std::max(largestGroup_, groupEntries);
        // By descending first axis, as the potentials are built.
        std::stable_sort(groups.begin(), groups.end(), [](const PotentialGroup& a, const PotentialGroup& b) {
            return a.firstAxis > b.firstAxis;
        });
    }
}

bool JunctionTree::collectTable(std::size_t ci, double* t, const Evidence& evidence, const double* up,
                                std::vector<double>& groupTable, const double* ratio, const BlockSink* sink,
                                std::size_t granularity) const {
    const Clique& c = cliques_[ci];
    const std::vector<Attached>& items = attached_[ci];
    const std::vector<PotentialGroup>& groups = groups_[ci];
    auto tableOf = [&](const Attached& item) -> const std::vector<double>* {
        if (!item.variable) return &model_.factors[us(item.index)].table;
        return evidence.empty() || evidence[us(item.index)].empty() ? nullptr : &evidence[us(item.index)];
    };
    auto stridesOf = [&](const Attached& item) -> const std::vector<std::size_t>& {
        return item.variable ? varStrides_[us(item.index)] : factorStrides_[us(item.index)];
    };
    // The potential. P_k, the product of everything attached whose first
    // axis is k or slower, is a table over axes k..K-1; P_k is P_{k+1}
    // repeated along axis k, times the items whose first axis is k. Each
    // item so walks only the part of the table its axes span. Items are
    // multiplied in groups (groupPotentialItems): a group of one goes in
    // directly, a larger one through its small product table.
    std::vector<int> groupDims;
    std::vector<const double*> stageTables;
    std::vector<const std::size_t*> stageStrides;
    std::size_t len = 1, next = 0, groupOffset = 0;
    // P_{k+1}: all ones (nullptr) until the first item, for which nothing
    // is written; the ratio itself, read where it is, when it comes first;
    // else t. 1 * x is x: the same bits as multiplying it all out.
    const double* source = nullptr;
    for (std::size_t k = c.dims.size(); k-- > 0;) {
        const std::size_t ck = us(c.dims[k]);
        // The tables of this stage's groups: a group of one is its item's
        // own table, a larger one is first multiplied into its small table.
        stageTables.clear();
        stageStrides.clear();
        for (; next < groups.size() && us(groups[next].firstAxis) == k; ++next) {
            const PotentialGroup& group = groups[next];
            if (group.members.size() == 1) {
                const Attached& item = items[group.members[0]];
                if (const std::vector<double>* source = tableOf(item)) {
                    stageTables.push_back(source->data());
                    stageStrides.push_back(stridesOf(item).data() + k);
                }
                continue;
            }
            groupDims.clear();
            for (int a : group.axes) groupDims.push_back(c.dims[us(a)]);
            double* table = groupTable.data() + groupOffset;
            groupOffset += group.size;
            std::fill_n(table, group.size, 1.0);
            bool any = false;
            for (std::size_t m = 0; m < group.members.size(); ++m) {
                const std::vector<double>* source = tableOf(items[group.members[m]]);
                if (!source) continue;
                multiplyAligned(groupDims.data(), group.memberStrides[m].data(), groupDims.size(), table,
                                source->data());
                any = true;
            }
            if (any) {
                stageTables.push_back(table);
                stageStrides.push_back(group.cliqueStrides.data() + k);
            }
        }
        if (!stageTables.empty()) {
            len *= ck;
            // The last stage of a clique without children's messages (and
            // with its ratio in already) is final: it can go to the sink.
            if (k == 0 && sink && children_[ci].empty() && !(ratio && c.residualAxes == 0) &&
                blockEntries(c.dims.data(), c.dims.size()) % granularity == 0) {
                expandAndMultiply(c.dims.data(), c.dims.size(), source, t, len, stageTables, stageStrides, sink);
                return true;
            }
            expandAndMultiply(c.dims.data() + k, c.dims.size() - k, source, t, len, stageTables, stageStrides,
                              static_cast<const BlockSink*>(nullptr));
            source = t;
        } else if (!source) {
            len *= ck;  // still all ones
        } else if (source != t) {
            // Expand the ratio into t (another buffer: no overlap).
            for (std::size_t r = 0; r < len; ++r)
                for (std::size_t x = 0; x < ck; ++x) t[r * ck + x] = source[r];
            len *= ck;
            source = t;
        } else {
            // In place, from the back (entry r goes to r * ck .. r * ck + ck - 1,
            // never below r). Binary axes, the common case, two entries at a time.
            std::size_t r = len;
            if (ck == 2)
                for (; r >= 2; r -= 2) {
                    const double a = t[r - 2], b = t[r - 1];
                    double* d = t + 2 * (r - 2);
                    d[3] = b;
                    d[2] = b;
                    d[1] = a;
                    d[0] = a;
                }
            while (r-- > 0) {
                const double value = t[r];
                for (std::size_t x = 0; x < ck; ++x) t[r * ck + x] = value;
            }
            len *= ck;
        }
        // P_k over exactly the separator axes is laid out as the separator:
        // the ratio from the parent goes in here, over size / residualSize
        // entries instead of a pass over the whole clique (or is P_k itself
        // if nothing came before it).
        if (ratio && k == us(c.residualAxes)) {
            if (!source)
                source = ratio;
            else
                for (std::size_t q = 0; q < len; ++q) t[q] *= ratio[q];
        }
    }
    // Ones or the ratio alone: written out now.
    if (!source)
        std::fill_n(t, len, 1.0);
    else if (source != t)
        std::copy_n(source, len, t);
    // The children's messages, in index order (as they were sent).
    for (int child : children_[ci]) {
        const Clique& h = cliques_[us(child)];
        multiplyAligned(c.dims.data(), h.parentToSep.data(), c.dims.size(), t, up + h.sepOffset);
    }
    return false;
}

ExactResult JunctionTree::run(const Evidence& evidence, Mode mode, bool factorBeliefs,
                              const std::atomic<bool>* stop) const {
    ExactInference::checkEvidence(model_, evidence);
    // Polled once per clique and pass: a clique is at most 2e8 entries, so
    // a request is noticed within a fraction of a second.
    auto checkStop = [stop] {
        if (stop && stop->load(std::memory_order_relaxed)) throw FWError("exact inference cancelled");
    };
    const bool mx = mode == Mode::MaxProduct;
    const std::size_t nv = model_.variables.size();
    auto reduce = [mx](const double* p, std::size_t count) { return mx ? maxOf(p, count) : sumOf(p, count); };
    auto stridesOf = [&](const Attached& item) -> const std::vector<std::size_t>& {
        return item.variable ? varStrides_[us(item.index)] : factorStrides_[us(item.index)];
    };

    // Shafer-Shenoy storage with Hugin arithmetic: only the messages are
    // kept, and each clique's table is rebuilt in one scratch table when
    // it is needed (once in collect, once in distribute), instead of
    // keeping every clique table from collect to distribute. Rebuilding
    // costs a few passes over the clique; memory the process touches for
    // the first time costs far more here (a page fault per 4 KiB, on this
    // project's VMs ~2 ns per byte, 344 MB on DBN_11). The rebuilt table
    // is the same bits as a kept one (same operations in the same order),
    // so the results equal those of the kept tables.
    // Every entry is written before it is read: no need to zero it.
    const TableBuffer scratchStore = allocateTables(largestClique_);
    double* const t = scratchStore.get();
    // Per separator the message up the tree, written by collect. Once the
    // parent's belief is known, distribute replaces it by the factor it
    // multiplies into the child (that belief on the separator over the
    // message): the message is not needed after that, and one buffer of
    // separators is half the memory of two (on DBN_11 the separators hold
    // half as many entries as the cliques).
    const TableBuffer upStore = allocateTables(sepBuffer_);
    double* const upData = upStore.get();
    double logScale = 0.0;
    for (std::size_t f = 0; f < model_.factors.size(); ++f)
        if (factorClique_[f] < 0) {  // a constant factor (no variables)
            const double x = model_.factors[f].table[0];
            if (!(x > 0.0)) throw zeroProbability();
            logScale += std::log(x);
        }
    std::vector<double> groupTable(largestGroup_);

    // Collect (children before parents): sum or max the residual variables
    // out, normalise, send to the parent.
    for (std::size_t ci = 0; ci < cliques_.size(); ++ci) {
        checkStop();
        const Clique& c = cliques_[ci];
        const std::size_t cv = c.residualSize, m = c.size / cv;
        if (c.parent < 0) {
            collectTable(ci, t, evidence, upData, groupTable);
            const double norm = reduce(t, c.size);
            if (!(norm > 0.0)) throw zeroProbability();
            logScale += std::log(norm);
            continue;
        }
        double* u = upData + c.sepOffset;
        // The message is the table's sums over runs of its residual
        // entries: taken from the last pass's blocks as they are made when
        // that can be (the table is then never written), else from t.
        const BlockSink toMessage = [&](std::size_t i, const double* entries, std::size_t n) {
            reduceRuns(entries, u + i / cv, n / cv, cv, mx);
        };
        if (!collectTable(ci, t, evidence, upData, groupTable, nullptr, &toMessage, cv)) reduceRuns(t, u, m, cv, mx);
        const double norm = reduce(u, m);
        if (!(norm > 0.0)) throw zeroProbability();
        const double inv = 1.0 / norm;
        for (std::size_t j = 0; j < m; ++j) u[j] *= inv;
        logScale += std::log(norm);
    }

    // Distribute (parents before children), Hugin style: a child's belief is
    // its collect table times (parent's belief on the separator) / (the
    // message it sent). Where that message is 0 the parent's belief is 0
    // too, and the ratio is taken as 0. Each clique's belief is used while
    // it is in the scratch table: the ratios for its children, the MAP
    // assignment of its residual variables (max-product; its separator is
    // assigned by then), the marginals of its items.
    ExactResult r;
    std::vector<std::vector<double>>& varOut = mx ? r.maxMarginals : r.marginals;
    varOut.resize(nv);
    const bool wantFactors = factorBeliefs && !mx;
    if (wantFactors) r.factorBeliefs.resize(model_.factors.size());
    if (mx) r.map.assign(nv, 0);
    std::vector<double> sep;
    for (std::size_t ci = cliques_.size(); ci-- > 0;) {
        checkStop();
        const Clique& c = cliques_[ci];
        // The last clique of collect is still in the scratch table (a
        // root: no ratio). The others are rebuilt times their ratio, which
        // gives the belief up to a constant: it is not normalised (that
        // was a pass over the clique), the quantities taken from it are.
        const std::vector<Attached>& items = attached_[ci];
        auto wanted = [&](const Attached& item) { return item.variable || wantFactors; };
        auto outputOf = [&](const Attached& item) -> std::vector<double>& {
            std::vector<double>& out = item.variable ? varOut[us(item.index)] : r.factorBeliefs[us(item.index)];
            out.assign(item.variable ? us(model_.variables[us(item.index)].states)
                                     : model_.factors[us(item.index)].table.size(),
                       0.0);
            return out;
        };
        auto normalise = [&](std::vector<double>& out) {
            double sum = 0.0;
            for (double x : out) sum += x;
            // The belief is positive somewhere when the evidence is
            // (collect checked that), unless it underflowed.
            if (!(sum > 0.0)) throw zeroProbability();
            for (double& x : out) x /= sum;
        };
        bool streamed = false;
        if (ci + 1 != cliques_.size()) {
            const double* ratio = c.parent >= 0 ? upData + c.sepOffset : nullptr;
            // Sum-product, and every wanted item reads the whole belief
            // (first axis 0): their marginals can be taken from the last
            // pass's blocks as they are made (a leaf of DBN_11: the marginal
            // of its one residual variable), in the same order as from t.
            const bool streamable =
                !mx && children_[ci].empty() &&
                std::all_of(items.begin(), items.end(), [&](const Attached& a) { return !wanted(a) || a.firstAxis == 0; });
            if (streamable) {
                struct Reduction {
                    std::vector<double>* out;
                    BlockView view;
                    std::vector<std::size_t> starts;  // per block
                };
                std::vector<Reduction> reductions;
                const std::size_t inner = innerAxes(c.dims.data(), c.dims.size());
                for (const Attached& item : items) {
                    if (!wanted(item)) continue;
                    Reduction red{&outputOf(item), blockView(c.dims.data(), stridesOf(item).data(), inner), {}};
                    forEachBlockStart(c.dims.data(), stridesOf(item).data(), c.dims.size(), inner,
                                      [&](std::size_t j) { red.starts.push_back(j); });
                    reductions.push_back(std::move(red));
                }
                const BlockSink toMarginals = [&](std::size_t i, const double* entries, std::size_t n) {
                    for (Reduction& red : reductions)
                        reduceBlock(entries, red.out->data() + red.starts[i / n], red.view, n, false);
                };
                streamed = collectTable(ci, t, evidence, upData, groupTable, ratio, &toMarginals);
                if (streamed)
                    for (Reduction& red : reductions) normalise(*red.out);
            }
            if (!streamed) collectTable(ci, t, evidence, upData, groupTable, ratio);
        }
        if (streamed) continue;

        // Ratios for the children: (belief on the separator / belief's
        // total) / message. Any separator's sum is the total; the first
        // child's gives it.
        double inv = 0.0;
        for (std::size_t h = 0; h < children_[ci].size(); ++h) {
            const Clique& child = cliques_[us(children_[ci][h])];
            const std::size_t hm = child.size / child.residualSize;
            const double* marginal = t;  // the separator is the whole clique, in its order
            if (!isWholeClique(child.parentToSep, c.dims)) {
                sep.assign(hm, 0.0);
                reduceAligned(c.dims.data(), child.parentToSep.data(), c.dims.size(), t, sep.data(), mx);
                marginal = sep.data();
            }
            if (h == 0) {
                const double norm = reduce(marginal, hm);
                if (!(norm > 0.0)) throw zeroProbability();
                inv = 1.0 / norm;
            }
            double* u = upData + child.sepOffset;  // the message, then the ratio
            ratioOverMessage(marginal, inv, u, hm);
        }

        if (mx) {
            // Its max-marginal picks the residual variables jointly.
            std::size_t j = 0, stride = 1;
            for (std::size_t a = us(c.residualAxes); a < c.vars.size(); ++a) {
                j += stride * us(r.map[us(c.vars[a])]);
                stride *= us(c.dims[a]);
            }
            const double* block = t + j * c.residualSize;
            std::size_t best = static_cast<std::size_t>(std::max_element(block, block + c.residualSize) - block);
            for (int a = 0; a < c.residualAxes; ++a) {
                r.map[us(c.vars[us(a)])] = static_cast<int>(best % us(c.dims[us(a)]));
                best /= us(c.dims[us(a)]);
            }
        }

        // Marginals of the attached items: Q_k, the belief with axes
        // 0..k-1 summed (maxed) out, is Q_{k-1} reduced along its fastest
        // axis, in place (the belief is not needed after this); an item
        // whose first axis is k is read from Q_k.
        std::size_t level = 0, len = c.size;
        for (auto item = items.rbegin(); item != items.rend(); ++item) {
            if (!wanted(*item)) continue;
            for (; level < us(item->firstAxis); ++level) {
                const std::size_t ck = us(c.dims[level]);
                len /= ck;
                reduceRuns(t, t, len, ck, mx);
            }
            std::vector<double>& out = outputOf(*item);
            reduceAligned(c.dims.data() + level, stridesOf(*item).data() + level, c.dims.size() - level, t,
                          out.data(), mx);
            normalise(out);
        }
    }
    if (wantFactors)
        for (std::size_t f = 0; f < model_.factors.size(); ++f)
            if (factorClique_[f] < 0) r.factorBeliefs[f] = {1.0};

    if (!mx) {
        r.logZ = logScale;
        return r;
    }
    r.mapLogScore = ExactInference::logScore(model_, evidence, r.map);
    r.logZ = r.mapLogScore;
    return r;
}
