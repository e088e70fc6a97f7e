#include "datasources/worlds/WorldGenerators.h"

#include "framework/FWError.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <sstream>

// ------------------------------------------------------------ random numbers

std::uint64_t randomBelow(RandomEngine& random, std::uint64_t n) {
    // Values below 2^64 mod n would make the low residues more likely.
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
        const std::uint64_t x = random();
        if (x >= threshold) return x % n;
    }
}

double randomUnit(RandomEngine& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

// ------------------------------------------------------------- random graphs

namespace {

std::string number(double value) {
    std::ostringstream s;
    s.precision(10);
    s << value;
    return s.str();
}

long long edgeCount(const RandomGraphSpec& spec) {
    return (static_cast<long long>(spec.positions) * spec.actions - selfEdgeSlots(spec)) / 2;
}

// The most positions a graph of largest degree k and the given diameter can
// have (the Moore bound), capped at `cap`.
long long mooreBound(int k, int diameter, long long cap) {
    long long total = 1, layer = k;
    for (int d = 1; d <= diameter && total <= cap; ++d) {
        total += layer;
        layer = std::min(cap + 1, layer * std::max(0, k - 1));
    }
    return std::min(total, cap + 1);
}

// The search state: an undirected multigraph with loops, given as its edge
// list, and the owners of the self-edge slots. A loop or a second edge
// between the same pair is a defect; the search removes them first.
class GraphSearch {
public:
    struct Cost {
        int defects = 0;
        int shape = 0;  // |diameter - target|; positions + components when disconnected
    };

    GraphSearch(const RandomGraphSpec& spec, int selfSlots, RandomEngine& random)
        : n_(spec.positions), target_(spec.diameter), random_(random),
          multiplicity_(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), 0) {
        // Configuration model: a random choice of self slots among all
        // slots, the remaining edge ends paired at random.
        const int k = spec.actions;
        std::vector<int> slots(static_cast<std::size_t>(n_) * static_cast<std::size_t>(k));
        for (std::size_t s = 0; s < slots.size(); ++s) slots[s] = static_cast<int>(s) / k;
        randomShuffle(slots, random_);
        const auto self = static_cast<std::size_t>(selfSlots);
        selfOwner_.assign(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(self));
        for (std::size_t s = self; s + 1 < slots.size(); s += 2) {
            edges_.push_back({slots[s], slots[s + 1]});
            add(slots[s], slots[s + 1]);
        }
        cost_.defects = defects_;
        cost_.shape = shape(INT_MAX);
    }

    bool done() const { return cost_.defects == 0 && cost_.shape == 0; }

    // Proposes one random move and keeps it if the cost does not grow;
    // `keepTarget` accepts only moves that stay at the target.
    bool step(bool keepTarget) {
        const auto e = static_cast<std::uint64_t>(edges_.size());
        const auto s = static_cast<std::uint64_t>(selfOwner_.size());
        if (e == 0) return false;
        const bool trade = s > 0 && (e < 2 || (random_() & 1) == 0);
        if (!trade && e < 2) return false;
        Undo undo;
        if (trade) {
            // Edge a–b becomes a–c: b gets a self slot, c gives one up.
            undo.edge = static_cast<std::size_t>(randomBelow(random_, e));
            undo.slot = static_cast<std::size_t>(randomBelow(random_, s));
            undo.old = edges_[undo.edge];
            auto [a, b] = undo.old;
            if (random_() & 1) std::swap(a, b);
            const int c = selfOwner_[undo.slot];
            if (c == b) return false;
            replace(undo.edge, {a, c});
            selfOwner_[undo.slot] = b;
            undo.oldOwner = c;
        } else {
            // Double-edge swap: a–b, c–d become a–c, b–d (degrees stay).
            undo.edge = static_cast<std::size_t>(randomBelow(random_, e));
            std::size_t other = static_cast<std::size_t>(randomBelow(random_, e - 1));
            if (other >= undo.edge) ++other;
            undo.otherEdge = other;
            undo.old = edges_[undo.edge];
            undo.otherOld = edges_[other];
            auto [a, b] = undo.old;
            auto [c, d] = undo.otherOld;
            if (random_() & 1) std::swap(c, d);
            replace(undo.edge, {a, c});
            replace(other, {b, d});
        }
        Cost next;
        next.defects = defects_;
        bool accept = false;
        if (keepTarget) {
            accept = next.defects == 0 && (next.shape = shape(0)) == 0;
        } else if (next.defects < cost_.defects) {
            next.shape = shape(INT_MAX);
            accept = true;
        } else if (next.defects == cost_.defects) {
            next.shape = shape(cost_.shape);
            accept = next.shape <= cost_.shape;
        }
        if (accept) {
            cost_ = next;
            return true;
        }
        if (trade) {
            selfOwner_[undo.slot] = undo.oldOwner;
            replace(undo.edge, undo.old);
        } else {
            replace(undo.otherEdge, undo.otherOld);
            replace(undo.edge, undo.old);
        }
        return false;
    }

    // The finished graph: each position's slots (its edge ends and self
    // slots) in random order become its actions.
    NavigationGraph graph(int actions) {
        std::vector<std::vector<int>> slots(static_cast<std::size_t>(n_));
        for (const auto& [a, b] : edges_) {
            slots[static_cast<std::size_t>(a)].push_back(b);
            slots[static_cast<std::size_t>(b)].push_back(a);
        }
        for (const int owner : selfOwner_) slots[static_cast<std::size_t>(owner)].push_back(owner);
        NavigationGraph g(n_, actions);
        for (int i = 0; i < n_; ++i) {
            std::vector<int>& own = slots[static_cast<std::size_t>(i)];
            randomShuffle(own, random_);
            for (int k = 0; k < actions; ++k) g.setNext(i, k, own[static_cast<std::size_t>(k)]);
        }
        return g;
    }

private:
    using Edge = std::array<int, 2>;
    struct Undo {
        std::size_t edge = 0, otherEdge = 0, slot = 0;
        Edge old{}, otherOld{};
        int oldOwner = 0;
    };

    int& count(int a, int b) {
        return multiplicity_[static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b)];
    }
    void add(int a, int b) {
        if (a == b || count(a, b) > 0) ++defects_;
        ++count(a, b);
        if (a != b) ++count(b, a);
    }
    void remove(int a, int b) {
        --count(a, b);
        if (a != b) --count(b, a);
        if (a == b || count(a, b) > 0) --defects_;
    }
    void replace(std::size_t index, Edge with) {
        remove(edges_[index][0], edges_[index][1]);
        edges_[index] = with;
        add(with[0], with[1]);
    }

    // The shape cost of the current edges, or bound + 1 as soon as it is
    // certain to exceed `bound` (so a rejected move stops early).
    int shape(int bound) {
        buildAdjacency();
        const int reached = breadthFirst(0);
        if (reached < n_) {
            if (bound < n_) return bound + 1;
            return n_ + components();
        }
        if (target_ == 0) return 0;
        const int limit = bound >= n_ ? n_ : target_ + bound;
        const int diameter = diameterUpTo(limit);
        return diameter > limit ? bound + 1 : std::abs(diameter - target_);
    }

    // The diameter of the (connected) graph if it is at most `limit`, else
    // limit + 1. All positions at once, bit-parallel: after t rounds,
    // reach[v] holds the positions within distance t of v.
    int diameterUpTo(int limit) {
        const auto n = static_cast<std::size_t>(n_);
        const std::size_t words = (n + 63) / 64;
        reach_.assign(n * words, 0);
        for (std::size_t v = 0; v < n; ++v) reach_[v * words + v / 64] |= std::uint64_t{1} << (v % 64);
        full_.assign(words, ~std::uint64_t{0});
        if (n_ % 64 != 0) full_.back() = (std::uint64_t{1} << (n_ % 64)) - 1;
        int complete = n_ == 1 ? 1 : 0;
        for (int t = 0; complete < n_; ++t) {
            if (t >= limit) return limit + 1;
            grown_ = reach_;
            complete = 0;
            for (std::size_t v = 0; v < n; ++v) {
                std::uint64_t* into = &grown_[v * words];
                for (int i = start_[v]; i < start_[v + 1]; ++i) {
                    const auto u = static_cast<std::size_t>(adjacent_[static_cast<std::size_t>(i)]);
                    const std::uint64_t* from = &reach_[u * words];
                    for (std::size_t w = 0; w < words; ++w) into[w] |= from[w];
                }
                bool all = true;
                for (std::size_t w = 0; w < words && all; ++w) all = into[w] == full_[w];
                complete += all ? 1 : 0;
            }
            reach_.swap(grown_);
            if (complete == n_) return t + 1;
        }
        return 0;
    }

    void buildAdjacency() {
        start_.assign(static_cast<std::size_t>(n_) + 1, 0);
        for (const auto& [a, b] : edges_)
            if (a != b) {
                ++start_[static_cast<std::size_t>(a) + 1];
                ++start_[static_cast<std::size_t>(b) + 1];
            }
        for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) start_[i + 1] += start_[i];
        adjacent_.resize(static_cast<std::size_t>(start_.back()));
        fill_.assign(start_.begin(), start_.end() - 1);
        for (const auto& [a, b] : edges_)
            if (a != b) {
                adjacent_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(a)]++)] = b;
                adjacent_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(b)]++)] = a;
            }
    }

    // The number of positions reached from `source` (they are in queue_).
    int breadthFirst(int source) {
        distance_.assign(static_cast<std::size_t>(n_), -1);
        queue_.clear();
        distance_[static_cast<std::size_t>(source)] = 0;
        queue_.push_back(source);
        for (std::size_t head = 0; head < queue_.size(); ++head) {
            const int at = queue_[head];
            const int d = distance_[static_cast<std::size_t>(at)];
            for (int i = start_[static_cast<std::size_t>(at)]; i < start_[static_cast<std::size_t>(at) + 1]; ++i) {
                const int to = adjacent_[static_cast<std::size_t>(i)];
                if (distance_[static_cast<std::size_t>(to)] < 0) {
                    distance_[static_cast<std::size_t>(to)] = d + 1;
                    queue_.push_back(to);
                }
            }
        }
        return static_cast<int>(queue_.size());
    }

    int components() {
        std::vector<char> seen(static_cast<std::size_t>(n_), 0);
        int count = 0;
        for (int i = 0; i < n_; ++i) {
            if (seen[static_cast<std::size_t>(i)]) continue;
            ++count;
            breadthFirst(i);
            for (const int p : queue_) seen[static_cast<std::size_t>(p)] = 1;
        }
        return count;
    }

    int n_;
    int target_;
    RandomEngine& random_;
    std::vector<Edge> edges_;
    std::vector<int> selfOwner_;
    std::vector<int> multiplicity_;  // n x n, loops on the diagonal
    int defects_ = 0;
    Cost cost_;
    std::vector<int> start_, fill_, adjacent_, distance_, queue_;
    std::vector<std::uint64_t> reach_, grown_, full_;
};

}  // namespace

