#include "datasources/worlds/MazeWorld.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

REGISTER_SERIALIZABLE(MazeWorld, NavigationWorld)

namespace {

std::string cellName(const Maze& maze, int position) {
    return "cell (" + std::to_string(position % maze.width) + ", " + std::to_string(position / maze.width) + ")";
}

// The first cell the maze cuts off from cell (0, 0), or -1 when there is
// none. Passages are two-way: reaching 0 from everywhere suffices.
int firstCutOffCell(const Maze& maze) {
    const std::vector<int> distance = mazeNavigationGraph(maze).distancesTo(0);
    for (std::size_t p = 0; p < distance.size(); ++p)
        if (distance[p] < 0) return static_cast<int>(p);
    return -1;
}

}  // namespace

MazeWorld::MazeWorld(const QString& name, FWSerializable* parent) : NavigationWorld(name, parent) {
    // Fig. 2.1's world: a 6 x 6 maze.
    setGeneration(6, 6, 0, seed());
}

void MazeWorld::serializeParameters(FWParameterSynchronizationInterface& archive) {
    NavigationWorld::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("MazeWorld")) == ARCHIVE_OK) {
        const auto side = FWParameterOptions::range(1, maximumMazeSide);
        int w = width(), h = height();
        double loops = loopFraction_;
        qint64 seedValue = seed();
        const QString current = mazeText();
        QString text = current;
        archive.synchronize(QStringLiteral("width"), w, side);
        archive.synchronize(QStringLiteral("height"), h, side);
        archive.synchronize(QStringLiteral("loopFraction"), loops, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("seed"), seedValue);
        archive.synchronize(QStringLiteral("mazeText"), text);
        archive.closeSection();
        if (archive.isLoading()) {
            if (text != current) {
                // The maze as given (edited by hand, perhaps) wins over the
                // parameters that would generate one.
                FWParameterCheck::inRange(*this, "loopFraction", "the loop fraction", loops, 0, 1);
                setMazeText(text);
                loopFraction_ = loops;
                storeSeed(seedValue);
            } else if (w != width() || h != height() || loops != loopFraction_ || seedValue != seed()) {
                setGeneration(w, h, loops, seedValue);
            }
        }
    }
}

void MazeWorld::setWidth(int width) { setGeneration(width, height(), loopFraction_, seed()); }

void MazeWorld::setHeight(int height) { setGeneration(width(), height, loopFraction_, seed()); }

void MazeWorld::setLoopFraction(double fraction) { setGeneration(width(), height(), fraction, seed()); }

void MazeWorld::setGeneration(int width, int height, double loopFraction, qint64 seed) {
    FWParameterCheck::inRange(*this, "width", "the maze width", width, 1, maximumMazeSide);
    FWParameterCheck::inRange(*this, "height", "the maze height", height, 1, maximumMazeSide);
    FWParameterCheck::inRange(*this, "loopFraction", "the loop fraction", loopFraction, 0, 1);
    Maze maze = generateMaze(width, height, loopFraction, static_cast<std::uint64_t>(seed));
    NavigationGraph graph = mazeNavigationGraph(maze);
    checkGraph(graph, "mazeText");
    // Everything stored before setGraph announces the change.
    maze_ = std::move(maze);
    loopFraction_ = loopFraction;
    storeSeed(seed);
    setGraph(std::move(graph), "mazeText");
}

NavigationGraph MazeWorld::generatedGraph(std::uint64_t seed) const {
    return mazeNavigationGraph(generateMaze(width(), height(), loopFraction_, seed));
}

void MazeWorld::regenerate() { setGeneration(width(), height(), loopFraction_, seed()); }

void MazeWorld::setMazeText(const QString& text) {
    Maze maze;
    try {
        maze = parseMaze(text.toStdString(), std::string());
    } catch (const FWError& e) {
        // The line is the maze text's, not the setup file's: it goes into
        // the message, and the location names this object.
        throw FWError("line " + std::to_string(e.where().line) + ", " + e.problem(), errorLocation("mazeText"));
    }
    setMaze(maze);
}

void MazeWorld::setMaze(const Maze& maze) {
    if (maze.width < 1 || maze.width > maximumMazeSide || maze.height < 1 || maze.height > maximumMazeSide ||
        maze.wallRight.size() != static_cast<std::size_t>(maze.cellCount()) ||
        maze.wallBelow.size() != static_cast<std::size_t>(maze.cellCount()))
        throw FWError("a maze needs sides in [1, " + std::to_string(maximumMazeSide) + "] and one wall entry per cell",
                      errorLocation("mazeText"));
    const int cut = firstCutOffCell(maze);
    if (cut >= 0)
        throw FWError("the maze is not connected: " + cellName(maze, cut) + " cannot be reached from cell (0, 0)",
                      errorLocation("mazeText"));
    if (maze == maze_) return;
    // The maze is stored before setGraph announces the change, so that an
    // observer reading the world at once sees the new maze with its table.
    NavigationGraph graph = mazeNavigationGraph(maze);
    checkGraph(graph, "mazeText");
    maze_ = maze;
    setGraph(std::move(graph), "mazeText");
}

int MazeWorld::actionTowards(int position, int neighbour) const {
    for (const int p : {position, neighbour})
        if (p < 0 || p >= maze_.cellCount())
            throw FWError("position " + std::to_string(p) + " is outside [0, " + std::to_string(maze_.cellCount()) +
                              ")",
                          errorLocation());
    for (int a = 0; a < Maze::actionCount; ++a)
        if (maze_.neighbour(position, a) == neighbour) return a;
    throw FWError(cellName(maze_, position) + " and " + cellName(maze_, neighbour) + " are not neighbours",
                  errorLocation());
}

bool MazeWorld::hasWallBetween(int position, int neighbour) const {
    return maze_.hasWall(position, actionTowards(position, neighbour));
}

void MazeWorld::toggleWall(int position, int neighbour) {
    const int action = actionTowards(position, neighbour);
    Maze changed = maze_;
    const bool closing = !maze_.hasWall(position, action);
    changed.setWall(position, action, closing);
    if (closing && firstCutOffCell(changed) >= 0)
        throw FWError("closing the wall between " + cellName(maze_, position) + " and " +
                          cellName(maze_, neighbour) + " would cut the maze in two",
                      errorLocation("mazeText"));
    setMaze(changed);
}

void MazeWorld::checkLoadedGraph(const NavigationGraph& graph) const {
    if (graph.next != mazeNavigationGraph(maze_).next)
        throw FWError("the saved transition table is not the one of the maze in mazeText", errorLocation("next"));
}
