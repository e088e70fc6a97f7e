#include "factorgraph/engine/bp/MapDecoder.h"

#include "factorgraph/engine/FactorKernels.h"
#include "factorgraph/engine/MapSearch.h"
#include "factorgraph/engine/bp/BPCore.h"
#include "factorgraph/engine/bp/ForestPass.h"

#include <algorithm>
#include <cmath>

using bp::us;

namespace {

std::size_t argmaxFirst(const double* p, std::size_t n) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (p[i] > p[best]) best = i;
    return best;
}

}  // namespace

MapDecoder::MapDecoder(const BPCore& core, const ForestPass& forest)
    : core_(core), forest_(forest), graph_(core.graph()) {}

double MapDecoder::logScore(const std::vector<int>& x) const {
    double s = 0.0;
    for (int v = 0; v < graph_.variableCount(); ++v) s += std::log(core_.evidence()[core_.variableOffset(v) + us(x[us(v)])]);
    for (int f = 0; f < graph_.factorCount(); ++f) {
        std::size_t idx = 0;
        for (int a = 0; a < graph_.degree(f); ++a)
            idx += graph_.factorStrides(f)[a] * us(x[us(graph_.factorVariables(f)[a])]);
        s += std::log(graph_.table(f)[idx]);
    }
    return s;
}

void MapDecoder::decode(InferenceResult& result) const {
    const int nv = graph_.variableCount();
    std::vector<int>& x = result.map;
    x.assign(us(nv), 0);
    for (int v = 0; v < nv; ++v)
        x[us(v)] = static_cast<int>(argmaxFirst(core_.variableBeliefs() + core_.variableOffset(v), us(graph_.states(v))));
    if (!result.exact) {
        decodeLoopy(x);
        return;
    }
    // Forest: fix each root at its max-marginal's argmax, then let every
    // factor (parents first) pick its children's states jointly from its
    // slice at the parent's state, weighted by the children's subtree
    // messages. One joint choice per factor keeps ties consistent. (In BFS
    // order a factor's parent is its only fixed variable.)
    std::vector<char> fixed(us(nv), 0);
    for (const int r : forest_.roots()) fixed[us(r)] = 1;
    std::vector<int> bestState(FactorKernels::kMaxDegree);
    for (const int f : forest_.order()) {
        const int d = graph_.degree(f);
        const int* vars = graph_.factorVariables(f);
        const double* weight[FactorKernels::kMaxDegree];
        for (int a = 0; a < d; ++a) weight[a] = core_.v2f() + graph_.messageOffset(graph_.firstEdge(f) + a);
        bestAgreeingEntry(f, x, fixed, weight, bestState);
        for (int a = 0; a < d; ++a)
            if (a != forest_.parentAxis(f)) {
                x[us(vars[a])] = bestState[us(a)];
                fixed[us(vars[a])] = 1;
            }
    }
}

