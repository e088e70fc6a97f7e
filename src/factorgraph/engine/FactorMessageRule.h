#pragma once

#include <cstddef>

// The extension point of Table 2.3 "New nodes can define their own specific
// message passing behaviour": a factor with a rule computes its outgoing
// messages with it instead of the sum-/max-product kernels (eq. A.8). The
// hierarchical navigation network's nodes are the intended users. Beliefs
// and logZ still use the factor's table; its table may be all zero (or zero
// under the incoming messages) where the rule's messages are not: the
// factor's belief is then uniform and its share of the Bethe logZ zero,
// instead of the refusal a standard factor gets. logZ of a graph with rules
// is not the partition function of the tables in general.
//
// Rules must be deterministic and thread-safe (the parallel schedule calls
// them from several threads for different factors).
class FactorMessageRule {
public:
    virtual ~FactorMessageRule() = default;
    // `table` in memory order (first axis fastest), `dims[a]` states per
    // axis, `in[a]` the incoming (variable -> factor) message of axis a.
    // Write every outgoing message out[a] (dims[a] entries, non-negative,
    // not all zero; it need not be normalised) — or only out[onlyAxis] when
    // onlyAxis >= 0. `maxProduct` tells which BP variant is running.
    virtual void messages(const double* table, const int* dims, int degree, const double* const* in,
                          double* const* out, int onlyAxis, bool maxProduct) const = 0;
};
