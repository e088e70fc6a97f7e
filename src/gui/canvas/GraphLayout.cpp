#include "gui/canvas/GraphLayout.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/Node.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/NodeItem.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <QLoggingCategory>
#include <QRectF>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <queue>
#include <string>

namespace {

Q_LOGGING_CATEGORY(layoutLog, "fgc.layout", QtWarningMsg)

// Graphviz reports through agerr, by default on stderr. While a layout runs
// its messages come here instead: kept for an error, otherwise only logged
// (QT_LOGGING_RULES="fgc.layout.debug=true" shows them).
std::string& graphvizMessages() {
    static std::string messages;
    return messages;
}
int collectGraphvizMessage(char* message) {
    graphvizMessages() += message;
    return 0;
}

// Routes agerr to collectGraphvizMessage for the lifetime of the object.
class GraphvizMessages {
public:
    GraphvizMessages() : previous_(agseterrf(&collectGraphvizMessage)) { graphvizMessages().clear(); }
    ~GraphvizMessages() {
        agseterrf(previous_);
        if (!graphvizMessages().empty()) qCDebug(layoutLog, "%s", graphvizMessages().c_str());
    }
    GraphvizMessages(const GraphvizMessages&) = delete;
    GraphvizMessages& operator=(const GraphvizMessages&) = delete;
    std::string text() const {
        std::string t = graphvizMessages();
        std::replace(t.begin(), t.end(), '\n', ' ');
        while (!t.empty() && t.back() == ' ') t.pop_back();
        return t.empty() ? "no message" : t;
    }

private:
    agusererrf previous_;
};

// The cgraph API takes char* for names and values it only reads.
char* text(const std::string& s) { return const_cast<char*>(s.c_str()); }

std::vector<std::vector<int>> neighbours(const GraphLayout::Input& input) {
    std::vector<std::vector<int>> adjacent(input.sizes.size());
    for (const auto& [a, b] : input.edges) {
        adjacent[static_cast<std::size_t>(a)].push_back(b);
        adjacent[static_cast<std::size_t>(b)].push_back(a);
    }
    return adjacent;
}

// Breadth-first distances and parents from `start`.
void breadthFirst(const std::vector<std::vector<int>>& adjacent, int start, std::vector<int>& distance,
                  std::vector<int>& parent) {
    distance.assign(adjacent.size(), -1);
    parent.assign(adjacent.size(), -1);
    std::queue<int> queue;
    distance[static_cast<std::size_t>(start)] = 0;
    queue.push(start);
    while (!queue.empty()) {
        const int at = queue.front();
        queue.pop();
        for (int next : adjacent[static_cast<std::size_t>(at)])
            if (distance[static_cast<std::size_t>(next)] < 0) {
                distance[static_cast<std::size_t>(next)] = distance[static_cast<std::size_t>(at)] + 1;
                parent[static_cast<std::size_t>(next)] = at;
                queue.push(next);
            }
    }
}

int farthest(const std::vector<int>& distance) {
    return static_cast<int>(std::max_element(distance.begin(), distance.end()) - distance.begin());
}

// For dot: each tree of the forest oriented away from its centre (the middle
// of its longest path), so that the drawing is as shallow as the tree allows.
std::vector<std::pair<int, int>> orientFromCentres(const GraphLayout::Input& input) {
    const std::vector<std::vector<int>> adjacent = neighbours(input);
    const std::size_t n = adjacent.size();
    std::vector<bool> placed(n, false);
    std::vector<std::pair<int, int>> oriented;
    std::vector<int> distance, parent;
    for (std::size_t start = 0; start < n; ++start) {
        if (placed[start]) continue;
        breadthFirst(adjacent, static_cast<int>(start), distance, parent);
        const int end = farthest(distance);
        breadthFirst(adjacent, end, distance, parent);
        int other = farthest(distance);
        for (int steps = distance[static_cast<std::size_t>(other)] / 2; steps > 0; --steps)
            other = parent[static_cast<std::size_t>(other)];
        breadthFirst(adjacent, other, distance, parent);
        for (std::size_t v = 0; v < n; ++v) {
            if (distance[v] < 0) continue;
            placed[v] = true;
            if (parent[v] >= 0) oriented.emplace_back(parent[v], static_cast<int>(v));
        }
    }
    return oriented;
}

std::string inches(double sceneUnits) { return std::to_string(sceneUnits / 72.0); }

}  // namespace

bool GraphLayout::isForest(const Input& input) {
    std::vector<int> group(input.sizes.size());
    std::iota(group.begin(), group.end(), 0);
    auto top = [&group](int v) {
        while (group[static_cast<std::size_t>(v)] != v)
            v = group[static_cast<std::size_t>(v)] = group[static_cast<std::size_t>(group[static_cast<std::size_t>(v)])];
        return v;
    };
    for (const auto& [a, b] : input.edges) {
        const int ra = top(a), rb = top(b);
        if (ra == rb) return false;  // this edge closes a cycle
        group[static_cast<std::size_t>(ra)] = rb;
    }
    return true;
}

GraphLayout::Engine GraphLayout::engineFor(const Input& input) {
    if (isForest(input)) return Engine::Dot;
    return input.sizes.size() > static_cast<std::size_t>(sfdpAbove) ? Engine::Sfdp : Engine::Neato;
}