// The entry of factor f with the largest table value times weight[a] of
// each free axis a, among the entries that agree with the fixed variables;
// its states go to best. Returns that score (-1 when the factor has no
// entries, which does not happen for a valid graph). Only the entries that
// agree are visited (the box of the free axes at the fixed states), in
// memory order, and each score multiplies the weights in axis order, so
// the choice, ties included, is that of a scan over the whole table.
double MapDecoder::bestAgreeingEntry(int f, const std::vector<int>& x, const std::vector<char>& fixed,
                                            const double* const* weight, std::vector<int>& best) const {
    const int d = graph_.degree(f);
    const int* vars = graph_.factorVariables(f);
    const int* dims = graph_.factorDims(f);
    const std::size_t* strides = graph_.factorStrides(f);
    const double* t = graph_.table(f);
    int state[FactorKernels::kMaxDegree] = {};
    int freeAxes[FactorKernels::kMaxDegree];
    int freeCount = 0;
    std::size_t offset = 0;
    for (int a = 0; a < d; ++a) {
        if (fixed[us(vars[a])]) {
            state[a] = x[us(vars[a])];
            offset += strides[a] * us(state[a]);
        } else {
            freeAxes[freeCount++] = a;
        }
    }
    double bestScore = -1.0;
    if (graph_.tableSize(f) == 0) return bestScore;
    if (freeCount == 0) {  // every variable fixed: one entry, no weights
        std::copy(state, state + d, best.begin());
        return t[offset];
    }
    // A row along the first free axis at a time; the other free axes'
    // weights are loaded once per row and still multiplied in axis order.
    const int a0 = freeAxes[0];
    const double* w0 = weight[a0];
    const std::size_t s0 = strides[a0];
    double rest[FactorKernels::kMaxDegree];
    for (;;) {
        for (int j = 1; j < freeCount; ++j) rest[j] = weight[freeAxes[j]][state[freeAxes[j]]];
        for (int x = 0; x < dims[a0]; ++x) {
            double score = t[offset + s0 * us(x)] * w0[x];
            for (int j = 1; j < freeCount; ++j) score *= rest[j];
            if (score > bestScore) {
                bestScore = score;
                state[a0] = x;
                std::copy(state, state + d, best.begin());
            }
        }
        state[a0] = 0;
        // Next row of the box.
        int j = 1;
        for (; j < freeCount; ++j) {
            const int a = freeAxes[j];
            if (++state[a] < dims[a]) {
                offset += strides[a];
                break;
            }
            offset -= strides[a] * us(dims[a] - 1);
            state[a] = 0;
        }
        if (j == freeCount) return bestScore;
    }
}

// Loopy graphs: independent argmaxes of the max-marginals (what x holds on
// entry) can contradict each other when there are ties, and give an
// assignment of probability zero. Two greedy decoders fix the variables
// factor by factor instead, each factor choosing the best joint state of
// its still-free variables that agrees with the ones fixed before
// (decodeAlongGraph, decodeInModelOrder). Neither is better on every model
// (on the public models each wins somewhere), so both run and the
// assignment with the higher score is kept. Each is then repaired by a
// bounded search if it still has probability zero (MapSearch.h), and
// improved by iterated conditional modes, which never lowers the score.
void MapDecoder::decodeLoopy(std::vector<int>& x) const {
    std::vector<int> alongGraph = x, inModelOrder = x;
    decodeAlongGraph(alongGraph);
    decodeInModelOrder(inModelOrder);
    auto finish = [this](std::vector<int>& candidate) {
        if (std::isinf(logScore(candidate))) {
            constexpr std::size_t kSearchBudget = 20'000'000;  // table entries: well under a second
            MapSearch::findPositiveAssignment({graph_, core_.evidence(), core_.variableBeliefs(), core_.variableOffsets()}, candidate,
                                              kSearchBudget);
        }
        improveSingleVariables(candidate);
        return logScore(candidate);
    };
    const double scoreAlong = finish(alongGraph), scoreInOrder = finish(inModelOrder);
    x = scoreInOrder > scoreAlong ? inModelOrder : alongGraph;
}

