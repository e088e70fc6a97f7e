// 10^4 changes per second must not freeze the window: a change only marks a
// view, and the view repaints once per coalescing interval. Counted, not
// timed, so that a loaded machine cannot fail it.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/canvas/ConnectionItem.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/NodeItem.h"
#include "gui/commands/ConnectCommand.h"
#include "gui/commands/FactorContentsCommand.h"

#include <QtTest>

#include <memory>

class CoalescingTest : public QObject {
    Q_OBJECT
private slots:
    void tenThousandChangesInATightLoopGiveOneRepaint();
    void aTrainingRunRepaintsOncePerIntervalNotPerChange();
    void aStormOfTypedChangesIsOneDeliveryCarryingAllOfThem();
    void tooManyTypedChangesCollapseIntoEverythingChanged();
    void addingOneNodeToALargeCanvasCreatesOneItemAndLeavesTheRest();
    void connectionsAndTableEditsTouchOnlyTheirItems();
};

void CoalescingTest::tenThousandChangesInATightLoopGiveOneRepaint() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* a = g->addVariable(QStringLiteral("a"), 4);
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a});
    QVERIFY(window.openVisualizer(f, QStringLiteral("contents")));
    BasicSerializableVisualizer* v = window.visualizers().first();
    QApplication::processEvents();
    const int before = v->deliveries();
    for (int i = 0; i < 10000; ++i) f->contentsChanged();
    // Nothing is delivered while the changes come: each only marks the view.
    QCOMPARE(v->deliveries(), before);
    // The armed timer delivers them once, however long the machine takes.
    QTRY_COMPARE(v->deliveries() - before, 1);
    QApplication::processEvents();
    QCOMPARE(v->deliveries() - before, 1);
}

void CoalescingTest::aTrainingRunRepaintsOncePerIntervalNotPerChange() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* a = g->addVariable(QStringLiteral("a"), 6);
    VariableNode* b = g->addVariable(QStringLiteral("b"), 6);
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b});
    QVERIFY(window.openVisualizer(f, QStringLiteral("contents")));
    QVERIFY(window.openVisualizer(a, QStringLiteral("belief")));
    BasicSerializableVisualizer* contents = window.visualizers().first();
    auto* coalescer = contents->findChild<ChangeCoalescer*>();
    QVERIFY(coalescer);
    QApplication::processEvents();
    const int before = contents->deliveries();

    // A "training run" of 100 batches of 100 table changes, each batch one
    // coalescing interval. The interval's end is played by flush() — what
    // the coalescer's timer does — so that the test counts deliveries
    // instead of measuring a loaded machine's clock: exactly one repaint
    // per interval, none per change.
    std::uint64_t seed = 1;
    for (int batch = 0; batch < 100; ++batch) {
        for (int i = 0; i < 100; ++i) f->fillRandom(seed++);  // each one is a contentsChanged
        QCOMPARE(contents->deliveries() - before, batch);
        coalescer->flush();
        QCOMPARE(contents->deliveries() - before, batch + 1);
    }
    // Nothing left over.
    coalescer->flush();
    QCOMPARE(contents->deliveries() - before, 100);
}

void CoalescingTest::aStormOfTypedChangesIsOneDeliveryCarryingAllOfThem() {
    FactorGraph g;
    VariableNode* a = g.addVariable(QStringLiteral("a"), 3);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    ChangeCoalescer coalescer;
    coalescer.watch(&g);
    coalescer.watch(f);
    std::vector<ChangeCoalescer::Batch> batches;
    QObject::connect(&coalescer, &ChangeCoalescer::delivered,
                     [&](const ChangeCoalescer::Batch& b) { batches.push_back(b); });
    for (int i = 0; i < 1000; ++i) f->fillRandom(static_cast<std::uint64_t>(i));
    VariableNode* b = g.addVariable(QStringLiteral("b"), 2);
    f->connect(b);
    f->contentsChanged();
    QVERIFY(batches.empty());  // nothing until the interval ends
    coalescer.flush();
    QCOMPARE(static_cast<int>(batches.size()), 1);
    QCOMPARE(coalescer.deliveries(), 1);
    const ChangeCoalescer::Batch& batch = batches.front();
    QVERIFY(!batch.everything);
    QCOMPARE(static_cast<int>(batch.changes.size()), 1002);
    int data = 0;
    for (std::size_t i = 0; i < 1000; ++i) data += batch.changes[i].kind == FWChange::Kind::DataChanged;
    QCOMPARE(data, 1000);
    QVERIFY(batch.changes[1000].kind == FWChange::Kind::ChildAdded);
    QCOMPARE(batch.changes[1000].object, static_cast<FWSerializable*>(&g));
    QCOMPARE(batch.changes[1000].otherId, b->id());
    QVERIFY(batch.changes[1001].kind == FWChange::Kind::LinkChanged);
    QCOMPARE(batch.changes[1001].otherId, b->id());
    QCOMPARE(batch.untyped, QList<FWSerializable*>{f});
    QCOMPARE(batch.objects.size(), 2);
    // Nothing left over.
    coalescer.flush();
    QCOMPARE(static_cast<int>(batches.size()), 1);
}

void CoalescingTest::tooManyTypedChangesCollapseIntoEverythingChanged() {
    FactorGraph g;
    VariableNode* a = g.addVariable(QStringLiteral("a"), 2);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    ChangeCoalescer coalescer;
    coalescer.watch(f);
    std::vector<ChangeCoalescer::Batch> batches;
    QObject::connect(&coalescer, &ChangeCoalescer::delivered,
                     [&](const ChangeCoalescer::Batch& b) { batches.push_back(b); });
    for (std::size_t i = 0; i < ChangeCoalescer::maxTypedChanges + 10; ++i) f->fillUniform();
    coalescer.flush();
    QCOMPARE(static_cast<int>(batches.size()), 1);
    QVERIFY(batches[0].everything);
    QVERIFY(batches[0].changes.empty());
    QCOMPARE(batches[0].objects.size(), 1);
    // The next delivery lists again.
    f->fillUniform();
    coalescer.flush();
    QCOMPARE(static_cast<int>(batches.size()), 2);
    QVERIFY(!batches[1].everything);
    QCOMPARE(static_cast<int>(batches[1].changes.size()), 1);
}

