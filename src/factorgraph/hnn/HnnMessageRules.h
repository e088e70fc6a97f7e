#pragma once

#include "factorgraph/engine/FactorMessageRule.h"

// The message rules of the hierarchical navigation network's factor-like
// nodes (Fig. 4.7), for belief propagation on an ordinary factor graph.
//
// The HNN's messages flow in one direction. Each rule sends the HNN message
// on its output axis (axis 0, "downstream") and all ones on every other
// axis ("upstream"). A variable's message to a factor is the product of the
// messages from its other factors; the upstream ones are all ones, so every
// variable forwards what its one upstream factor sends, as the blue nodes
// of Fig. 4.7 do. With a sequential schedule in the network's order BP
// reaches the fixed point in one sweep (the next one confirms it).
//
// BP normalises every message; each rule is used in a way that does not
// depend on the scale of its inputs (linear in each input, or, at the +
// node, normalising its inputs first), so the fixed point equals
// HnnNetwork::propagate up to the scale of each message.
//
// An all-zero message cannot be sent (BP refuses it, and it carries no
// preference): where a rule's contraction is all zero (an instructor that
// has not learnt anything yet, or one that knows nothing for this
// position), it sends all ones, a uniform message. HnnNetwork's + node
// counts an all-zero g as uniform alike, and the evaluation controller
// takes an all-zero action message as uniform.
//
// The rules are the same under max-product (their messages are not sums
// over configurations that max-product would replace by maxima), so the
// `maxProduct` flag is ignored. They keep no state: deterministic and
// thread-safe.
namespace hnn {

// V(h), W(h) (eqs. 4.1, 4.2): axes (output, input), table t[i + n_out * j]
// = m_ij; out[0]_i = sum_j t[i + n_out * j] in[1]_j, out[1] = ones.
class MapRule : public FactorMessageRule {
public:
    void messages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                  int onlyAxis, bool maxProduct) const override;
};

// F(h) (eq. 4.3) and G: axes (output [k], position [i], subgoal above [j]),
// table t[k + n_k * (i + n_i * j)];
// out[0]_k = sum_{i,j} t[k + n_k * (i + n_i * j)] in[1]_i in[2]_j, the
// other outputs ones.
class InstructorRule : public FactorMessageRule {
public:
    void messages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                  int onlyAxis, bool maxProduct) const override;
};

// The + node (eqs. 4.5-4.7): axes (S(h), D(h), g(h));
// out[0] = alpha in[1] / sum(in[1]) + (1 - alpha) in[2] / sum(in[2]).
// At the top level the node has two axes (S, D): out[0] = in[1] / sum.
// The other outputs are ones; the table is not used. An input that sums to
// zero (BP never sends one) counts as uniform.
class SumRule : public FactorMessageRule {
public:
    explicit SumRule(double destinationWeight) : alpha_(destinationWeight) {}
    double destinationWeight() const { return alpha_; }
    void messages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                  int onlyAxis, bool maxProduct) const override;

private:
    double alpha_;
};

}  // namespace hnn
