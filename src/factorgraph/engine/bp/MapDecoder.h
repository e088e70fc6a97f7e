#pragma once

#include "factorgraph/engine/InferenceResult.h"

#include <vector>

class BPCore;
class CompiledGraph;
class ForestPass;

// Max-product BP's MAP assignment from the final messages and
// max-marginals: consistent backtracking on forests (exact), greedy
// decoders with repair and iterated conditional modes on loopy graphs.
class MapDecoder {
public:
    MapDecoder(const BPCore& core, const ForestPass& forest);

    // Fills result.map; `result.exact` says whether the forest pass ran.
    void decode(InferenceResult& result) const;
    // log prod_a f_a(x_a) + log prod_i e_i(x_i) (-inf if any term is 0).
    double logScore(const std::vector<int>& x) const;

private:
    void decodeLoopy(std::vector<int>& x) const;
    void decodeAlongGraph(std::vector<int>& x) const;
    void decodeInModelOrder(std::vector<int>& x) const;
    void improveSingleVariables(std::vector<int>& x) const;
    double bestAgreeingEntry(int f, const std::vector<int>& x, const std::vector<char>& fixed,
                             const double* const* weight, std::vector<int>& best) const;

    const BPCore& core_;
    const ForestPass& forest_;
    const CompiledGraph& graph_;
};
