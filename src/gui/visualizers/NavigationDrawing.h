#pragma once

#include "datasources/worlds/NavigationGraph.h"
#include "datasources/worlds/WorldGenerators.h"

#include <QPointF>
#include <QRectF>

#include <utility>
#include <vector>

class QPainter;

// How the HNN views draw a navigation world: a maze as cells and walls, any
// other world as a graph laid out in layers. Shared by the world view and
// the soft-regions view (one small drawing per state there).

// A graph world laid out by breadth-first distance from position 0: one
// layer per distance, the positions of a layer ordered so that edges
// between neighbouring layers cross little (a few barycentre sweeps, ties
// by position number: the same table always gives the same picture). The
// 36-position, diameter-16 graphs of §4.6 give 17 short layers.
struct NavigationLayout {
    static NavigationLayout layered(const NavigationGraph& graph);

    int positions = 0;
    int layerCount = 0;
    int widestLayer = 0;
    std::vector<int> layerOf;       // per position
    std::vector<double> placeInLayer;  // per position, in (0, 1)
    std::vector<std::pair<int, int>> edges;  // undirected, first < second, each once
    std::vector<int> selfEdges;     // per position: actions that stay

    // The position's point in `area`: layers run along the longer side.
    QPointF place(int position, const QRectF& area) const;
    // A node radius that keeps neighbouring nodes apart in `area`.
    double nodeRadius(const QRectF& area) const;
};

// A maze fitted into a rectangle with square cells.
struct MazeGeometry {
    MazeGeometry(const Maze& maze, const QRectF& area);

    int width = 0, height = 0;
    double side = 0;  // of a cell
    QPointF origin;   // the maze's top-left corner

    QRectF cell(int position) const;
    QPointF centre(int position) const;
    // The middle of the side between two neighbouring cells.
    QPointF wallCentre(int position, int neighbour) const;
    // The inner side nearest to `point` when it is within a quarter of a
    // cell of it: the two cells it separates. False elsewhere and on the border.
    bool sideAt(const QPointF& point, int& position, int& neighbour) const;
};

// Draws the maze: cells filled with `shade` (per cell in [0, 1], 1 = black;
// none: white), then the walls.
void drawMaze(QPainter& painter, const Maze& maze, const MazeGeometry& geometry, const std::vector<double>* shade,
              double wallWidth);

// Draws the graph: edges, self-edges as small loops (with their count when
// more than one), nodes filled with `shade` (as above) and, when
// `labels`, their numbers.
void drawGraph(QPainter& painter, const NavigationLayout& layout, const QRectF& area, const std::vector<double>* shade,
               bool labels);