// Depth-first over each connected part from its first variable (which keeps
// its argmax): every factor reached is scored by its max-product belief
// (table times the incoming variable->factor messages), and the other
// factors of the variables it fixes come next, so a factor's choice is
// constrained by the neighbours fixed just before it (libDAI's findMaximum
// walks the graph the same way).
void MapDecoder::decodeAlongGraph(std::vector<int>& x) const {
    const int nv = graph_.variableCount();
    std::vector<char> fixed(us(nv), 0), visited(us(graph_.factorCount()), 0);
    std::vector<int> pending;  // factors to visit (a stack: depth-first)
    std::vector<int> bestState(FactorKernels::kMaxDegree);
    auto fix = [&](int v, int s) {
        x[us(v)] = s;
        fixed[us(v)] = 1;
        for (const int* e = graph_.variableEdgesBegin(v); e != graph_.variableEdgesEnd(v); ++e)
            if (!visited[us(graph_.edgeFactor(*e))]) pending.push_back(graph_.edgeFactor(*e));
    };
    for (int root = 0; root < nv; ++root) {
        if (fixed[us(root)]) continue;
        fix(root, x[us(root)]);
        while (!pending.empty()) {
            const int f = pending.back();
            pending.pop_back();
            if (visited[us(f)]) continue;
            visited[us(f)] = 1;
            const int d = graph_.degree(f);
            const double* weight[FactorKernels::kMaxDegree];
            for (int a = 0; a < d; ++a) weight[a] = core_.v2f() + graph_.messageOffset(graph_.firstEdge(f) + a);
            bestAgreeingEntry(f, x, fixed, weight, bestState);  // some entry agrees: fixed variables have one state
            const int* vars = graph_.factorVariables(f);
            for (int a = 0; a < d; ++a)
                if (!fixed[us(vars[a])]) fix(vars[a], bestState[us(a)]);
        }
    }
}

// Factors in model order, scored by the table times the free variables'
// max-marginals.
void MapDecoder::decodeInModelOrder(std::vector<int>& x) const {
    std::vector<char> fixed(us(graph_.variableCount()), 0);
    std::vector<int> bestState(FactorKernels::kMaxDegree);
    for (int f = 0; f < graph_.factorCount(); ++f) {
        const int d = graph_.degree(f);
        const int* vars = graph_.factorVariables(f);
        const double* weight[FactorKernels::kMaxDegree];
        for (int a = 0; a < d; ++a) weight[a] = core_.variableBeliefs() + core_.variableOffset(vars[a]);
        if (bestAgreeingEntry(f, x, fixed, weight, bestState) < 0.0) continue;
        for (int a = 0; a < d; ++a) {
            x[us(vars[a])] = bestState[us(a)];
            fixed[us(vars[a])] = 1;
        }
    }
}

// Iterated conditional modes. A state is better when fewer of the
// variable's terms (evidence and factors) are zero, then when the log of
// the product of the non-zero ones is larger, so that an assignment of
// probability zero can still be repaired step by step.
void MapDecoder::improveSingleVariables(std::vector<int>& x) const {
    const int nv = graph_.variableCount();
    struct Score {
        int zeros = 0;
        double log = 0.0;
        bool operator>(const Score& o) const { return zeros != o.zeros ? zeros < o.zeros : log > o.log; }
    };
    auto addTerm = [](Score& s, double value) {
        if (value > 0.0)
            s.log += std::log(value);
        else
            ++s.zeros;
    };
    auto localScore = [&](int v) {
        Score s;
        addTerm(s, core_.evidence()[core_.variableOffset(v) + us(x[us(v)])]);
        for (const int* p = graph_.variableEdgesBegin(v); p != graph_.variableEdgesEnd(v); ++p) {
            const int f = graph_.edgeFactor(*p);
            const int* vars = graph_.factorVariables(f);
            const std::size_t* strides = graph_.factorStrides(f);
            std::size_t index = 0;
            for (int a = 0; a < graph_.degree(f); ++a) index += strides[a] * us(x[us(vars[a])]);
            addTerm(s, graph_.table(f)[index]);
        }
        return s;
    };
    for (int sweep = 0; sweep < 20; ++sweep) {
        bool changed = false;
        for (int v = 0; v < nv; ++v) {
            const int keep = x[us(v)];
            Score bestScore = localScore(v);
            int bestState = keep;
            for (int s = 0; s < graph_.states(v); ++s) {
                if (s == keep) continue;
                x[us(v)] = s;
                const Score score = localScore(v);
                if (score > bestScore) {
                    bestScore = score;
                    bestState = s;
                }
            }
            x[us(v)] = bestState;
            changed = changed || bestState != keep;
        }
        if (!changed) break;
    }
}
