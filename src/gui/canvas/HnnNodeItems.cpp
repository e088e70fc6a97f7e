// The canvas look and palette entries of the hierarchical navigation
// network's node types (HnnNodes.h), as Fig. 4.7 draws them: variables as
// blue circles, factors as green squares, the + node with a "+".
#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "gui/app/EditorContext.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/NodeItem.h"

#include <QPainter>

#include <algorithm>
#include <functional>

namespace {

// "level 1, 36 states", "level -1, state 3" (clamped), "4 actions".
QString variableDetail(const VariableNode& v, bool* evidence) {
    const bool any = !v.evidence().empty();
    *evidence = any;
    const int clamped = v.clampedState();
    const auto* levelled = dynamic_cast<const HnnVariableNode*>(&v);
    QString what;
    if (clamped >= 0)
        what = QStringLiteral("state %1").arg(clamped);
    else if (any)
        what = QStringLiteral("soft evidence");
    else
        what = levelled ? QStringLiteral("%1 states").arg(v.states()) : QStringLiteral("%1 actions").arg(v.states());
    return levelled ? QStringLiteral("level %1, %2").arg(levelled->level()).arg(what) : what;
}

// Variables: blue ellipses, one tone per kind; they show their belief.
class HnnVariableItem : public NodeItem {
public:
    HnnVariableItem(qint64 nodeId, QColor fill) : NodeItem(nodeId, NodeStyle{NodeShape::Ellipse, fill, QSizeF(112, 46), 3}) {}
    bool showsBelief() const override { return true; }

protected:
    void syncDetails(Node* node) override {
        auto* v = dynamic_cast<VariableNode*>(node);
        if (!v) return NodeItem::syncDetails(node);
        bool evidence = false;
        setDetail(variableDetail(*v, &evidence));
        setHighlighted(evidence);
    }
};

// Factors: green squares, one tone per kind.
class HnnFactorItem : public NodeItem {
public:
    HnnFactorItem(qint64 nodeId, QColor fill) : NodeItem(nodeId, NodeStyle{NodeShape::Rectangle, fill, QSizeF(60, 60), 2}) {}

protected:
    void syncDetails(Node* node) override {
        if (auto* f = dynamic_cast<HnnFactorNode*>(node))
            setDetail(QStringLiteral("level %1").arg(f->level()));
        else if (dynamic_cast<HnnActionInstructorNode*>(node))
            setDetail(QStringLiteral("actions"));
        else
            NodeItem::syncDetails(node);
    }
};

// The + node: a green square with a large "+" behind its name.
class HnnSumItem : public HnnFactorItem {
public:
    explicit HnnSumItem(qint64 nodeId) : HnnFactorItem(nodeId, QColor(0xa6, 0xd6, 0xa9)) {}

protected:
    void paintShape(QPainter* painter, const QRectF& body) override {
        HnnFactorItem::paintShape(painter, body);
        painter->save();
        painter->setPen(QPen(QColor(255, 255, 255, 150), 6, Qt::SolidLine, Qt::RoundCap));
        const QPointF c = body.center();
        const double arm = std::min(body.width(), body.height()) * 0.32;
        painter->drawLine(QPointF(c.x() - arm, c.y()), QPointF(c.x() + arm, c.y()));
        painter->drawLine(QPointF(c.x(), c.y() - arm), QPointF(c.x(), c.y() + arm));
        painter->restore();
    }
};

#define FGC_HNN_VARIABLE_ITEM(Class, r, g, b)                                       \
    class Class##Item : public HnnVariableItem {                                    \
    public:                                                                         \
        explicit Class##Item(qint64 id) : HnnVariableItem(id, QColor(r, g, b)) {} \
    };
#define FGC_HNN_FACTOR_ITEM(Class, r, g, b)                                       \
    class Class##Item : public HnnFactorItem {                                    \
    public:                                                                       \
        explicit Class##Item(qint64 id) : HnnFactorItem(id, QColor(r, g, b)) {} \
    };

FGC_HNN_VARIABLE_ITEM(HnnPositionNode, 0xcd, 0xe0, 0xf8)
FGC_HNN_VARIABLE_ITEM(HnnDestinationNode, 0xb6, 0xd0, 0xf2)
FGC_HNN_VARIABLE_ITEM(HnnSubgoalNode, 0xa4, 0xc5, 0xee)
FGC_HNN_VARIABLE_ITEM(HnnInstructionNode, 0xdc, 0xe9, 0xfa)
FGC_HNN_VARIABLE_ITEM(HnnActionNode, 0x8f, 0xb6, 0xe6)
FGC_HNN_FACTOR_ITEM(HnnPositionMapNode, 0xd2, 0xec, 0xd3)
FGC_HNN_FACTOR_ITEM(HnnDestinationMapNode, 0xc2, 0xe5, 0xc4)
FGC_HNN_FACTOR_ITEM(HnnInstructorNode, 0xb4, 0xdd, 0xb7)
FGC_HNN_FACTOR_ITEM(HnnActionInstructorNode, 0x94, 0xcc, 0x98)

