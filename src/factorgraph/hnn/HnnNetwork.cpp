#include "factorgraph/hnn/HnnNetwork.h"

#include "factorgraph/hnn/HnnVectorCode.h"
#include "framework/FWError.h"

#include <algorithm>
#include <numeric>

namespace {
// Entries of a message below this do not contribute a term: keeps the
// contractions proportional to the number of active states.
constexpr double negligible = 1e-12;

std::size_t sz(int n) { return static_cast<std::size_t>(n); }

// out += weight * x / sum(x); false (and nothing added) when x sums to 0.
bool normalisedInto(const std::vector<double>& x, double weight, std::vector<double>& out) {
    const double sum = std::accumulate(x.begin(), x.end(), 0.0);
    if (!(sum > 0)) return false;
    const double f = weight / sum;
    for (std::size_t i = 0; i < x.size(); ++i) out[i] += f * x[i];
    return true;
}

}  // namespace

FGC_HNN_VECTOR_CLONES double significantEntries(const std::vector<double>& x, std::vector<int>& indices,
                                                double relativeCutoff) {
    indices.clear();
    double largest = 0;  // a maximum does not depend on the order: the same on every clone
    const double* v = x.data();
    const std::size_t n = x.size();
#pragma omp simd reduction(max : largest)
    for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, v[i]);
    const double cutoff = std::max(negligible, relativeCutoff * largest);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] > cutoff) indices.push_back(static_cast<int>(i));
    return largest;
}

namespace {
// out[k] += w * row[k], k < n.
inline void axpy(double w, const double* row, double* out, int n) {
#pragma omp simd
    for (int k = 0; k < n; ++k) out[k] += w * row[k];
}

// out_k = sum_{j,i} s_j p_i t[(j * rows + i) * columns + k] over the
// significant entries of s and p and the pairs of them that weigh more than
// relativeCutoff of the largest: one row of the table per such pair, added
// in the order of j, then i (the same order on every CPU).
FGC_HNN_VECTOR_CLONES void contract(const std::vector<double>& table, int rows, int columns,
                                    const std::vector<double>& s, const std::vector<double>& p,
                                    std::vector<double>& out, double relativeCutoff) {
    thread_local std::vector<int> activeS, activeP;
    const double largestS = significantEntries(s, activeS, relativeCutoff);
    const double largestP = significantEntries(p, activeP, relativeCutoff);
    out.assign(sz(columns), 0.0);
    // A pair whose weight is below the cutoff of the largest pair's adds no
    // term either: s is a soft code over (nearly) every state above, so the
    // entries' own cut leaves most pairs in.
    const double smallestWeight = relativeCutoff * largestS * largestP;
    for (const int j : activeS) {
        const double* slice = table.data() + sz(j) * sz(rows) * sz(columns);
        for (const int i : activeP) {
            const double w = s[sz(j)] * p[sz(i)];
            if (w > smallestWeight) axpy(w, slice + sz(i) * sz(columns), out.data(), columns);
        }
    }
}

}  // namespace

double HnnShape::parameterCount() const {
    if (levels.empty()) return 0;
    double count = 2.0 * positions * levels[0] + static_cast<double>(levels[0]) * levels[0] * actions;
    for (std::size_t h = 0; h + 1 < levels.size(); ++h) {
        const double n = levels[h], above = levels[h + 1];
        count += 2.0 * n * above + above * n * n;
    }
    return count;
}

std::string HnnShape::problem() const {
    if (positions < 1) return "the world has no positions";
    if (actions < 1) return "the world has no actions";
    if (levels.empty()) return "the network needs at least one level";
    for (std::size_t h = 0; h < levels.size(); ++h)
        if (levels[h] < 1 || levels[h] > 4096)
            return "level " + std::to_string(h) + " must have between 1 and 4096 states, not " +
                   std::to_string(levels[h]);
    if (parameterCount() > maximumParameters)
        return "a network of these levels for " + std::to_string(positions) + " positions would hold " +
               std::to_string(static_cast<long long>(parameterCount())) + " numbers, more than the " +
               std::to_string(static_cast<long long>(maximumParameters)) + " allowed";
    return {};
}