QString GraphLayout::engineName(Engine engine) {
    switch (engine) {
    case Engine::Dot: return QStringLiteral("dot");
    case Engine::Neato: return QStringLiteral("neato");
    case Engine::Sfdp: return QStringLiteral("sfdp");
    }
    return QString();
}

std::vector<QPointF> GraphLayout::layOut(const Input& input, Engine engine) {
    const std::size_t n = input.sizes.size();
    for (const auto& [a, b] : input.edges)
        if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= n || static_cast<std::size_t>(b) >= n)
            throw FWError("auto layout: an edge names a node that does not exist");
    if (n == 0) return {};

    GraphvizMessages messages;
    std::unique_ptr<GVC_t, int (*)(GVC_t*)> context(gvContext(), &gvFreeContext);
    if (!context) throw FWError("auto layout: Graphviz could not start (" + messages.text() + ")");
    const bool layered = engine == Engine::Dot;
    std::unique_ptr<Agraph_t, int (*)(Agraph_t*)> graph(
        agopen(text("layout"), layered ? Agdirected : Agundirected, nullptr), &agclose);
    if (!graph) throw FWError("auto layout: Graphviz could not create a graph (" + messages.text() + ")");
    Agraph_t* g = graph.get();
    // Only the node positions are used: straight edges cost nothing to route.
    agsafeset(g, text("splines"), text("false"), text(""));
    if (layered) {
        agsafeset(g, text("nodesep"), text("0.45"), text(""));
        agsafeset(g, text("ranksep"), text("0.6"), text(""));
    } else {
        // Overlap removal after the placement, with a margin of 12 points
        // around every box.
        agsafeset(g, text("overlap"), text("false"), text(""));
        agsafeset(g, text("sep"), text("+12"), text(""));
    }
    // Boxes of exactly the items' size: Graphviz keeps them apart.
    agattr(g, AGNODE, text("shape"), text("box"));
    agattr(g, AGNODE, text("fixedsize"), text("true"));
    agattr(g, AGNODE, text("label"), text(""));
    Agsym_t* width = agattr(g, AGNODE, text("width"), text("1"));
    Agsym_t* height = agattr(g, AGNODE, text("height"), text("0.5"));
    std::vector<Agnode_t*> nodes(n);
    for (std::size_t i = 0; i < n; ++i) {
        nodes[i] = agnode(g, text("n" + std::to_string(i)), 1);
        agxset(nodes[i], width, text(inches(input.sizes[i].width())));
        agxset(nodes[i], height, text(inches(input.sizes[i].height())));
    }
    for (const auto& [a, b] : layered ? orientFromCentres(input) : input.edges)
        agedge(g, nodes[static_cast<std::size_t>(a)], nodes[static_cast<std::size_t>(b)], nullptr, 1);

    if (gvLayout(context.get(), g, text(engineName(engine).toStdString())) != 0)
        throw FWError("auto layout: Graphviz's " + engineName(engine).toStdString() + " failed (" +
                      messages.text() + ")");
    // Graphviz's y axis points up, the scene's down.
    std::vector<QPointF> centres(n);
    QRectF bounds;
    for (std::size_t i = 0; i < n; ++i) {
        centres[i] = QPointF(ND_coord(nodes[i]).x, -ND_coord(nodes[i]).y);
        bounds |= QRectF(centres[i], QSizeF(0.001, 0.001));
    }
    gvFreeLayout(context.get(), g);
    for (QPointF& c : centres) c -= bounds.center();
    return centres;
}

std::map<qint64, QPointF> GraphLayout::layOut(FactorGraph& graph, Engine* used) {
    Input input;
    std::vector<qint64> ids;
    std::map<qint64, int> index;
    for (FWSerializable* child : graph.children()) {
        auto* node = dynamic_cast<Node*>(child);
        if (!node) continue;
        std::unique_ptr<NodeItem> item(CanvasRegistry::instance().createItem(node->getType(), node->id()));
        item->syncFrom(node);
        // Room for the bars that appear under a variable after inference.
        if (item->showsBelief()) item->setBelief({1.0});
        // Graphviz centres its boxes; the item's rectangle need not be centred.
        const QRectF r = item->boundingRect();
        const double w = 2 * std::max(std::abs(r.left()), std::abs(r.right()));
        const double h = 2 * std::max(std::abs(r.top()), std::abs(r.bottom()));
        index[node->id()] = static_cast<int>(ids.size());
        ids.push_back(node->id());
        input.sizes.emplace_back(w, h);
    }
    for (FactorNode* f : graph.factors())
        for (VariableNode* v : f->variables()) {
            const auto a = index.find(f->id()), b = index.find(v->id());
            if (a != index.end() && b != index.end()) input.edges.emplace_back(a->second, b->second);
        }
    const Engine engine = engineFor(input);
    if (used) *used = engine;
    const std::vector<QPointF> centres = layOut(input, engine);
    std::map<qint64, QPointF> positions;
    for (std::size_t i = 0; i < ids.size(); ++i) positions[ids[i]] = centres[i];
    return positions;
}
