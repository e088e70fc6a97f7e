// Grid mazes: the generator, the transition table and the text form.
#include "datasources/worlds/WorldGenerators.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

struct ParseFailure {
    long line = -1;
    std::string message;
};

ParseFailure failureOf(const std::string& text) {
    try {
        parseMaze(text, "maze.txt");
    } catch (const FWError& e) {
        return {e.where().line, e.what()};
    }
    return {-1, "(no error)"};
}

TEST(Maze, APerfectMazeIsASpanningTree) {
    for (const auto& [w, h] : {std::pair{1, 1}, {1, 5}, {6, 6}, {13, 7}, {40, 25}})
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            const Maze maze = generateMaze(w, h, 0, seed);
            ASSERT_EQ(maze.width, w);
            ASSERT_EQ(maze.height, h);
            EXPECT_EQ(maze.passageCount(), w * h - 1) << w << " x " << h << ", seed " << seed;
            EXPECT_TRUE(mazeNavigationGraph(maze).isStronglyConnected()) << w << " x " << h;
        }
}

TEST(Maze, LoopsOpenTheGivenShareOfTheRemainingWalls) {
    const int w = 10, h = 8;
    const int inner = (w - 1) * h + w * (h - 1);
    const int remaining = inner - (w * h - 1);
    for (const double fraction : {0.1, 0.3, 0.5}) {
        const Maze maze = generateMaze(w, h, fraction, 4);
        EXPECT_EQ(maze.passageCount(), w * h - 1 + static_cast<int>(std::lround(fraction * remaining))) << fraction;
        EXPECT_EQ(maze.interiorWallCount(), remaining - static_cast<int>(std::lround(fraction * remaining)));
    }
    EXPECT_EQ(generateMaze(w, h, 1, 4).interiorWallCount(), 0);
    // The perfect maze of a seed stays under its loops.
    const Maze perfect = generateMaze(w, h, 0, 4), loopy = generateMaze(w, h, 0.3, 4);
    for (int p = 0; p < perfect.cellCount(); ++p)
        for (int a = 0; a < Maze::actionCount; ++a)
            if (!perfect.hasWall(p, a)) {
                EXPECT_FALSE(loopy.hasWall(p, a));
            }
}

TEST(Maze, TheSameSeedGivesTheSameMaze) {
    EXPECT_EQ(generateMaze(9, 9, 0.2, 17), generateMaze(9, 9, 0.2, 17));
    EXPECT_NE(generateMaze(9, 9, 0.2, 17), generateMaze(9, 9, 0.2, 18));
}

TEST(Maze, BadGeneratorArgumentsAreRefused) {
    EXPECT_THROW(generateMaze(0, 3, 0, 1), FWError);
    EXPECT_THROW(generateMaze(3, maximumMazeSide + 1, 0, 1), FWError);
    EXPECT_THROW(generateMaze(3, 3, 1.5, 1), FWError);
    EXPECT_THROW(generateMaze(3, 3, std::nan(""), 1), FWError);
}

TEST(Maze, ActionsMoveUpDownLeftRightAndWallsKeepTheAgent) {
    // 3 x 2 cells; walls right of (1, 0) and below (0, 0).
    const Maze maze = parseMaze(
        "#######\n"
        "#   # #\n"
        "### # #\n"
        "#     #\n"
        "#######\n",
        "");
    const NavigationGraph g = mazeNavigationGraph(maze);
    ASSERT_EQ(g.positions, 6);
    ASSERT_EQ(g.actions, 4);
    EXPECT_EQ(g.nextOf(0, Maze::Up), 0);     // border
    EXPECT_EQ(g.nextOf(0, Maze::Left), 0);   // border
    EXPECT_EQ(g.nextOf(0, Maze::Right), 1);  // open
    EXPECT_EQ(g.nextOf(0, Maze::Down), 0);   // wall
    EXPECT_EQ(g.nextOf(1, Maze::Right), 1);  // wall
    EXPECT_EQ(g.nextOf(1, Maze::Down), 4);   // position y * width + x
    EXPECT_EQ(g.nextOf(4, Maze::Up), 1);
    EXPECT_EQ(g.nextOf(5, Maze::Up), 2);
    EXPECT_EQ(g.nextOf(3, Maze::Right), 4);
    EXPECT_TRUE(g.isStronglyConnected());
    EXPECT_EQ(maze.passageCount(), 5);
}

TEST(MazeText, TheDocumentedExampleAndRoundTrips) {
    const Maze two = parseMaze("#####\n#   #\n#####", "");
    EXPECT_EQ(two.width, 2);
    EXPECT_EQ(two.height, 1);
    EXPECT_FALSE(two.hasWall(0, Maze::Right));
    EXPECT_EQ(formatMaze(two), "#####\n#   #\n#####\n");
    // '.' is open too, and Windows line ends are fine.
    EXPECT_EQ(parseMaze("#####\r\n#...#\r\n#####\r\n", ""), two);
    EXPECT_TRUE(parseMaze("#####\n# # #\n#####\n", "").hasWall(0, Maze::Right));
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const Maze maze = generateMaze(static_cast<int>(seed) + 2, 5, 0.25, seed);
        EXPECT_EQ(parseMaze(formatMaze(maze), "m.txt"), maze);
    }
}

TEST(MazeText, EveryErrorNamesTheLineAndTheColumn) {
    struct Case {
        const char* text;
        long line;
        const char* column;
        const char* says;
    };
    const Case cases[] = {
        {"#####\n# x #\n#####\n", 2, "column 3:", "unknown character 'x'"},
        {"#####\n# \xe2\x96\x88 #\n#####\n", 2, "column 3:", "unknown character '\xe2\x96\x88'"},
        {"#####\n#  #\n#####\n", 2, "column 5:", "holds 4 characters"},
        {"#####\n#   #\n######\n", 3, "column 6:", "holds 6 characters"},
        {"####\n#  #\n####\n", 1, "column 5:", "odd number"},
        {"#####\n#   #\n", 2, "column 1:", "2 x height + 1 lines"},
        {"", 1, "column 1:", "empty"},
        {"#####\n    #\n#####\n", 2, "column 1:", "border"},
        {"# ###\n#   #\n#####\n", 1, "column 2:", "border"},
        {"#####\n#   #\n## ##\n#   #\n#####\n", 3, "column 3:", "corner"},
        {"#####\n# ###\n#####\n", 2, "column 4:", "cell (1, 0) is a wall"},
    };
    for (const Case& c : cases) {
        const ParseFailure f = failureOf(c.text);
        EXPECT_EQ(f.line, c.line) << f.message;
        const std::string at = "maze.txt:" + std::to_string(c.line) + ": " + c.column;
        EXPECT_EQ(f.message.rfind(at, 0), 0u) << f.message << "\n  expected to start with: " << at;
        EXPECT_NE(f.message.find(c.says), std::string::npos) << f.message;
        EXPECT_EQ(f.message.find('\n'), std::string::npos) << f.message;
    }
}

}  // namespace
