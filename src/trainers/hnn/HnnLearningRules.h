#pragma once

#include "factorgraph/hnn/HnnNetwork.h"

#include <vector>

class PortableRandom;

// The local learning rules of an HNN (§4.5.1). Each rule belongs to one node
// and sees only that node's messages; it keeps what it must remember (running
// statistics, traces, short message histories) itself.

// V(h) or W(h): winner-take-all clustering (eqs. 4.9-4.12).
class ClusterRule {
public:
    struct Rates {
        double statistics = 0.002;  // alpha = beta of eqs. 4.10, 4.11
        double decay = 0.88;        // gamma of eq. 4.12
        double increment = 0.0015;  // epsilon of eq. 4.12
    };

    ClusterRule(int inputs, int outputs);

    // One data point: `in` is the message the node received, `out` the one it
    // sent (out = map * in). Picks the winning output row i* and input column
    // j* by their deviations from the running means (eq. 4.9), updates the
    // statistics, the trace x, adds x to row i* and normalises the columns.
    void learn(HnnMap& map, const std::vector<double>& in, const std::vector<double>& out, const Rates& rates,
               PortableRandom& random);

    // The winners of the last call (for views and tests).
    int lastOutputWinner() const { return lastOut_; }
    int lastInputWinner() const { return lastIn_; }

private:
    struct Statistics {
        std::vector<double> mean, variance;
        // argmax_i (x_i - mean_i) / sigma_i with the statistics so far; ties
        // broken at random so that no state is favoured by its index.
        int winner(const std::vector<double>& x, PortableRandom& random) const;
        void update(const std::vector<double>& x, double rate);
    };
    Statistics in_, out_;
    std::vector<double> trace_;  // x of eq. 4.12, over input states
    int lastOut_ = -1, lastIn_ = -1;
};

// F(h): the inter-level instructor (eqs. 4.13, 4.14) with tau(h) = 2^h.
// During training D(h)'s message is the position one step after P(h)'s; the
// trace pairs P(h) with an extra delay of one step (§4.5.1), so that F(h)
// learns subgoals reachable within tau(h) steps.
class InstructorRule {
public:
    InstructorRule(int level, int states, int statesAbove);

    // p = P(h)'s message, d = D(h)'s, sAbove = S(h+1)'s, at this time step.
    // Adds eta * (sAbove(t) - sAbove(t - tau(h+1)))_j * trace_ik to f_ijk
    // (kept >= 0: a message is never negative). Entries of p and changes of
    // sAbove below relativeCutoff of their largest add no term, as in the
    // network's contractions (HnnNetwork::relativeCutoff).
    void learn(std::vector<double>& f, const std::vector<double>& p, const std::vector<double>& d,
               const std::vector<double>& sAbove, double rate, double relativeCutoff);

    int delay() const { return tau_; }

private:
    int n_, above_, tau_, tauAbove_;
    long steps_ = 0;
    // Ring buffers, newest at index (steps_ - 1) % size.
    std::vector<std::vector<double>> pHistory_, dHistory_, sHistory_;
    std::vector<double> trace_;
    std::vector<int> activeRows_, significant_;
};

// G: the action instructor. The dissertation gives no rule for it; this one
// follows the others in using only G's own messages: P(0)'s p, S(0)'s s and
// A's message, which during training is the executed action (one-hot). G's
// table is the P(P, A, D) of Fig. 4.2a: for the winning states i* of p and
// j* of s (during training s is mostly the next position's code), the row
// g_{j* i* .} moves towards the executed action by a delta rule,
//   g_{j* i* k} += eta * ([k = a] - g_{j* i* k}),
// so that it estimates how often each action took the agent from i* to j*.
// Pairs never seen keep 0 and propose nothing (docs/models.md).
class ActionInstructorRule {
public:
    void learn(std::vector<double>& g, int states, int actions, const std::vector<double>& p,
               const std::vector<double>& s, int executedAction, double rate) const;
};
