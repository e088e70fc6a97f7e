#pragma once

#include <vector>

class BPCore;
class CompiledGraph;

// The exact schedule on forests: one pass from the leaves to each
// component's root variable and one back, after which every message is
// final and the beliefs are the exact marginals. The log normalisers
// collected on the way up give the exact log Z.
class ForestPass {
public:
    // The order of the passes (BFS from each component's first variable);
    // empty unless the graph is a forest.
    explicit ForestPass(const CompiledGraph& graph);

    void run(BPCore& core);
    double logZ(const BPCore& core) const;

    // Factors in BFS order; per factor the axis pointing to its parent
    // variable; the root of each component (MAP decoding on forests).
    const std::vector<int>& order() const { return order_; }
    int parentAxis(int f) const { return parentAxis_[static_cast<std::size_t>(f)]; }
    const std::vector<int>& roots() const { return roots_; }

private:
    std::vector<int> order_, parentAxis_, roots_;
    std::vector<double> f2vLogScale_, v2fLogScale_;  // per factor: log normalisers of the upward pass
};
