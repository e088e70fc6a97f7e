#include "trainers/hnn/HnnLearningRules.h"

#include "datasources/worlds/PortableRandom.h"
#include "factorgraph/hnn/HnnVectorCode.h"

#include <algorithm>
#include <cmath>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }
// Smaller entries of a message or trace add nothing worth a term.
constexpr double negligible = 1e-12;
// The deviation below which a state's activity counts as constant: before
// any statistics exist every deviation is measured against this.
constexpr double smallestDeviation = 1e-9;
// row = max(0, row + c * trace), elementwise: the inner loop of F's
// learning and most of a training step's time.
FGC_HNN_VECTOR_CLONES void addClamped(double* row, double c, const double* trace, int n) {
#pragma omp simd
    for (int k = 0; k < n; ++k) row[k] = std::max(0.0, row[k] + c * trace[k]);
}
}  // namespace

namespace {
// z_i = (x_i - mean_i) / max(sigma_i, smallestDeviation): elementwise, so
// the clones compute the same bits.
FGC_HNN_VECTOR_CLONES void deviations(const double* x, const double* mean, const double* variance, double* z,
                                      int n) {
#pragma omp simd
    for (int i = 0; i < n; ++i) z[i] = (x[i] - mean[i]) / std::max(std::sqrt(variance[i]), smallestDeviation);
}
}  // namespace

int ClusterRule::Statistics::winner(const std::vector<double>& x, PortableRandom& random) const {
    thread_local std::vector<double> z;
    z.resize(x.size());
    deviations(x.data(), mean.data(), variance.data(), z.data(), static_cast<int>(x.size()));
    double best = -HUGE_VAL;
    int winner = 0, ties = 0;
    for (std::size_t i = 0; i < z.size(); ++i) {
        if (z[i] > best) {
            best = z[i];
            winner = static_cast<int>(i);
            ties = 1;
        } else if (z[i] == best && random.below(++ties) == 0) {
            winner = static_cast<int>(i);  // reservoir choice among equal scores
        }
    }
    return winner;
}

void ClusterRule::Statistics::update(const std::vector<double>& x, double rate) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        mean[i] = (1 - rate) * mean[i] + rate * x[i];
        const double deviation = mean[i] - x[i];
        variance[i] = (1 - rate) * variance[i] + rate * deviation * deviation;
    }
}

ClusterRule::ClusterRule(int inputs, int outputs)
    : in_{std::vector<double>(sz(inputs), 0.0), std::vector<double>(sz(inputs), 0.0)},
      out_{std::vector<double>(sz(outputs), 0.0), std::vector<double>(sz(outputs), 0.0)},
      trace_(sz(inputs), 0.0) {}

void ClusterRule::learn(HnnMap& map, const std::vector<double>& in, const std::vector<double>& out,
                        const Rates& rates, PortableRandom& random) {
    lastOut_ = out_.winner(out, random);
    lastIn_ = in_.winner(in, random);
    out_.update(out, rates.statistics);
    in_.update(in, rates.statistics);

    for (double& x : trace_) x *= rates.decay;
    trace_[sz(lastIn_)] += rates.increment;

    const int rows = map.outputs;
    for (int j = 0; j < map.inputs; ++j) {
        const double x = trace_[sz(j)];
        if (x <= negligible * rates.increment) continue;  // the column is unchanged
        double* column = map.column(j);
        column[lastOut_] += x;
        double sum = 0;
        for (int i = 0; i < rows; ++i) sum += column[i];
        const double scale = 1.0 / sum;
        for (int i = 0; i < rows; ++i) column[i] *= scale;
    }
}

InstructorRule::InstructorRule(int level, int states, int statesAbove)
    : n_(states),
      above_(statesAbove),
      tau_(1 << level),
      tauAbove_(1 << (level + 1)),
      pHistory_(sz(2 * tau_)),
      dHistory_(sz(tau_ + 1)),
      sHistory_(sz(tauAbove_ + 1)),
      trace_(sz(states) * sz(states), 0.0) {}

void InstructorRule::learn(std::vector<double>& f, const std::vector<double>& p, const std::vector<double>& d,
                           const std::vector<double>& sAbove, double rate, double relativeCutoff) {
    const long t = steps_++;
    auto slot = [t](const std::vector<std::vector<double>>& ring, long back) {
        return sz(static_cast<int>((t - back) % static_cast<long>(ring.size())));
    };
    pHistory_[slot(pHistory_, 0)] = p;
    dHistory_[slot(dHistory_, 0)] = d;
    sHistory_[slot(sHistory_, 0)] = sAbove;
    // Eq. 4.13 reaches back 2 tau - 1 steps for P, eq. 4.14 tau(h+1) for S.
    if (t < std::max<long>(2L * tau_ - 1, tauAbove_)) return;

    // trace_ik = sum_{u = t - tau}^{t} p_i(u - tau + 1) d_k(u)    (eq. 4.13)
    std::fill(trace_.begin(), trace_.end(), 0.0);
    activeRows_.clear();
    std::vector<char> active(sz(n_), 0);
    for (long back = 0; back <= tau_; ++back) {
        const std::vector<double>& pu = pHistory_[slot(pHistory_, back + tau_ - 1)];
        const std::vector<double>& du = dHistory_[slot(dHistory_, back)];
        significantEntries(pu, significant_, relativeCutoff);
        for (const int i : significant_) {
            active[sz(i)] = 1;
            double* row = trace_.data() + sz(i) * sz(n_);
            const double pi = pu[sz(i)];
            for (int k = 0; k < n_; ++k) row[k] += pi * du[sz(k)];
        }
    }
    for (int i = 0; i < n_; ++i)
        if (active[sz(i)]) activeRows_.push_back(i);

    // f_ijk += eta * Delta S_j * trace_ik    (eq. 4.14)
    const std::vector<double>& sNow = sHistory_[slot(sHistory_, 0)];
    const std::vector<double>& sThen = sHistory_[slot(sHistory_, tauAbove_)];
    const bool everyRow = static_cast<int>(activeRows_.size()) == n_;
    // Changes below relativeCutoff of the largest add nothing
    // worth a pass over a slice (the same cut as the messages').
    double largestChange = 0;
    for (int j = 0; j < above_; ++j) largestChange = std::max(largestChange, std::abs(sNow[sz(j)] - sThen[sz(j)]));
    const double cutoff = std::max(negligible, relativeCutoff * largestChange);
    for (int j = 0; j < above_; ++j) {
        const double difference = sNow[sz(j)] - sThen[sz(j)];
        if (std::abs(difference) <= cutoff) continue;
        const double change = rate * difference;
        double* slice = f.data() + sz(j) * sz(n_) * sz(n_);
        if (everyRow) {  // one contiguous loop over the slice
            addClamped(slice, change, trace_.data(), n_ * n_);
            continue;
        }
        for (const int i : activeRows_)
            addClamped(slice + sz(i) * sz(n_), change, trace_.data() + sz(i) * sz(n_), n_);
    }
}

void ActionInstructorRule::learn(std::vector<double>& g, int states, int actions, const std::vector<double>& p,
                                 const std::vector<double>& s, int executedAction, double rate) const {
    // The winning states, as for V and W: the pair the step was taken
    // between. Soft codes would smear the step over neighbouring pairs.
    const int i = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    const int j = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
    // row += eta (e_a - row): shrink the row, then add eta at the action.
    double* row = g.data() + (sz(j) * sz(states) + sz(i)) * sz(actions);
    for (int k = 0; k < actions; ++k) row[k] *= 1.0 - rate;
    row[executedAction] += rate;
}
