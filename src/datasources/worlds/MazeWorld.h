#pragma once

#include "datasources/worlds/NavigationWorld.h"

// A grid maze as a world (Figs. 2.1, 4.1): width x height cells, position
// y * width + x, actions up, down, left, right; a wall keeps the agent in
// its cell. The maze itself is the parameter `mazeText` (the text form of
// docs/file-formats.md), so that it can be read and edited in the XML and
// the properties window; the table follows from it.
//
// `width`, `height`, `loopFraction` and seed() make a new random maze
// (generateMaze) when one of them changes. A given mazeText wins over them:
// its size becomes width and height. Sides lie in [1, maximumMazeSide].
// Every maze must be connected: a text,
// or a wall, that cuts off a cell is refused and the maze stays as it was.
class MazeWorld : public NavigationWorld {
public:
    explicit MazeWorld(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("MazeWorld"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    const Maze& maze() const { return maze_; }
    int width() const { return maze_.width; }
    int height() const { return maze_.height; }
    // The share of a perfect maze's remaining inner walls a new maze has
    // removed, in [0, 1]: 0 = exactly one path between two cells.
    double loopFraction() const { return loopFraction_; }

    /// @name Generation: each setter makes a new maze from the seed
    /// @{
    void setWidth(int width);
    void setHeight(int height);
    void setLoopFraction(double fraction);
    void setGeneration(int width, int height, double loopFraction, qint64 seed);
    void regenerate() override;
    NavigationGraph generatedGraph(std::uint64_t seed) const override;
    /// @}

    /// @name Editing
    /// Throws FWError at parameter 'mazeText' and keeps the maze as it was
    /// when the new one is not a connected maze.
    /// @{
    QString mazeText() const { return QString::fromStdString(formatMaze(maze_)); }
    // A bad text is refused with its line and column.
    void setMazeText(const QString& text);
    void setMaze(const Maze& maze);
    // Whether a wall separates two neighbouring cells (positions); throws
    // FWError when they are not neighbours.
    bool hasWallBetween(int position, int neighbour) const;
    // Opens a closed wall, or closes an open one unless that cuts the maze
    // in two.
    void toggleWall(int position, int neighbour);
    /// @}

protected:
    void checkLoadedGraph(const NavigationGraph& graph) const override;

private:
    // The action at `position` that leads to `neighbour` ignoring walls.
    int actionTowards(int position, int neighbour) const;

    Maze maze_;
    double loopFraction_ = 0;
};