namespace {
// A graph of `n` variables in a chain of pairwise factors.
void buildChain(FactorGraph* g, int n) {
    VariableNode* previous = nullptr;
    for (int i = 0; i < n; ++i) {
        VariableNode* v = g->addVariable(QStringLiteral("v%1").arg(i), 2, QPointF(100.0 * i, 0));
        if (previous) g->addFactor(QStringLiteral("f%1").arg(i), {previous, v}, QPointF(100.0 * i - 50, 80));
        previous = v;
    }
}

// Every node item and connection item of the scene, by address.
QSet<QGraphicsItem*> nodeAndConnectionItems(FactorGraphScene* scene) {
    QSet<QGraphicsItem*> items;
    for (QGraphicsItem* item : scene->items())
        if (dynamic_cast<NodeItem*>(item) || dynamic_cast<ConnectionItem*>(item)) items.insert(item);
    return items;
}
}  // namespace

void CoalescingTest::addingOneNodeToALargeCanvasCreatesOneItemAndLeavesTheRest() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    FactorGraph* g = window.context()->canvasGraph();
    buildChain(g, 300);
    scene->sync();
    const QSet<QGraphicsItem*> before = nodeAndConnectionItems(scene);
    QCOMPARE(before.size(), 300 + 299 + 2 * 299);
    const int syncs = scene->fullSyncs();
    const int created = scene->itemsCreated();

    // A gesture: one undoable node creation.
    const qint64 id = scene->createNode(QStringLiteral("VariableNode"), QPointF(0, 300));
    QVERIFY(id != 0);
    QVERIFY(scene->itemFor(id));
    QCOMPARE(scene->itemsCreated() - created, 1);
    QCOMPARE(scene->fullSyncs(), syncs);
    QSet<QGraphicsItem*> after = nodeAndConnectionItems(scene);
    QCOMPARE(after.size(), before.size() + 1);
    after.remove(scene->itemFor(id));
    QCOMPARE(after, before);  // the others are the same items

    // Undo removes that item only; redo brings one back.
    window.context()->undoStack()->undo();
    QVERIFY(!scene->itemFor(id));
    QCOMPARE(nodeAndConnectionItems(scene), before);
    window.context()->undoStack()->redo();
    QVERIFY(scene->itemFor(id));
    QCOMPARE(scene->itemsCreated() - created, 2);

    // A node added from code (not a command) arrives with the coalesced delivery.
    VariableNode* extra = g->addVariable(QStringLiteral("extra"), 2, QPointF(0, 400));
    QVERIFY(!scene->itemFor(extra->id()));
    QTRY_VERIFY(scene->itemFor(extra->id()));
    QCOMPARE(scene->itemsCreated() - created, 3);
    QCOMPARE(scene->fullSyncs(), syncs);

    // Deleting a node removes its item and its connections only.
    const qint64 middle = g->variableByName(QStringLiteral("v150"))->id();
    scene->clearSelection();
    scene->itemFor(middle)->setSelected(true);
    scene->deleteSelection();
    QVERIFY(!scene->itemFor(middle));
    QCOMPARE(nodeAndConnectionItems(scene).size(), before.size() + 2 - 1 - 2);
    QCOMPARE(scene->itemsCreated() - created, 3);
    QCOMPARE(scene->fullSyncs(), syncs);
}

void CoalescingTest::connectionsAndTableEditsTouchOnlyTheirItems() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    FactorGraph* g = window.context()->canvasGraph();
    buildChain(g, 50);
    VariableNode* lonely = g->addVariable(QStringLiteral("lonely"), 2, QPointF(0, 500));
    scene->sync();
    const int syncs = scene->fullSyncs();
    const int created = scene->itemsCreated();
    auto* f = dynamic_cast<FactorNode*>(g->findByName(QStringLiteral("f10")));
    QVERIFY(f);

    QVERIFY(scene->connectNodes(f->id(), lonely->id()));
    QVERIFY(scene->connectionItem(f->id(), lonely->id()));
    QCOMPARE(scene->itemsCreated() - created, 1);
    window.context()->undoStack()->undo();
    QVERIFY(!scene->connectionItem(f->id(), lonely->id()));

    // A table edit re-reads the factor's item; nothing is created.
    NodeItem* item = scene->itemFor(f->id());
    std::vector<double> table(f->tableSize(), 2.0);
    QVERIFY(window.context()->push(FactorContentsCommand::setTable(window.context(), f->id(), QStringLiteral("fill"), table)));
    QCOMPARE(scene->itemFor(f->id()), item);
    QCOMPARE(scene->itemsCreated() - created, 1);
    QCOMPARE(scene->fullSyncs(), syncs);

    // A rename through the properties path shows at once.
    f->setName(QStringLiteral("renamed"));
    QTRY_COMPARE(scene->itemFor(f->id())->name(), QStringLiteral("renamed"));
    QCOMPARE(scene->fullSyncs(), syncs);

    // An untyped change of the graph itself still rescans.
    g->contentsChanged();
    QTRY_COMPARE(scene->fullSyncs(), syncs + 1);
}

std::unique_ptr<QObject> makeCoalescingTest() { return std::make_unique<CoalescingTest>(); }

#include "CoalescingTest.moc"
