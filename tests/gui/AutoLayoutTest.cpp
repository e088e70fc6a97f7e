// Edit -> Auto layout: Graphviz places every node, no two overlap, one undo
// step; the engine follows the graph's structure; Graphviz stays quiet.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/Node.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ZoomableView.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/GraphLayout.h"
#include "gui/canvas/NodeItem.h"

#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QTemporaryFile>
#include <QUndoStack>
#include <QtTest>

#include <map>
#include <unistd.h>

class AutoLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void layingOutTheGridIsOneUndoStepWithoutOverlaps();
    void theEngineFollowsTheStructure();
    void aForestIsLaidOutInLayersWithoutOverlaps();
    void graphvizWritesNothingToStandardError();
};

namespace {
std::map<qint64, QPointF> positionsOf(FactorGraph* graph) {
    std::map<qint64, QPointF> positions;
    for (FWSerializable* child : graph->children())
        if (auto* node = dynamic_cast<Node*>(child)) positions[node->id()] = node->position();
    return positions;
}

QAction* editAction(MainWindow& window, const QString& name) {
    auto* action = window.findChild<QAction*>(name);
    if (!action) return nullptr;
    for (QAction* menu : window.menuBar()->actions())
        if (menu->menu() && menu->text().remove(QLatin1Char('&')) == QLatin1String("Edit") &&
            menu->menu()->actions().contains(action))
            return action;
    return nullptr;
}

GraphLayout::Input chain(int nodes) {
    GraphLayout::Input input;
    input.sizes.assign(static_cast<std::size_t>(nodes), QSizeF(80, 40));
    for (int i = 0; i + 1 < nodes; ++i) input.edges.emplace_back(i, i + 1);
    return input;
}
}  // namespace

void AutoLayoutTest::layingOutTheGridIsOneUndoStepWithoutOverlaps() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))));
    FactorGraph* graph = window.context()->canvasGraph();
    QVERIFY(graph);
    const std::map<qint64, QPointF> before = positionsOf(graph);
    QCOMPARE(before.size(), std::size_t(16 + 16 + 24));  // variables, unary and pairwise factors
    QAction* layout = editAction(window, QStringLiteral("autoLayout"));
    QVERIFY2(layout, "no Auto layout action in the Edit menu");
    QVERIFY(!layout->shortcut().isEmpty());
    QUndoStack* stack = window.context()->undoStack();
    const int steps = stack->count();

    layout->trigger();
    QCOMPARE(stack->count(), steps + 1);
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("with neato")),
             qPrintable(window.statusBar()->currentMessage()));
    const std::map<qint64, QPointF> after = positionsOf(graph);
    int moved = 0;
    for (const auto& [id, at] : after) moved += at != before.at(id) ? 1 : 0;
    QCOMPARE(moved, int(after.size()));
    const QStringList overlaps = GuiTest::overlappingNodes(window);
    QVERIFY2(overlaps.isEmpty(), qPrintable(overlaps.join(QStringLiteral(", "))));
    // The items follow the model.
    for (const auto& [id, at] : after) QCOMPARE(window.canvas()->itemFor(id)->pos(), at);

    // A drag afterwards stays a step of its own.
    NodeItem* first = window.canvas()->itemFor(after.begin()->first);
    GuiTest::drag(window.canvasView(), Qt::LeftButton, first->pos(), first->pos() + QPointF(30, 0));
    QCOMPARE(stack->count(), steps + 2);
    window.context()->undo();
    QVERIFY(positionsOf(graph) == after);

    window.context()->undo();
    QVERIFY(positionsOf(graph) == before);
    for (const auto& [id, at] : before) QCOMPARE(window.canvas()->itemFor(id)->pos(), at);
    window.context()->redo();
    QVERIFY(positionsOf(graph) == after);
}

