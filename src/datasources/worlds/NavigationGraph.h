#pragma once

#include <cstdint>
#include <string>
#include <vector>

// The plain form of a navigation world (§4.3.1): N positions, K actions per
// position; action k at position i leads to next(i, k). A self-edge
// (next(i, k) == i) leaves the agent where it is: in a maze, a wall. The
// serializable worlds (GraphWorld, MazeWorld) own one of these; the HNN's
// exploration, training and evaluation work on it.
struct NavigationGraph {
    int positions = 0;
    int actions = 0;
    std::vector<int> next;  // positions * actions, row-major by position

    NavigationGraph() = default;
    NavigationGraph(int positionCount, int actionCount);

    int nextOf(int position, int action) const {
        return next[static_cast<std::size_t>(position) * static_cast<std::size_t>(actions) +
                    static_cast<std::size_t>(action)];
    }
    void setNext(int position, int action, int to) {
        next[static_cast<std::size_t>(position) * static_cast<std::size_t>(actions) +
             static_cast<std::size_t>(action)] = to;
    }

    // Shortest number of actions from every position to `destination`
    // (breadth-first over the reversed edges); -1 where it is unreachable.
    std::vector<int> distancesTo(int destination) const;
    // All pairs: row i = distancesTo(i)... transposed: result[from * N + to].
    std::vector<int> allDistances() const;
    // Every position reaches every other one.
    bool isStronglyConnected() const;
    // An empty string when the graph is strongly connected, else a witness:
    // "position 7 cannot reach position 0" (or the other way round).
    // Expects a well-formed table (problem() empty).
    std::string connectivityProblem() const;
    // The largest shortest distance (-1 when not strongly connected).
    int diameter() const;
    // Actions k with next(i, k) == i, over all positions and actions.
    int selfEdgeCount() const;

    // An empty string when the table is well formed (sizes agree, every
    // entry names a position), else the first problem, e.g.
    // "position 3, action 2 leads to 40, outside [0, 36)".
    std::string problem() const;
};
