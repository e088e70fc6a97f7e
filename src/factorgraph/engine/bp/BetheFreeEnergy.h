#pragma once

#include <vector>

class BPCore;

// log Z on loopy graphs: libDAI's Bethe approximation from the current
// beliefs and messages. Keeps its per-node buffer between runs.
class BetheFreeEnergy {
public:
    double logZ(BPCore& core);

private:
    std::vector<double> terms_;  // per variable, then per factor
};