int selfEdgeSlots(const RandomGraphSpec& spec) {
    const long long total = static_cast<long long>(spec.positions) * spec.actions;
    if (total <= 0 || !(spec.selfEdgeFraction >= 0)) return 0;
    const double wanted = spec.selfEdgeFraction * static_cast<double>(total);
    // The self count has the parity of the slot count, so that the edge
    // ends pair up.
    long long lower = static_cast<long long>(std::floor(wanted));
    if ((lower - total) % 2 != 0) --lower;
    const long long upper = lower + 2;
    if (lower < 0) return static_cast<int>(std::min(upper, total));
    const bool upperIsNearer = static_cast<double>(upper) - wanted < wanted - static_cast<double>(lower);
    const long long chosen = upperIsNearer ? upper : lower;
    return static_cast<int>(std::min(chosen, total));
}

std::string randomGraphSpecProblem(const RandomGraphSpec& spec) {
    const int n = spec.positions, k = spec.actions, d = spec.diameter;
    if (n < 1 || n > maximumRandomGraphPositions)
        return "positions: must lie in [1, " + std::to_string(maximumRandomGraphPositions) + "], not " +
               std::to_string(n);
    if (k < 1 || k > maximumRandomGraphActions)
        return "actions: must lie in [1, " + std::to_string(maximumRandomGraphActions) + "], not " +
               std::to_string(k);
    if (!(spec.selfEdgeFraction >= 0 && spec.selfEdgeFraction < 1))
        return "selfEdgeFraction: must lie in [0, 1), not " + number(spec.selfEdgeFraction);
    const long long edges = edgeCount(spec);
    const std::string slots = std::to_string(selfEdgeSlots(spec)) + " self-edge slots of " +
                              std::to_string(static_cast<long long>(n) * k) + " leave " + std::to_string(edges) +
                              " edges";
    if (edges < n - 1)
        return "selfEdgeFraction: " + slots + ", too few to connect " + std::to_string(n) + " positions";
    if (edges > static_cast<long long>(n) * (n - 1) / 2)
        return "selfEdgeFraction: " + slots + ", more than a simple graph on " + std::to_string(n) +
               " positions can hold";
    if (d < 0 || d > n - 1) return "diameter: must lie in [0, " + std::to_string(n - 1) + "], not " + std::to_string(d);
    if (d > 0) {
        if (n > 1 && mooreBound(k, d, n) < n)
            return "diameter: a graph with at most " + std::to_string(k) + " edges per position and diameter " +
                   std::to_string(d) + " has fewer than " + std::to_string(n) + " positions";
        // Every position off a shortest path of length d touches at most
        // three consecutive path positions; beyond that edges only join
        // positions off the path.
        const long long off = n - d - 1;
        if (edges > d + 3 * off + off * (off - 1) / 2)
            return "diameter: " + std::to_string(d) + " is too long for " + std::to_string(edges) + " edges on " +
                   std::to_string(n) + " positions";
        if (n == 1) return "diameter: a single position has diameter 0";
    }
    return {};
}