#undef FGC_HNN_VARIABLE_ITEM
#undef FGC_HNN_FACTOR_ITEM

using HnnSumNodeItem = HnnSumItem;

}  // namespace

REGISTER_CANVAS_ITEM(HnnPositionNode, HnnPositionNodeItem)
REGISTER_CANVAS_ITEM(HnnDestinationNode, HnnDestinationNodeItem)
REGISTER_CANVAS_ITEM(HnnSubgoalNode, HnnSubgoalNodeItem)
REGISTER_CANVAS_ITEM(HnnInstructionNode, HnnInstructionNodeItem)
REGISTER_CANVAS_ITEM(HnnActionNode, HnnActionNodeItem)
REGISTER_CANVAS_ITEM(HnnPositionMapNode, HnnPositionMapNodeItem)
REGISTER_CANVAS_ITEM(HnnDestinationMapNode, HnnDestinationMapNodeItem)
REGISTER_CANVAS_ITEM(HnnInstructorNode, HnnInstructorNodeItem)
REGISTER_CANVAS_ITEM(HnnSumNode, HnnSumNodeItem)
REGISTER_CANVAS_ITEM(HnnActionInstructorNode, HnnActionInstructorNodeItem)

namespace {

// The palette: after the built-in variable and factor entries, without
// shortcuts (the letters of the HNN's names, V, F, S, ..., are the canvas
// modes' keys already).
constexpr int firstHnnOrder = 200;

CanvasRegistry::PaletteEntry entry(const char* label, const char* tooltip, const char* prefix, int offset) {
    CanvasRegistry::PaletteEntry e;
    e.label = QString::fromLatin1(label);
    e.tooltip = QString::fromLatin1(tooltip);
    e.namePrefix = QString::fromLatin1(prefix);
    e.order = firstHnnOrder + offset;
    return e;
}

// The rank of a variable among a factor's axes (smaller first), or -1 when
// it is no axis of that factor kind.
using AxisRank = std::function<int(const VariableNode*)>;

int levelOf(const VariableNode* v) {
    auto* h = dynamic_cast<const HnnVariableNode*>(v);
    return h ? h->level() : 0;
}

// A new factor is connected to the selected variables of its graph, in the
// axis order its rule needs (equal ranks: with `descendingLevel` the highest
// level first, as a map's output is the level above its input; else in
// selection order), and takes its level from them.
CanvasRegistry::Initializer connectSelected(AxisRank rank, bool descendingLevel,
                                            std::function<int(const std::vector<VariableNode*>&)> level) {
    return [rank, descendingLevel, level](Node* node, const CanvasRegistry::Creation& creation) {
        auto* f = dynamic_cast<FactorNode*>(node);
        if (!f || !creation.context) return;
        std::vector<VariableNode*> chosen;
        for (qint64 id : creation.selectedNodeIds) {
            auto* v = dynamic_cast<VariableNode*>(creation.context->findById(id));
            if (v && v->graph() == f->graph() && f->axisOf(v) < 0 && rank(v) >= 0) chosen.push_back(v);
        }
        std::stable_sort(chosen.begin(), chosen.end(), [&](const VariableNode* a, const VariableNode* b) {
            if (rank(a) != rank(b)) return rank(a) < rank(b);
            return descendingLevel && levelOf(a) > levelOf(b);
        });
        for (VariableNode* v : chosen) f->connect(v);
        if (auto* levelled = dynamic_cast<HnnFactorNode*>(f)) {
            const int h = chosen.empty() ? levelled->level() : level(chosen);
            if (h >= levelled->minimumLevel() && h <= HnnFactorNode::maximumLevel) levelled->setLevel(h);
        }
    };
}

template <class T>
bool is(const VariableNode* v) {
    return dynamic_cast<const T*>(v) != nullptr;
}

// The lowest level among the variables of one kind (a map's input, an
// instructor's position, a + node's subgoal).
template <class T>
int lowestOf(const std::vector<VariableNode*>& vars) {
    int h = HnnFactorNode::maximumLevel + 1;
    for (const VariableNode* v : vars)
        if (is<T>(v)) h = std::min(h, levelOf(v));
    return h;
}

CanvasRegistry::PaletteEntry positionEntry() {
    return entry("Add HNN position nodes P(h)", "The current position at level h (level -1: the world's position)", "P", 0);
}
CanvasRegistry::PaletteEntry destinationEntry() {
    return entry("Add HNN destination nodes D(h)", "The destination at level h (level -1: the world's destination)", "D", 1);
}
CanvasRegistry::PaletteEntry subgoalEntry() {
    return entry("Add HNN subgoal nodes S(h)", "The subgoals at level h, the + node's output", "S", 2);
}
CanvasRegistry::PaletteEntry instructionEntry() {
    return entry("Add HNN instruction nodes g(h)", "The subgoals F(h) proposes, on their way to the + node", "g", 3);
}
CanvasRegistry::PaletteEntry actionEntry() {
    return entry("Add HNN action nodes A", "The elementary action, read from G's message", "A", 4);
}
CanvasRegistry::PaletteEntry positionMapEntry() {
    CanvasRegistry::PaletteEntry e = entry("Add HNN position maps V(h)",
                                           "Maps P(h) to P(h+1); connected to the selected position nodes", "V", 5);
    e.initialize = connectSelected([](const VariableNode* v) { return is<HnnPositionNode>(v) ? 0 : -1; }, true,
                                   lowestOf<HnnPositionNode>);
    return e;
}
CanvasRegistry::PaletteEntry destinationMapEntry() {
    CanvasRegistry::PaletteEntry e = entry("Add HNN destination maps W(h)",
                                           "Maps D(h) to D(h+1); connected to the selected destination nodes", "W", 6);
    e.initialize = connectSelected([](const VariableNode* v) { return is<HnnDestinationNode>(v) ? 0 : -1; }, true,
                                   lowestOf<HnnDestinationNode>);
    return e;
}
CanvasRegistry::PaletteEntry instructorEntry() {
    CanvasRegistry::PaletteEntry e = entry("Add HNN instructors F(h)",
                                           "Subgoals at level h from P(h) and S(h+1); connected to the selected "
                                           "g(h), P(h) and S(h+1) in this order",
                                           "F", 7);
    e.initialize = connectSelected(
        [](const VariableNode* v) {
            return is<HnnInstructionNode>(v) ? 0 : is<HnnPositionNode>(v) ? 1 : is<HnnSubgoalNode>(v) ? 2 : -1;
        },
        false, lowestOf<HnnPositionNode>);
    return e;
}
CanvasRegistry::PaletteEntry sumEntry() {
    CanvasRegistry::PaletteEntry e = entry("Add HNN + nodes",
                                           "The weighted sum of D(h) and g(h) into S(h); connected to the selected "
                                           "S(h), D(h) and g(h) in this order",
                                           "+", 8);
    e.initialize = connectSelected(
        [](const VariableNode* v) {
            return is<HnnSubgoalNode>(v) ? 0 : is<HnnDestinationNode>(v) ? 1 : is<HnnInstructionNode>(v) ? 2 : -1;
        },
        false, lowestOf<HnnSubgoalNode>);
    return e;
}
CanvasRegistry::PaletteEntry actionInstructorEntry() {
    CanvasRegistry::PaletteEntry e = entry("Add HNN action instructors G",
                                           "The action from P(0) and S(0); connected to the selected A, P(0) and S(0) "
                                           "in this order",
                                           "G", 9);
    e.initialize = connectSelected(
        [](const VariableNode* v) {
            return is<HnnActionNode>(v) ? 0 : is<HnnPositionNode>(v) ? 1 : is<HnnSubgoalNode>(v) ? 2 : -1;
        },
        false, [](const std::vector<VariableNode*>&) { return 0; });
    return e;
}

}  // namespace

REGISTER_PALETTE_ENTRY(HnnPositionNode, positionEntry)
REGISTER_PALETTE_ENTRY(HnnDestinationNode, destinationEntry)
REGISTER_PALETTE_ENTRY(HnnSubgoalNode, subgoalEntry)
REGISTER_PALETTE_ENTRY(HnnInstructionNode, instructionEntry)
REGISTER_PALETTE_ENTRY(HnnActionNode, actionEntry)
REGISTER_PALETTE_ENTRY(HnnPositionMapNode, positionMapEntry)
REGISTER_PALETTE_ENTRY(HnnDestinationMapNode, destinationMapEntry)
REGISTER_PALETTE_ENTRY(HnnInstructorNode, instructorEntry)
REGISTER_PALETTE_ENTRY(HnnSumNode, sumEntry)
REGISTER_PALETTE_ENTRY(HnnActionInstructorNode, actionInstructorEntry)
