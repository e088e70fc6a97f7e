#include "datasources/worlds/NavigationGraph.h"

#include <algorithm>

NavigationGraph::NavigationGraph(int positionCount, int actionCount)
    : positions(positionCount),
      actions(actionCount),
      next(static_cast<std::size_t>(positionCount) * static_cast<std::size_t>(actionCount), 0) {
    for (int i = 0; i < positions; ++i)
        for (int k = 0; k < actions; ++k) setNext(i, k, i);
}

std::vector<int> NavigationGraph::distancesTo(int destination) const {
    // Reverse adjacency in one flat array (counting sort by target).
    const std::size_t n = static_cast<std::size_t>(positions);
    std::vector<int> start(n + 1, 0);
    for (const int to : next) ++start[static_cast<std::size_t>(to) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<int> from(next.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < positions; ++i)
        for (int k = 0; k < actions; ++k) from[static_cast<std::size_t>(fill[static_cast<std::size_t>(nextOf(i, k))]++)] = i;

    std::vector<int> distance(n, -1);
    std::vector<int> queue;
    queue.reserve(n);
    distance[static_cast<std::size_t>(destination)] = 0;
    queue.push_back(destination);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int at = queue[head];
        for (int e = start[static_cast<std::size_t>(at)]; e < start[static_cast<std::size_t>(at) + 1]; ++e) {
            const int p = from[static_cast<std::size_t>(e)];
            if (distance[static_cast<std::size_t>(p)] < 0) {
                distance[static_cast<std::size_t>(p)] = distance[static_cast<std::size_t>(at)] + 1;
                queue.push_back(p);
            }
        }
    }
    return distance;
}

std::vector<int> NavigationGraph::allDistances() const {
    const std::size_t n = static_cast<std::size_t>(positions);
    std::vector<int> all(n * n, -1);
    for (int to = 0; to < positions; ++to) {
        const std::vector<int> d = distancesTo(to);
        for (std::size_t from = 0; from < n; ++from) all[from * n + static_cast<std::size_t>(to)] = d[from];
    }
    return all;
}

bool NavigationGraph::isStronglyConnected() const { return positions > 0 && connectivityProblem().empty(); }

std::string NavigationGraph::connectivityProblem() const {
    if (positions < 1) return "a world needs at least one position";
    // Every position reaches 0 and 0 reaches every position: two searches
    // instead of the diameter's N.
    const std::vector<int> toZero = distancesTo(0);
    for (int p = 0; p < positions; ++p)
        if (toZero[static_cast<std::size_t>(p)] < 0)
            return "position " + std::to_string(p) + " cannot reach position 0";
    std::vector<char> reached(static_cast<std::size_t>(positions), 0);
    std::vector<int> queue{0};
    reached[0] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head)
        for (int k = 0; k < actions; ++k) {
            const int to = nextOf(queue[head], k);
            if (!reached[static_cast<std::size_t>(to)]) {
                reached[static_cast<std::size_t>(to)] = 1;
                queue.push_back(to);
            }
        }
    for (int p = 0; p < positions; ++p)
        if (!reached[static_cast<std::size_t>(p)]) return "position 0 cannot reach position " + std::to_string(p);
    return {};
}

int NavigationGraph::diameter() const {
    int largest = 0;
    for (int to = 0; to < positions; ++to) {
        const std::vector<int> d = distancesTo(to);
        for (const int x : d) {
            if (x < 0) return -1;
            largest = std::max(largest, x);
        }
    }
    return largest;
}

int NavigationGraph::selfEdgeCount() const {
    int count = 0;
    for (int i = 0; i < positions; ++i)
        for (int k = 0; k < actions; ++k) count += nextOf(i, k) == i ? 1 : 0;
    return count;
}

std::string NavigationGraph::problem() const {
    if (positions < 1) return "a world needs at least one position, not " + std::to_string(positions);
    if (actions < 1) return "a world needs at least one action per position, not " + std::to_string(actions);
    if (next.size() != static_cast<std::size_t>(positions) * static_cast<std::size_t>(actions))
        return "the transition table holds " + std::to_string(next.size()) + " entries, not " +
               std::to_string(positions) + " positions x " + std::to_string(actions) + " actions";
    for (int i = 0; i < positions; ++i)
        for (int k = 0; k < actions; ++k) {
            const int to = nextOf(i, k);
            if (to < 0 || to >= positions)
                return "position " + std::to_string(i) + ", action " + std::to_string(k) + " leads to " +
                       std::to_string(to) + ", outside [0, " + std::to_string(positions) + ")";
        }
    return {};
}
