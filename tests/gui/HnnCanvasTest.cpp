// A hierarchical navigation network on the canvas: the builder's graph,
// saved and opened, gets the HNN node looks, and a message display on the
// edge G -> A shows the network's action message after inference.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnGraphBuilder.h"
#include "factorgraph/hnn/HnnNetwork.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/MessageDisplayItem.h"
#include "gui/canvas/NodeItem.h"
#include "gui/jobs/InferenceRunner.h"

#include <QTemporaryDir>
#include <QtTest>

#include <memory>
#include <numeric>

class HnnCanvasTest : public QObject {
    Q_OBJECT
private slots:
    void aBuiltNetworkOpensWithItsLooksAndShowsTheActionMessage();
    void hnnFactorsAddedByHandConnectInTheirAxisOrder();
};

namespace {

// The registered item class of a node type, by the look it draws.
struct Look {
    NodeShape shape;
    bool blue;  // else green
};

Look expectedLook(const FWSerializable* node) {
    if (dynamic_cast<const VariableNode*>(node)) return {NodeShape::Ellipse, true};
    return {NodeShape::Rectangle, false};
}

}  // namespace

void HnnCanvasTest::aBuiltNetworkOpensWithItsLooksAndShowsTheActionMessage() {
    // A setup with a trained-looking network, saved to disk.
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("hnn"), &root);
    buildHnnGraph(*graph, 9, 4, {9, 4, 2});
    {
        HnnGraphBinding b(*graph);
        std::uint64_t seed = 5;
        for (int h = -1; h + 1 < b.levelCount(); ++h) {
            b.positionMap(h)->fillRandom(seed++);
            b.destinationMap(h)->fillRandom(seed++);
        }
        for (int h = 0; h + 1 < b.levelCount(); ++h) b.instructor(h)->fillRandom(seed++);
        b.actionInstructor()->fillRandom(seed++);
        b.setPositionAndDestination(1, 6);
    }
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("hnn.xml"));
    FWSetupFile::save(root, path, FWSetupFile::dataPathFor(path));

    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(path), qPrintable(window.lastError()));
    FactorGraph* g = window.context()->canvasGraph();
    QVERIFY(g);
    FactorGraphScene* scene = window.canvas();
    int checked = 0;
    for (FWSerializable* child : g->children()) {
        NodeItem* item = scene->itemFor(child->id());
        QVERIFY2(item, qPrintable(child->name()));
        // The class registered for the type, not the built-in looks.
        QVERIFY2(!dynamic_cast<VariableNodeItem*>(item) && !dynamic_cast<FactorNodeItem*>(item),
                 qPrintable(child->name()));
        const Look look = expectedLook(child);
        QCOMPARE(item->style().shape, look.shape);
        const QColor fill = item->style().fill;
        if (look.blue)
            QVERIFY2(fill.blue() > fill.red() && fill.blue() > fill.green(), qPrintable(child->name()));
        else
            QVERIFY2(fill.green() > fill.red() && fill.green() > fill.blue(), qPrintable(child->name()));
        QCOMPARE(item->showsBelief(), look.blue);
        ++checked;
    }
    QCOMPARE(checked, int(g->children().size()));

    HnnGraphBinding b(*g);
    QCOMPARE(scene->itemFor(b.instructor(1)->id())->detail(), QStringLiteral("level 1"));
    QCOMPARE(scene->itemFor(b.position(1)->id())->detail(), QStringLiteral("level 1, 4 states"));
    QCOMPARE(scene->itemFor(b.position(-1)->id())->detail(), QStringLiteral("level -1, state 1"));
    QVERIFY(scene->itemFor(b.position(-1)->id())->isHighlighted());
    QCOMPARE(scene->itemFor(b.action()->id())->detail(), QStringLiteral("4 actions"));
    QCOMPARE(scene->itemFor(b.actionInstructor()->id())->detail(), QStringLiteral("actions"));
    QCOMPARE(scene->itemFor(b.sum(0)->id())->name(), QStringLiteral("+(0)"));

    // A message display on G -> A, filled by the next inference.
    MessageDisplayItem* display = scene->addMessageDisplay(b.actionInstructor()->id(), b.action()->id(),
                                                           MessageDisplayItem::Direction::FactorToVariable,
                                                           QPointF(300, 400));
    QVERIFY(display);
    QVERIFY(display->values().empty());
    window.runInference();
    window.inference()->waitForFinished();
    QCOMPARE(int(display->values().size()), 4);
    HnnNetwork::Messages m;
    HnnNetwork network = b.compile();
    network.setRelativeCutoff(0);  // every term, as BP's node rules
    network.propagate(1, 6, m);
    const double sum = std::accumulate(m.a.begin(), m.a.end(), 0.0);
    const double shown = std::accumulate(display->values().begin(), display->values().end(), 0.0);
    for (std::size_t k = 0; k < 4; ++k) QVERIFY(std::abs(display->values()[k] / shown - m.a[k] / sum) < 1e-9);
}