HnnMap::HnnMap(int inputCount, int outputCount)
    : inputs(inputCount), outputs(outputCount), weights(sz(inputCount) * sz(outputCount), 1.0 / outputCount) {}

FGC_HNN_VECTOR_CLONES void HnnMap::apply(const std::vector<double>& in, std::vector<double>& out,
                                         double relativeCutoff) const {
    out.assign(sz(outputs), 0.0);
    thread_local std::vector<int> active;
    significantEntries(in, active, relativeCutoff);
    for (const int j : active) axpy(in[sz(j)], column(j), out.data(), outputs);
}

HnnNetwork::HnnNetwork(HnnShape shape) : shape_(std::move(shape)) {
    if (const std::string problem = shape_.problem(); !problem.empty()) throw FWError(problem);
    const int levels = levelCount();
    positionMaps_.emplace_back(shape_.positions, states(0));
    destinationMaps_.emplace_back(shape_.positions, states(0));
    for (int h = 0; h + 1 < levels; ++h) {
        positionMaps_.emplace_back(states(h), states(h + 1));
        destinationMaps_.emplace_back(states(h), states(h + 1));
        instructors_.emplace_back(sz(states(h + 1)) * sz(states(h)) * sz(states(h)), 0.0);
    }
    actionInstructor_.assign(sz(states(0)) * sz(states(0)) * sz(shape_.actions), 0.0);
}

void HnnNetwork::setRelativeCutoff(double cutoff) {
    if (!(cutoff >= 0 && cutoff < 1))
        throw FWError("the relative cutoff of an HNN's messages must be in [0, 1), not " + std::to_string(cutoff));
    relativeCutoff_ = cutoff;
}

void HnnNetwork::sendDown(int level, const std::vector<double>& p, const std::vector<double>& sAbove,
                          std::vector<double>& g) const {
    contract(instructors_[sz(level)], states(level), states(level), sAbove, p, g, relativeCutoff_);
}

void HnnNetwork::combine(const std::vector<double>& d, const std::vector<double>& g, std::vector<double>& s) const {
    s.assign(d.size(), 0.0);
    normalisedInto(d, alpha_, s);
    // An instructor that knows nothing yet (all zero) proposes every subgoal
    // alike, as a belief propagation message must be non-zero somewhere.
    if (!normalisedInto(g, 1.0 - alpha_, s))
        for (double& x : s) x += (1.0 - alpha_) / static_cast<double>(s.size());
}

void HnnNetwork::sendAction(const std::vector<double>& p0, const std::vector<double>& s0,
                            std::vector<double>& a) const {
    contract(actionInstructor_, states(0), shape_.actions, s0, p0, a, relativeCutoff_);
}

void HnnNetwork::propagate(int position, int destination, Messages& m, bool withAction) const {
    const int levels = levelCount();
    m.p.resize(sz(levels));
    m.d.resize(sz(levels));
    m.s.resize(sz(levels));
    m.g.resize(sz(std::max(0, levels - 1)));
    const HnnMap& v = positionMaps_[0];
    const HnnMap& w = destinationMaps_[0];
    m.p[0].assign(v.column(position), v.column(position) + v.outputs);
    m.d[0].assign(w.column(destination), w.column(destination) + w.outputs);
    for (int h = 0; h + 1 < levels; ++h) {
        positionMap(h).apply(m.p[sz(h)], m.p[sz(h + 1)], relativeCutoff_);
        destinationMap(h).apply(m.d[sz(h)], m.d[sz(h + 1)], relativeCutoff_);
    }
    // The top level has no instructor above it: its subgoal is the destination.
    m.s[sz(levels - 1)].assign(m.d[sz(levels - 1)].size(), 0.0);
    normalisedInto(m.d[sz(levels - 1)], 1.0, m.s[sz(levels - 1)]);
    for (int h = levels - 2; h >= 0; --h) {
        sendDown(h, m.p[sz(h)], m.s[sz(h + 1)], m.g[sz(h)]);
        combine(m.d[sz(h)], m.g[sz(h)], m.s[sz(h)]);
    }
    if (withAction) sendAction(m.p[0], m.s[0], m.a);
}

