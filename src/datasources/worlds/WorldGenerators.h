#pragma once

#include "datasources/worlds/NavigationGraph.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

// The worlds of Chapter 4 as plain tables: the random undirected graphs of
// §4.6 and grid mazes (Figs. 2.1, 4.1, 4.5). Everything here is
// deterministic across compilers and machines: the random numbers come
// straight from std::mt19937_64's raw output, never from the standard
// distributions (whose results the standard leaves to each library).

/// @name Portable random numbers
/// @{
using RandomEngine = std::mt19937_64;
// An integer in [0, n), n > 0, by rejection (no modulo bias).
std::uint64_t randomBelow(RandomEngine& random, std::uint64_t n);
// A double in [0, 1) with 53 random bits.
double randomUnit(RandomEngine& random);
// Fisher–Yates, in the same order on every machine.
template <class T>
void randomShuffle(std::vector<T>& items, RandomEngine& random) {
    for (std::size_t i = items.size(); i > 1; --i) {
        const std::size_t j = static_cast<std::size_t>(randomBelow(random, i));
        std::swap(items[i - 1], items[j]);
    }
}
/// @}

/// @name Random graphs (§4.6)
/// @{
// An undirected graph on `positions` nodes in which every node has exactly
// `actions` action slots; a fraction `selfEdgeFraction` of all slots are
// self-edges (the agent stays), the others are the ends of real edges. The
// graph is simple (no two edges join the same pair), connected, and its
// diameter is `diameter` (0 = any).
// The search keeps an N x N table of edge counts and computes the diameter
// of every candidate: sizes are bounded.
constexpr int maximumRandomGraphPositions = 1000;
constexpr int maximumRandomGraphActions = 64;

struct RandomGraphSpec {
    int positions = 36;
    int actions = 4;
    double selfEdgeFraction = 0.4;
    int diameter = 16;
    // The search gives up (FWError) after this many proposed moves, about
    // a second: three orders of magnitude above what the defaults need.
    std::uint64_t moveLimit = 500000;
    // Moves that keep the target diameter, proposed after the search first
    // reaches it, per edge of the graph: the graphs do not all sit at the
    // edge of the region the search came from.
    int mixingMovesPerEdge = 20;
};

// What the move chain did for one graph. The search runs until the graph is
// simple, connected and of the target diameter; the mixing moves follow.
struct RandomGraphStats {
    std::uint64_t proposedMoves = 0;  // search and mixing
    std::uint64_t acceptedMoves = 0;
    std::uint64_t searchProposed = 0;  // of these, before the target was first reached
    std::uint64_t searchAccepted = 0;
};

// The number of self-edge slots a spec asks for: selfEdgeFraction * N * K
// rounded to the nearest count that leaves an even number of edge ends
// (the lower one on a tie).
int selfEdgeSlots(const RandomGraphSpec& spec);

// An empty string when the spec can be built, else why not, as
// "parameter: problem" (e.g. "diameter: must lie in [0, 35], not 40"); the
// parameter is one of positions, actions, selfEdgeFraction, diameter.
std::string randomGraphSpecProblem(const RandomGraphSpec& spec);

// A random graph of the spec, the same one for the same seed everywhere.
// Action k at a position is its k-th slot after a random shuffle. Throws
// FWError (naming the parameter) for a spec randomGraphSpecProblem refuses,
// and FWError when the search exceeds spec.moveLimit.
NavigationGraph randomNavigationGraph(const RandomGraphSpec& spec, std::uint64_t seed,
                                      RandomGraphStats* stats = nullptr);
/// @}

/// @name Grid mazes
/// @{
// A width x height grid of cells, position y * width + x, row 0 at the top.
// Actions: 0 = up (y - 1), 1 = down, 2 = left (x - 1), 3 = right; a wall or
// the border keeps the agent in its cell (a self-edge).
struct Maze {
    enum Action { Up = 0, Down = 1, Left = 2, Right = 3 };
    static constexpr int actionCount = 4;

    int width = 0;
    int height = 0;
    // Wall on the right / bottom side of each cell (width * height each);
    // the last column's right side and the last row's bottom are the border
    // and always walls.
    std::vector<std::uint8_t> wallRight;
    std::vector<std::uint8_t> wallBelow;

    Maze() = default;
    // Every wall closed.
    Maze(int width, int height);

    int cellCount() const { return width * height; }
    int positionOf(int x, int y) const { return y * width + x; }
    // The neighbour a step leads to ignoring walls; -1 past the border.
    int neighbour(int position, int action) const;
    bool hasWall(int position, int action) const;
    // A wall between a cell and an inner neighbour; the border cannot open.
    void setWall(int position, int action, bool wall);
    // Open sides between two cells (each counted once).
    int passageCount() const;
    // Walls between two cells (the border not counted).
    int interiorWallCount() const;

    bool operator==(const Maze& o) const {
        return width == o.width && height == o.height && wallRight == o.wallRight && wallBelow == o.wallBelow;
    }
    bool operator!=(const Maze& o) const { return !(*this == o); }
};

// The maze's transition table: 4 actions per cell as above.
NavigationGraph mazeNavigationGraph(const Maze& maze);

// The longest side of a maze, in cells.
constexpr int maximumMazeSide = 200;

// A perfect maze (randomised depth-first search: one path between any two
// cells), then a fraction `loopFraction` of its remaining interior walls
// removed at random, which adds loops (0 = perfect, 1 = no inner walls).
// Throws FWError for a side outside [1, maximumMazeSide] or a fraction
// outside [0, 1].
Maze generateMaze(int width, int height, double loopFraction, std::uint64_t seed);

// The text form (docs/file-formats.md): 2H+1 lines of 2W+1 characters;
// '#' a wall, ' ' or '.' open; cells at odd (line, column) (counted from
// 0), corners at even ones and always '#'; the border is all '#'. A final
// newline and '\r' before newlines are allowed. A 2 x 1 maze with an open
// middle: "#####\n#   #\n#####\n". Throws FWError at the file and the
// 1-based line, the message starting with the 1-based column: for an
// unknown character, a line of the wrong length, an open corner or border,
// a wall in a cell, or too few / too many lines.
Maze parseMaze(const std::string& text, const std::string& fileName);
// The text form, ' ' for open, with a final newline; parseMaze reads it back.
std::string formatMaze(const Maze& maze);
/// @}