void HnnCanvasTest::hnnFactorsAddedByHandConnectInTheirAxisOrder() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    FactorGraph* g = window.context()->canvasGraph();
    QVERIFY(g);
    // The HNN types are in the palette, after the built-in ones.
    QStringList types;
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette()) types << e.type;
    QVERIFY(types.indexOf(QStringLiteral("HnnSumNode")) > types.indexOf(QStringLiteral("FactorNode")));
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette())
        if (e.type.startsWith(QLatin1String("Hnn"))) QVERIFY2(e.shortcut.isEmpty(), qPrintable(e.type));

    const qint64 p0 = scene->createNode(QStringLiteral("HnnPositionNode"), QPointF(0, 0));
    const qint64 p1 = scene->createNode(QStringLiteral("HnnPositionNode"), QPointF(0, -300));
    QCOMPARE(window.context()->findById(p0)->name(), QStringLiteral("P1"));
    auto* upper = dynamic_cast<HnnPositionNode*>(window.context()->findById(p1));
    QVERIFY(upper);
    upper->setLevel(1);
    // Selected lower level first: the map still puts its output (level 1) first.
    scene->itemFor(p0)->setSelected(true);
    scene->itemFor(p1)->setSelected(true);
    const qint64 v = scene->createNode(QStringLiteral("HnnPositionMapNode"), QPointF(0, -150));
    auto* map = dynamic_cast<HnnPositionMapNode*>(window.context()->findById(v));
    QVERIFY(map);
    QCOMPARE(map->name(), QStringLiteral("V1"));
    QCOMPARE(map->dimensionality(), 2);
    QCOMPARE(map->variables()[0]->id(), p1);
    QCOMPARE(map->variables()[1]->id(), p0);
    QCOMPARE(map->level(), 0);
    QVERIFY(map->messageRule() != nullptr);
    QVERIFY(scene->connectionItem(v, p0));
    QVERIFY(dynamic_cast<NodeItem*>(scene->itemFor(v)));
    QCOMPARE(scene->itemFor(v)->style().shape, NodeShape::Rectangle);

    // The + node: S, D, g whatever the selection's order.
    scene->clearSelection();
    const qint64 gNode = scene->createNode(QStringLiteral("HnnInstructionNode"), QPointF(200, -150));
    const qint64 dNode = scene->createNode(QStringLiteral("HnnDestinationNode"), QPointF(400, 0));
    const qint64 sNode = scene->createNode(QStringLiteral("HnnSubgoalNode"), QPointF(200, 0));
    QCOMPARE(window.context()->findById(gNode)->name(), QStringLiteral("g1"));
    for (qint64 id : {gNode, dNode, sNode}) scene->itemFor(id)->setSelected(true);
    const qint64 plus = scene->createNode(QStringLiteral("HnnSumNode"), QPointF(300, 0));
    auto* sum = dynamic_cast<HnnSumNode*>(window.context()->findById(plus));
    QVERIFY(sum);
    QCOMPARE(sum->name(), QStringLiteral("+1"));
    QCOMPARE(sum->dimensionality(), 3);
    QCOMPARE(sum->variables()[0]->id(), sNode);
    QCOMPARE(sum->variables()[1]->id(), dNode);
    QCOMPARE(sum->variables()[2]->id(), gNode);
    QCOMPARE(scene->itemFor(plus)->detail(), QStringLiteral("level 0"));
}

std::unique_ptr<QObject> makeHnnCanvasTest() { return std::make_unique<HnnCanvasTest>(); }

#include "HnnCanvasTest.moc"