NavigationGraph randomNavigationGraph(const RandomGraphSpec& spec, std::uint64_t seed, RandomGraphStats* stats) {
    const std::string problem = randomGraphSpecProblem(spec);
    if (!problem.empty()) {
        const std::size_t colon = problem.find(':');
        FWError::Location where;
        where.parameter = problem.substr(0, colon);
        throw FWError(problem.substr(colon + 2), where);
    }
    RandomEngine random(seed);
    GraphSearch search(spec, selfEdgeSlots(spec), random);
    RandomGraphStats counted;
    while (!search.done()) {
        if (counted.proposedMoves >= spec.moveLimit)
            throw FWError("no graph of " + std::to_string(spec.positions) + " positions with diameter " +
                          std::to_string(spec.diameter) + " found within " + std::to_string(spec.moveLimit) +
                          " moves (seed " + std::to_string(seed) + ")");
        ++counted.proposedMoves;
        if (search.step(false)) ++counted.acceptedMoves;
    }
    counted.searchProposed = counted.proposedMoves;
    counted.searchAccepted = counted.acceptedMoves;
    const long long mixing = static_cast<long long>(std::max(0, spec.mixingMovesPerEdge)) * edgeCount(spec);
    for (long long m = 0; m < mixing; ++m) {
        ++counted.proposedMoves;
        if (search.step(true)) ++counted.acceptedMoves;
    }
    if (stats) *stats = counted;
    return search.graph(spec.actions);
}