void AutoLayoutTest::theEngineFollowsTheStructure() {
    QVERIFY(GraphLayout::isForest(chain(7)));
    QCOMPARE(GraphLayout::engineFor(chain(7)), GraphLayout::Engine::Dot);
    GraphLayout::Input ring = chain(6);
    ring.edges.emplace_back(5, 0);
    QVERIFY(!GraphLayout::isForest(ring));
    QCOMPARE(GraphLayout::engineFor(ring), GraphLayout::Engine::Neato);
    // Two separate trees are still a forest.
    GraphLayout::Input two = chain(4);
    two.sizes.resize(8, QSizeF(80, 40));
    two.edges.emplace_back(4, 5);
    two.edges.emplace_back(5, 6);
    QCOMPARE(GraphLayout::engineFor(two), GraphLayout::Engine::Dot);
    GraphLayout::Input large = chain(GraphLayout::sfdpAbove + 1);
    large.edges.emplace_back(GraphLayout::sfdpAbove, 0);
    QCOMPARE(GraphLayout::engineFor(large), GraphLayout::Engine::Sfdp);
    // Every engine places every node apart, boxes included.
    for (GraphLayout::Engine engine : {GraphLayout::Engine::Dot, GraphLayout::Engine::Neato, GraphLayout::Engine::Sfdp}) {
        const GraphLayout::Input input = engine == GraphLayout::Engine::Dot ? chain(9) : ring;
        const std::vector<QPointF> at = GraphLayout::layOut(input, engine);
        QCOMPARE(at.size(), input.sizes.size());
        for (std::size_t i = 0; i < at.size(); ++i)
            for (std::size_t j = i + 1; j < at.size(); ++j) {
                const QRectF a(at[i] - QPointF(40, 20), QSizeF(80, 40)), b(at[j] - QPointF(40, 20), QSizeF(80, 40));
                QVERIFY2(!a.intersects(b), qPrintable(GraphLayout::engineName(engine)));
            }
    }
}

void AutoLayoutTest::aForestIsLaidOutInLayersWithoutOverlaps() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* graph = window.context()->canvasGraph();
    QVERIFY(graph);
    // A chain x0 - f0 - x1 - f1 - ... - x5 with a side branch at x2, all
    // piled up on one point.
    std::vector<VariableNode*> x;
    for (int i = 0; i < 6; ++i) x.push_back(graph->addVariable(QStringLiteral("x%1").arg(i), 2));
    std::vector<FactorNode*> f;
    for (int i = 0; i + 1 < 6; ++i) f.push_back(graph->addFactor(QStringLiteral("f%1").arg(i), {x[i], x[i + 1]}));
    f.push_back(graph->addFactor(QStringLiteral("side"), {x[2]}));
    graph->contentsChanged();
    window.canvas()->sync();
    QVERIFY(!GuiTest::overlappingNodes(window).isEmpty());

    QVERIFY(window.autoLayout());
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("with dot")),
             qPrintable(window.statusBar()->currentMessage()));
    const QStringList overlaps = GuiTest::overlappingNodes(window);
    QVERIFY2(overlaps.isEmpty(), qPrintable(overlaps.join(QStringLiteral(", "))));
    // Layers: a factor and its variables never share a rank.
    for (FactorNode* factor : f)
        for (VariableNode* v : factor->variables()) QVERIFY(factor->position().y() != v->position().y());
}

void AutoLayoutTest::graphvizWritesNothingToStandardError() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))));
    QTemporaryFile captured;
    QVERIFY(captured.open());
    fflush(stderr);
    const int saved = dup(STDERR_FILENO);
    QVERIFY(saved >= 0);
    QVERIFY(dup2(captured.handle(), STDERR_FILENO) >= 0);
    const bool ok = window.autoLayout() && window.autoLayout();
    fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    QVERIFY(ok);
    captured.seek(0);
    const QByteArray written = captured.readAll();
    QVERIFY2(written.isEmpty(), written.constData());
}

std::unique_ptr<QObject> makeAutoLayoutTest() { return std::make_unique<AutoLayoutTest>(); }

#include "AutoLayoutTest.moc"
