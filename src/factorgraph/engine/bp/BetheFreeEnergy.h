#pragma once

#include "factorgraph/engine/bp/Buffer.h"

class BPCore;

// log Z on loopy graphs: libDAI's Bethe approximation from the current
// beliefs and messages. Keeps its per-node buffer between runs.
class BetheFreeEnergy {
public:
    double logZ(BPCore& core);

private:
    // Per variable, then per factor; not zero-filled: each thread writes
    // its own chunks first.
    bp::Buffer terms_;
};