// --------------------------------------------------------------------- mazes

Maze::Maze(int w, int h)
    : width(w),
      height(h),
      wallRight(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 1),
      wallBelow(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 1) {}

int Maze::neighbour(int position, int action) const {
    const int x = position % width, y = position / width;
    switch (action) {
        case Up: return y > 0 ? position - width : -1;
        case Down: return y + 1 < height ? position + width : -1;
        case Left: return x > 0 ? position - 1 : -1;
        case Right: return x + 1 < width ? position + 1 : -1;
        default: return -1;
    }
}

bool Maze::hasWall(int position, int action) const {
    const int to = neighbour(position, action);
    if (to < 0) return true;
    switch (action) {
        case Up: return wallBelow[static_cast<std::size_t>(to)] != 0;
        case Down: return wallBelow[static_cast<std::size_t>(position)] != 0;
        case Left: return wallRight[static_cast<std::size_t>(to)] != 0;
        default: return wallRight[static_cast<std::size_t>(position)] != 0;
    }
}

void Maze::setWall(int position, int action, bool wall) {
    const int to = neighbour(position, action);
    if (to < 0) return;
    const std::uint8_t v = wall ? 1 : 0;
    switch (action) {
        case Up: wallBelow[static_cast<std::size_t>(to)] = v; break;
        case Down: wallBelow[static_cast<std::size_t>(position)] = v; break;
        case Left: wallRight[static_cast<std::size_t>(to)] = v; break;
        default: wallRight[static_cast<std::size_t>(position)] = v; break;
    }
}