void HnnNetwork::actionMessagesForAllPairs(std::vector<double>& out) const {
    const int levels = levelCount();
    const int positions = shape_.positions;
    const int actions = shape_.actions;
    out.assign(sz(positions) * sz(positions) * sz(actions), 0.0);

    // Codes of every position and destination at every level.
    std::vector<std::vector<std::vector<double>>> pCode(sz(levels)), dCode(sz(levels));
    for (int x = 0; x < positions; ++x) {
        pCode[0].emplace_back(positionMaps_[0].column(x), positionMaps_[0].column(x) + states(0));
        dCode[0].emplace_back(destinationMaps_[0].column(x), destinationMaps_[0].column(x) + states(0));
    }
    for (int h = 0; h + 1 < levels; ++h) {
        pCode[sz(h + 1)].resize(sz(positions));
        dCode[sz(h + 1)].resize(sz(positions));
        for (int x = 0; x < positions; ++x) {
            positionMap(h).apply(pCode[sz(h)][sz(x)], pCode[sz(h + 1)][sz(x)], relativeCutoff_);
            destinationMap(h).apply(dCode[sz(h)][sz(x)], dCode[sz(h + 1)][sz(x)], relativeCutoff_);
        }
    }
    std::vector<int> active;
    // Per position, the instructors contracted with its code (independent of
    // the destination): q(h)[x][j][k] = sum_i p_i(x) f_ijk, and the same for G.
    std::vector<std::vector<double>> contracted(sz(std::max(0, levels - 1)));
    for (int h = 0; h + 1 < levels; ++h) {
        const int n = states(h);
        const int above = states(h + 1);
        std::vector<double>& q = contracted[sz(h)];
        q.assign(sz(positions) * sz(above) * sz(n), 0.0);
        for (int x = 0; x < positions; ++x) {
            significantEntries(pCode[sz(h)][sz(x)], active, relativeCutoff_);
            for (int j = 0; j < above; ++j) {
                double* row = q.data() + (sz(x) * sz(above) + sz(j)) * sz(n);
                const double* slice = instructors_[sz(h)].data() + sz(j) * sz(n) * sz(n);
                for (const int i : active) axpy(pCode[sz(h)][sz(x)][sz(i)], slice + sz(i) * sz(n), row, n);
            }
        }
    }
    const int n0 = states(0);
    std::vector<double> actionContracted(sz(positions) * sz(n0) * sz(actions), 0.0);
    for (int x = 0; x < positions; ++x) {
        significantEntries(pCode[0][sz(x)], active, relativeCutoff_);
        for (int j = 0; j < n0; ++j) {
            double* row = actionContracted.data() + (sz(x) * sz(n0) + sz(j)) * sz(actions);
            const double* slice = actionInstructor_.data() + sz(j) * sz(n0) * sz(actions);
            for (const int i : active) axpy(pCode[0][sz(x)][sz(i)], slice + sz(i) * sz(actions), row, actions);
        }
    }

    std::vector<std::vector<double>> s(sz(levels)), g(sz(levels));
    for (int destination = 0; destination < positions; ++destination) {
        std::vector<double> top(sz(states(levels - 1)), 0.0);
        normalisedInto(dCode[sz(levels - 1)][sz(destination)], 1.0, top);
        for (int x = 0; x < positions; ++x) {
            s[sz(levels - 1)] = top;
            for (int h = levels - 2; h >= 0; --h) {
                const int n = states(h);
                const int above = states(h + 1);
                g[sz(h)].assign(sz(n), 0.0);
                const double* q = contracted[sz(h)].data() + sz(x) * sz(above) * sz(n);
                significantEntries(s[sz(h + 1)], active, relativeCutoff_);
                for (const int j : active) axpy(s[sz(h + 1)][sz(j)], q + sz(j) * sz(n), g[sz(h)].data(), n);
                combine(dCode[sz(h)][sz(destination)], g[sz(h)], s[sz(h)]);
            }
            double* a = out.data() + (sz(destination) * sz(positions) + sz(x)) * sz(actions);
            const double* r = actionContracted.data() + sz(x) * sz(n0) * sz(actions);
            significantEntries(s[0], active, relativeCutoff_);
            for (const int j : active) axpy(s[0][sz(j)], r + sz(j) * sz(actions), a, actions);
        }
    }
}
