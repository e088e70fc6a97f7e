#pragma once

#include <QPointF>
#include <QSizeF>
#include <QString>

#include <map>
#include <utility>
#include <vector>

class FactorGraph;

// Automatic placement of a factor graph's nodes by Graphviz (cgraph + gvc).
// This is the only place that talks to Graphviz; nothing else includes its
// headers.
//
// The engine follows the graph's structure: a forest (no cycle through
// factors and variables, as in chains and trees) is drawn by `dot` as a
// layered tree hung from the middle of its longest path; anything with a
// cycle (grids, loopy models) by `neato` (stress majorisation), or by `sfdp`
// once it has more than sfdpAbove nodes, where neato becomes slow. Both get
// Graphviz's overlap removal, and every node is a fixed box of its canvas
// size plus a margin, so no two nodes overlap afterwards. GUI thread only
// (Graphviz's message hook is process-wide, and measuring needs the items).
class GraphLayout {
public:
    enum class Engine { Dot, Neato, Sfdp };
    static constexpr int sfdpAbove = 1000;

    // Node i has size sizes[i] (scene units); an edge joins two indices.
    struct Input {
        std::vector<QSizeF> sizes;
        std::vector<std::pair<int, int>> edges;
    };

    static bool isForest(const Input& input);
    static Engine engineFor(const Input& input);
    static QString engineName(Engine engine);

    // The centre of each node, in input order, in scene coordinates (y
    // down), the drawing centred on the origin. Throws FWError with
    // Graphviz's message when it fails.
    static std::vector<QPointF> layOut(const Input& input, Engine engine);

    // A graph of the editor: each node measured as the canvas draws it
    // (CanvasRegistry's item, with room for the belief bars of variables),
    // joined along its connections. Node id -> new centre; `used`, if given,
    // says which engine ran.
    static std::map<qint64, QPointF> layOut(FactorGraph& graph, Engine* used = nullptr);
};