int Maze::passageCount() const {
    int open = 0;
    for (int p = 0; p < cellCount(); ++p) open += (hasWall(p, Down) ? 0 : 1) + (hasWall(p, Right) ? 0 : 1);
    return open;
}

int Maze::interiorWallCount() const { return (width - 1) * height + width * (height - 1) - passageCount(); }

NavigationGraph mazeNavigationGraph(const Maze& maze) {
    NavigationGraph g(maze.cellCount(), Maze::actionCount);
    for (int p = 0; p < maze.cellCount(); ++p)
        for (int a = 0; a < Maze::actionCount; ++a) g.setNext(p, a, maze.hasWall(p, a) ? p : maze.neighbour(p, a));
    return g;
}

Maze generateMaze(int width, int height, double loopFraction, std::uint64_t seed) {
    if (width < 1 || width > maximumMazeSide || height < 1 || height > maximumMazeSide)
        throw FWError("a maze's sides must lie in [1, " + std::to_string(maximumMazeSide) + "], not " +
                      std::to_string(width) + " x " + std::to_string(height));
    if (!(loopFraction >= 0 && loopFraction <= 1))
        throw FWError("the loop fraction must lie in [0, 1], not " + number(loopFraction));
    RandomEngine random(seed);
    Maze maze(width, height);
    // Randomised depth-first search from cell 0 (an explicit stack, so a
    // large maze cannot overflow the call stack).
    std::vector<char> visited(static_cast<std::size_t>(maze.cellCount()), 0);
    std::vector<int> stack{0};
    visited[0] = 1;
    while (!stack.empty()) {
        const int at = stack.back();
        int choices[Maze::actionCount];
        int count = 0;
        for (int a = 0; a < Maze::actionCount; ++a) {
            const int to = maze.neighbour(at, a);
            if (to >= 0 && !visited[static_cast<std::size_t>(to)]) choices[count++] = a;
        }
        if (count == 0) {
            stack.pop_back();
            continue;
        }
        const int a = choices[randomBelow(random, static_cast<std::uint64_t>(count))];
        const int to = maze.neighbour(at, a);
        maze.setWall(at, a, false);
        visited[static_cast<std::size_t>(to)] = 1;
        stack.push_back(to);
    }
    // Loops: open a random share of the walls the tree left standing.
    std::vector<std::pair<int, int>> walls;  // (cell, Down or Right)
    for (int p = 0; p < maze.cellCount(); ++p)
        for (const int a : {static_cast<int>(Maze::Down), static_cast<int>(Maze::Right)})
            if (maze.neighbour(p, a) >= 0 && maze.hasWall(p, a)) walls.emplace_back(p, a);
    randomShuffle(walls, random);
    const auto opened = static_cast<std::size_t>(std::llround(loopFraction * static_cast<double>(walls.size())));
    for (std::size_t i = 0; i < opened && i < walls.size(); ++i) maze.setWall(walls[i].first, walls[i].second, false);
    return maze;
}

// ----------------------------------------------------------------- maze text

namespace {

[[noreturn]] void failAt(const std::string& file, std::size_t line, std::size_t column, const std::string& problem) {
    throw FWError::inFile(file, static_cast<long>(line) + 1, "column " + std::to_string(column + 1) + ": " + problem);
}

// The character starting at `text[at]` in quotes: a whole UTF-8 sequence,
// so that a message never holds half a character.
std::string quotedCharacter(const std::string& text, std::size_t at) {
    const auto lead = static_cast<unsigned char>(text[at]);
    const std::size_t length = lead >= 0xf0 ? 4 : lead >= 0xe0 ? 3 : lead >= 0xc0 ? 2 : 1;
    return "'" + text.substr(at, length) + "'";
}

}  // namespace

