#include "control/hnn/PathPenalty.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }
constexpr double infinity = std::numeric_limits<double>::infinity();
// Transition probabilities below this count as impossible when deciding who
// arrives: a walk that needs a 1e-12 chance to escape is not a path, and
// keeping such states would leave eq. 4.15's system too ill-conditioned for
// its solution to mean anything (negative lengths instead of 1e12).
constexpr double impossible = 1e-12;

// Marks every position from which one of the `seeds` can be reached along
// edges with positive probability (breadth-first on the reversed support).
std::vector<char> reachingAny(const std::vector<double>& transition, int n, const std::vector<char>& seeds) {
    std::vector<char> marked = seeds;
    std::vector<int> queue;
    for (int i = 0; i < n; ++i)
        if (marked[sz(i)]) queue.push_back(i);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int to = queue[head];
        for (int from = 0; from < n; ++from)
            if (!marked[sz(from)] && transition[sz(from) * sz(n) + sz(to)] > impossible) {
                marked[sz(from)] = 1;
                queue.push_back(from);
            }
    }
    return marked;
}
}  // namespace

const std::vector<DistanceGroup>& distanceGroups() {
    static const std::vector<DistanceGroup> groups = {{1, 1, "1"},     {2, 2, "2"},       {3, 4, "3-4"},
                                                      {5, 8, "5-8"},   {9, 12, "9-12"},   {13, 16, "13-16"},
                                                      {17, std::numeric_limits<int>::max(), "17+"}};
    return groups;
}

int distanceGroupOf(int distance) {
    const std::vector<DistanceGroup>& groups = distanceGroups();
    for (std::size_t g = 0; g < groups.size(); ++g)
        if (distance >= groups[g].shortest && distance <= groups[g].longest) return static_cast<int>(g);
    return -1;
}

std::vector<double> evaluationPolicy(const HnnNetwork& network) {
    std::vector<double> policy;
    network.actionMessagesForAllPairs(policy);
    const std::size_t k = sz(network.shape().actions);
    for (std::size_t row = 0; row < policy.size(); row += k) {
        double sum = 0;
        for (std::size_t a = 0; a < k; ++a) sum += policy[row + a] * policy[row + a];
        for (std::size_t a = 0; a < k; ++a)
            policy[row + a] = sum > 0 ? policy[row + a] * policy[row + a] / sum : 1.0 / static_cast<double>(k);
    }
    return policy;
}

PathPenalties evaluatePathPenalties(const NavigationGraph& world, const std::vector<double>& policy, double noise,
                                    const std::vector<int>& shortestDistances) {
    const int n = world.positions;
    const int k = world.actions;
    PathPenalties result;
    result.positions = n;
    result.penalty.assign(sz(n) * sz(n), 0.0);

    std::vector<double> transition(sz(n) * sz(n));
    for (int destination = 0; destination < n; ++destination) {
        // Gamma for this destination; the destination's own row stays 0.
        std::fill(transition.begin(), transition.end(), 0.0);
        for (int from = 0; from < n; ++from) {
            if (from == destination) continue;
            const double* pi = policy.data() + (sz(destination) * sz(n) + sz(from)) * sz(k);
            for (int a = 0; a < k; ++a) {
                const double p = (1 - noise) * pi[a] + noise / k;
                transition[sz(from) * sz(n) + sz(world.nextOf(from, a))] += p;
            }
        }
        std::vector<char> seed(sz(n), 0);
        seed[sz(destination)] = 1;
        const std::vector<char> reaches = reachingAny(transition, n, seed);
        std::vector<char> stuck(sz(n), 0);
        for (int i = 0; i < n; ++i) stuck[sz(i)] = reaches[sz(i)] ? 0 : 1;
        const std::vector<char> infinite = reachingAny(transition, n, stuck);

        std::vector<int> index(sz(n), -1), solved;
        for (int i = 0; i < n; ++i)
            if (i != destination && !infinite[sz(i)]) {
                index[sz(i)] = static_cast<int>(solved.size());
                solved.push_back(i);
            }
        const int m = static_cast<int>(solved.size());
        Eigen::MatrixXd system = Eigen::MatrixXd::Identity(m, m);
        for (int r = 0; r < m; ++r)
            for (int c = 0; c < m; ++c)
                system(r, c) -= transition[sz(solved[sz(r)]) * sz(n) + sz(solved[sz(c)])];
        const Eigen::VectorXd lengths =
            m > 0 ? Eigen::VectorXd(system.partialPivLu().solve(Eigen::VectorXd::Ones(m))) : Eigen::VectorXd();

        for (int from = 0; from < n; ++from) {
            if (from == destination) continue;
            const int d = shortestDistances[sz(from) * sz(n) + sz(destination)];
            double& penalty = result.penalty[sz(from) * sz(n) + sz(destination)];
            // A length below one step or not finite means the solve lost
            // its precision: that position does not arrive either.
            const double length = index[sz(from)] < 0 ? infinity : lengths(index[sz(from)]);
            if (!(d > 0) || !(length >= 1 - 1e-9) || !std::isfinite(length)) {
                penalty = infinity;
                result.allReached = false;
            } else {
                penalty = length / d;
            }
        }
    }

    const std::vector<DistanceGroup>& groups = distanceGroups();
    std::vector<double> sum(groups.size(), 0.0);
    std::vector<long> count(groups.size(), 0);
    double total = 0;
    long pairs = 0;
    for (int from = 0; from < n; ++from)
        for (int to = 0; to < n; ++to) {
            if (from == to) continue;
            const double p = result.penalty[sz(from) * sz(n) + sz(to)];
            total += p;
            ++pairs;
            const int g = distanceGroupOf(shortestDistances[sz(from) * sz(n) + sz(to)]);
            if (g >= 0) {
                sum[sz(g)] += p;
                ++count[sz(g)];
            }
        }
    result.mean = pairs > 0 ? total / static_cast<double>(pairs) : 0.0;
    result.groupMean.resize(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g)
        result.groupMean[g] = count[g] > 0 ? sum[g] / static_cast<double>(count[g]) : std::nan("");
    return result;
}