Maze parseMaze(const std::string& text, const std::string& fileName) {
    std::vector<std::string> lines;
    std::size_t from = 0;
    while (from < text.size()) {
        std::size_t end = text.find('\n', from);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(from, end - from);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        from = end + 1;
    }
    if (lines.empty()) failAt(fileName, 0, 0, "the maze text is empty");
    const std::size_t columns = lines[0].size();
    if (columns < 3 || columns % 2 == 0)
        failAt(fileName, 0, columns,
               "a maze line holds 2 x width + 1 characters (an odd number, at least 3), this one " +
                   std::to_string(columns));
    if ((columns - 1) / 2 > static_cast<std::size_t>(maximumMazeSide))
        failAt(fileName, 0, columns, "a maze is at most " + std::to_string(maximumMazeSide) + " cells wide");
    for (std::size_t y = 0; y < lines.size(); ++y) {
        const std::string& line = lines[y];
        for (std::size_t x = 0; x < line.size() && x < columns; ++x)
            if (line[x] != '#' && line[x] != ' ' && line[x] != '.')
                failAt(fileName, y, x,
                       "unknown character " + quotedCharacter(line, x) +
                           " (a maze uses '#' for walls, ' ' or '.' for open)");
        if (line.size() != columns)
            failAt(fileName, y, std::min(line.size(), columns),
                   "the line holds " + std::to_string(line.size()) + " characters, the first one " +
                       std::to_string(columns));
    }
    if (lines.size() < 3 || lines.size() % 2 == 0)
        failAt(fileName, lines.size() - 1, 0,
               "a maze has 2 x height + 1 lines (an odd number, at least 3), this one " +
                   std::to_string(lines.size()));
    if ((lines.size() - 1) / 2 > static_cast<std::size_t>(maximumMazeSide))
        failAt(fileName, lines.size() - 1, 0, "a maze is at most " + std::to_string(maximumMazeSide) + " cells high");

    Maze maze(static_cast<int>((columns - 1) / 2), static_cast<int>((lines.size() - 1) / 2));
    for (std::size_t y = 0; y < lines.size(); ++y)
        for (std::size_t x = 0; x < columns; ++x) {
            const bool wall = lines[y][x] == '#';
            const bool border = y == 0 || x == 0 || y + 1 == lines.size() || x + 1 == columns;
            if (y % 2 == 0 && x % 2 == 0) {
                if (!wall)
                    failAt(fileName, y, x, "a corner between cells must be '#', not " + quotedCharacter(lines[y], x));
            } else if (border) {
                if (!wall) failAt(fileName, y, x, "the border must be a wall '#', not " + quotedCharacter(lines[y], x));
            } else if (y % 2 == 1 && x % 2 == 1) {
                if (wall)
                    failAt(fileName, y, x,
                           "cell (" + std::to_string(x / 2) + ", " + std::to_string(y / 2) +
                               ") is a wall '#'; cells must be open");
            } else {
                const int cx = static_cast<int>(x / 2), cy = static_cast<int>(y / 2);
                // Odd line, even column: the side between two cells of a row;
                // even line, odd column: between two cells of a column.
                if (y % 2 == 1)
                    maze.setWall(maze.positionOf(cx - 1, cy), Maze::Right, wall);
                else
                    maze.setWall(maze.positionOf(cx, cy - 1), Maze::Down, wall);
            }
        }
    return maze;
}

std::string formatMaze(const Maze& maze) {
    const std::size_t columns = 2 * static_cast<std::size_t>(maze.width) + 1;
    std::string text;
    text.reserve((columns + 1) * (2 * static_cast<std::size_t>(maze.height) + 1));
    for (int y = 0; y <= 2 * maze.height; ++y) {
        for (int x = 0; x <= 2 * maze.width; ++x) {
            bool wall = true;
            const int cx = x / 2, cy = y / 2;
            if (y % 2 == 1 && x % 2 == 1)
                wall = false;
            else if (y % 2 == 1 && x > 0 && x < 2 * maze.width)
                wall = maze.hasWall(maze.positionOf(cx - 1, cy), Maze::Right);
            else if (x % 2 == 1 && y > 0 && y < 2 * maze.height)
                wall = maze.hasWall(maze.positionOf(cx, cy - 1), Maze::Down);
            text += wall ? '#' : ' ';
        }
        text += '\n';
    }
    return text;
}
