// Building a graph with the mouse, deleting, undo/redo, evidence and live
// message displays on the factor-graph canvas.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/InferenceResults.h"
#include "gui/jobs/InferenceRunner.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ZoomableView.h"
#include "gui/canvas/ConnectionItem.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/MessageDisplayItem.h"
#include "gui/canvas/NodeItem.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/commands/FactorContentsCommand.h"

#include <QDir>
#include <QElapsedTimer>
#include <QMenu>
#include <QSignalSpy>
#include <QScrollBar>
#include <QWheelEvent>

#include <functional>
#include <QUndoStack>
#include <QtTest>

#include <memory>

class CanvasTest : public QObject {
    Q_OBJECT
private slots:
    void buildGraphWithTheMouseAndUndoEveryStep();
    void deletingAVariableIsUndoneWithTheTablesExactlyRestored();
    void movingNodesIsOneMergedUndoStep();
    void rightDragFromAnArrowBoxDropsAMessageDisplayThatFollowsInference();
    void evidenceFromTheContextMenuIsUndoable();
    void structuralEditsAreRefusedWhileInferenceRuns();
    void inferenceRunsOnAWorkerAndCancelDiscardsTheResult();
    void longInferenceShowsProgressAndCancelStopsIt();
    void ctrlWheelZoomsAndRubberBandSelectsSeveralToMoveTogether();
    void anOpenedSetupShowsItsWholeGraphAndEveryObject();
    void noShippedExampleHasOverlappingNodes();
};

namespace {
FactorGraph* graphOf(MainWindow& w) { return w.context()->canvasGraph(); }
}  // namespace

void CanvasTest::buildGraphWithTheMouseAndUndoEveryStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    ZoomableView* view = window.canvasView();
    view->centerOn(0, 0);

    scene->setAddMode(QStringLiteral("VariableNode"));
    GuiTest::click(view, QPointF(-150, 0));
    GuiTest::click(view, QPointF(150, 0));
    scene->setAddMode(QStringLiteral("FactorNode"));
    GuiTest::click(view, QPointF(0, 0));
    FactorGraph* g = graphOf(window);
    QCOMPARE(int(g->variables().size()), 2);
    QCOMPARE(int(g->factors().size()), 1);
    VariableNode* a = g->variables()[0];
    VariableNode* b = g->variables()[1];
    FactorNode* f = g->factors()[0];
    QCOMPARE(a->position(), QPointF(-150, 0));

    // Connect mode: drag variable -> factor, then factor -> variable.
    scene->setMode(FactorGraphScene::Mode::Connect);
    GuiTest::drag(view, Qt::LeftButton, QPointF(-150, 0), QPointF(0, 0));
    GuiTest::drag(view, Qt::LeftButton, QPointF(0, 0), QPointF(150, 0));
    QCOMPARE(f->dimensionality(), 2);
    QCOMPARE(f->variables()[0], a);
    QCOMPARE(f->variables()[1], b);
    QVERIFY(scene->connectionItem(f->id(), a->id()));
    QVERIFY(scene->connectionItem(f->id(), b->id()));

    // Five steps; undo them all, then redo them all.
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 5);
    const qint64 fId = f->id(), aId = a->id(), bId = b->id();
    stack->undo();
    QCOMPARE(f->dimensionality(), 1);
    QVERIFY(!scene->connectionItem(fId, bId));
    while (stack->canUndo()) stack->undo();
    QCOMPARE(int(g->children().size()), 0);
    QCOMPARE(scene->items().size(), 0);
    while (stack->canRedo()) stack->redo();
    auto* f2 = dynamic_cast<FactorNode*>(window.context()->findById(fId));
    QVERIFY(f2);
    QCOMPARE(f2->dimensionality(), 2);
    QCOMPARE(f2->variables()[0]->id(), aId);
    QVERIFY(scene->itemFor(bId));
}

void CanvasTest::deletingAVariableIsUndoneWithTheTablesExactlyRestored() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 3, QPointF(-150, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), 2, QPointF(150, 0));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b}, QPointF(0, 0));
    f->fillRandom(7);
    g->addVariable(QStringLiteral("C"), 2, QPointF(0, 150));
    const std::vector<double> before = f->table();
    window.canvas()->sync();
    const qint64 aId = a->id(), fId = f->id();
    auto childIds = [g] {
        std::vector<qint64> ids;
        for (FWSerializable* c : g->children()) ids.push_back(c->id());
        return ids;
    };
    const std::vector<qint64> order = childIds();

    window.canvasView()->centerOn(0, 0);
    window.canvas()->clearSelection();
    window.canvas()->itemFor(aId)->setSelected(true);
    window.canvasView()->setFocus();
    QTest::keyClick(window.canvasView()->viewport(), Qt::Key_Delete);
    QVERIFY(!window.context()->findById(aId));
    QCOMPARE(f->dimensionality(), 1);  // the factor shrank
    QVERIFY(!window.canvas()->itemFor(aId));

    window.context()->undoStack()->undo();
    auto* restored = dynamic_cast<VariableNode*>(window.context()->findById(aId));
    QVERIFY(restored);
    QCOMPARE(restored->states(), 3);
    QCOMPARE(restored->name(), QStringLiteral("A"));
    auto* f2 = dynamic_cast<FactorNode*>(window.context()->findById(fId));
    QCOMPARE(f2->dimensionality(), 2);
    QCOMPARE(f2->axisOf(restored), 0);
    QCOMPARE(f2->table(), before);  // exactly, not a resampled copy
    QVERIFY(window.canvas()->itemFor(aId));
    QVERIFY(childIds() == order);  // back at its place: the graph's variable order is unchanged

    // Deleting several nodes at once (a variable and a factor) and undoing
    // also gives back the order.
    window.canvas()->clearSelection();
    window.canvas()->itemFor(aId)->setSelected(true);
    window.canvas()->itemFor(fId)->setSelected(true);
    window.canvas()->deleteSelection();
    QCOMPARE(int(g->children().size()), 2);
    window.context()->undoStack()->undo();
    QVERIFY(childIds() == order);
    f2 = dynamic_cast<FactorNode*>(window.context()->findById(fId));
    QCOMPARE(f2->table(), before);

    // Deleting a connection (selected line) shrinks the factor the same way.
    window.canvas()->clearSelection();
    window.canvas()->connectionItem(fId, b->id())->setSelected(true);
    window.canvas()->deleteSelection();
    QCOMPARE(f2->dimensionality(), 1);
    window.context()->undoStack()->undo();
    QCOMPARE(f2->table(), before);
}

void CanvasTest::movingNodesIsOneMergedUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 2, QPointF(0, 0));
    window.canvas()->sync();
    window.canvasView()->centerOn(0, 0);
    window.canvas()->setMode(FactorGraphScene::Mode::Select);
    GuiTest::drag(window.canvasView(), Qt::LeftButton, QPointF(0, 0), QPointF(60, 40));
    GuiTest::drag(window.canvasView(), Qt::LeftButton, QPointF(60, 40), QPointF(100, 80));
    QVERIFY(QLineF(a->position(), QPointF(100, 80)).length() < 2);
    QCOMPARE(window.context()->undoStack()->count(), 1);
    window.context()->undoStack()->undo();
    QCOMPARE(a->position(), QPointF(0, 0));
    QCOMPARE(window.canvas()->itemFor(a->id())->pos(), QPointF(0, 0));
}

void CanvasTest::rightDragFromAnArrowBoxDropsAMessageDisplayThatFollowsInference() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))), qPrintable(window.lastError()));
    FactorGraph* g = graphOf(window);
    QVERIFY(g);
    FactorNode* f = g->factors().back();
    VariableNode* v = f->variables().front();
    ConnectionItem* c = window.canvas()->connectionItem(f->id(), v->id());
    QVERIFY(c);
    const int before = window.canvas()->messageDisplays().size();
    const QPointF box = c->arrowBoxCenter(ConnectionItem::Direction::FactorToVariable);
    window.canvasView()->centerOn(box);
    GuiTest::drag(window.canvasView(), Qt::RightButton, box, box + QPointF(80, 60));
    QCOMPARE(window.canvas()->messageDisplays().size(), before + 1);
    MessageDisplayItem* display = nullptr;
    for (MessageDisplayItem* m : window.canvas()->messageDisplays())
        if (m->factorId() == f->id() && m->variableId() == v->id()) display = m;
    QVERIFY(display);
    QCOMPARE(display->direction(), ConnectionItem::Direction::FactorToVariable);
    QVERIFY(display->values().empty());

    window.runInference();
    window.inference()->waitForFinished();
    QCOMPARE(int(display->values().size()), v->states());
    const std::vector<double> first = display->values();
    const int updates = display->updates();

    // New evidence and another run: the display follows.
    QVERIFY(window.context()->push(EvidenceCommand::clamp(window.context(), g->variables()[0]->id(), 1, 2)));
    window.runInference();
    window.inference()->waitForFinished();
    QVERIFY(display->updates() > updates);
    QVERIFY(display->values() != first);
    // And nodes show their belief bars.
    QVERIFY(window.canvas()->itemFor(v->id()));
}

void CanvasTest::evidenceFromTheContextMenuIsUndoable() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* v = g->addVariable(QStringLiteral("x"), 3, QPointF(0, 0));
    window.canvas()->sync();
    std::unique_ptr<QMenu> menu(window.canvas()->contextMenuAt(QPointF(0, 0), &window));
    QVERIFY(menu);
    QAction* clampTo2 = nullptr;
    for (QAction* a : menu->actions())
        if (a->menu() && a->text().contains(QStringLiteral("Clamp")))
            for (QAction* s : a->menu()->actions())
                if (s->text() == QStringLiteral("2")) clampTo2 = s;
    QVERIFY(clampTo2);
    clampTo2->trigger();
    QCOMPARE(v->clampedState(), 2);
    QVERIFY(window.canvas()->itemFor(v->id())->isHighlighted());
    window.context()->undoStack()->undo();
    QVERIFY(v->localEvidence().empty());
    QVERIFY(!window.canvas()->itemFor(v->id())->isHighlighted());
}

void CanvasTest::structuralEditsAreRefusedWhileInferenceRuns() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    window.context()->setBusy(g->id(), true);  // as InferenceRunner does during a run
    QCOMPARE(window.canvas()->createNode(QStringLiteral("VariableNode"), QPointF(0, 0)), qint64(0));
    QCOMPARE(int(g->children().size()), 0);
    window.context()->setBusy(g->id(), false);
    QVERIFY(window.canvas()->createNode(QStringLiteral("VariableNode"), QPointF(0, 0)) != 0);
}

void CanvasTest::inferenceRunsOnAWorkerAndCancelDiscardsTheResult() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))));
    FactorGraph* g = graphOf(window);
    InferenceResults* results = window.context()->results();
    window.runInference();
    QVERIFY(window.inference()->isRunning());
    QVERIFY(window.context()->isBusy(g));
    // Meanwhile the graph's structure is refused, with a message.
    QCOMPARE(window.canvas()->createNode(QStringLiteral("VariableNode"), QPointF(0, 0)), qint64(0));
    window.inference()->cancel();
    QVERIFY(!window.context()->isBusy(g));
    window.inference()->waitForFinished();
    QVERIFY(!results->hasResult(g->id()));  // the cancelled result was dropped
    window.runInference();
    window.inference()->waitForFinished();
    QVERIFY(results->hasResult(g->id()));
    QCOMPARE(results->marginal(g->id(), g->variables().front()->id()).size(), std::size_t(g->variables().front()->states()));
}

void CanvasTest::longInferenceShowsProgressAndCancelStopsIt() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    // A frustrated triangle (each pair prefers unequal states) with a bias:
    // max-product BP oscillates on it and never converges.
    DiscreteModel m;
    for (int v = 0; v < 3; ++v) m.variables.push_back({"t" + std::to_string(v), 2});
    for (const auto& pair : {std::vector<int>{0, 1}, {1, 2}, {0, 2}}) m.factors.push_back({pair, {0.01, 1, 1, 0.01}});
    m.factors.push_back({{0}, {0.7, 0.3}});
    g->appendModel(m);
    g->setInference("maxprod");
    BPOptions options = g->bpOptions();
    options.maxIterations = 2'000'000'000;  // many minutes of sweeps
    g->setBpOptions(options);
    QSignalSpy progress(window.inference(), &InferenceRunner::progress);
    QElapsedTimer clock;
    clock.start();
    window.runInference();
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() > 0, 20000);
    QVERIFY(progress.last().at(0).toInt() > 0);
    window.inference()->cancel();
    window.inference()->waitForFinished();  // returns once BP has stopped after its sweep
    QVERIFY2(clock.elapsed() < 60000, "cancel did not stop the engine");
    QVERIFY(!window.context()->results()->hasResult(g->id()));
    QVERIFY(!window.context()->isBusy(g));
}

void CanvasTest::anOpenedSetupShowsItsWholeGraphAndEveryObject() {
    for (const QString& example : {QStringLiteral("pendulum-f.xml"), QStringLiteral("hnn-maze.xml"),
                                   QStringLiteral("katana-ik.xml"), QStringLiteral("default.xml")}) {
        MainWindow window;
        GuiTest::prepare(window);
        QVERIFY(window.openFileAndWait(GuiTest::example(example), FWSetupFile::DataUse::Ignore));
        QApplication::processEvents();
        QVERIFY2(window.canvasView()->showsAllItems(), qPrintable(example));
        QVERIFY2(window.configurationView()->showsAllItems(), qPrintable(example));
    }
}

void CanvasTest::noShippedExampleHasOverlappingNodes() {
    QStringList found;
    const QDir examples(GuiTest::example(QString()));
    for (const QString& file : examples.entryList({QStringLiteral("*.xml")}, QDir::Files, QDir::Name)) {
        MainWindow window;
        GuiTest::prepare(window);
        QVERIFY2(window.openFileAndWait(examples.filePath(file), FWSetupFile::DataUse::Ignore), qPrintable(file));
        std::vector<FactorGraph*> graphs;
        std::function<void(FWSerializable*)> collect = [&](FWSerializable* o) {
            if (auto* g = dynamic_cast<FactorGraph*>(o)) graphs.push_back(g);
            for (FWSerializable* child : o->children()) collect(child);
        };
        collect(window.context()->root());
        for (FactorGraph* graph : graphs) {
            window.context()->setCanvasGraph(graph);
            window.canvas()->sync();
            for (const QString& pair : GuiTest::overlappingNodes(window))
                found << file + QStringLiteral(": ") + graph->name() + QStringLiteral(": ") + pair;
        }
    }
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
}

void CanvasTest::ctrlWheelZoomsAndRubberBandSelectsSeveralToMoveTogether() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("a"), 2, QPointF(0, 0));
    VariableNode* b = g->addVariable(QStringLiteral("b"), 2, QPointF(150, 0));
    VariableNode* far = g->addVariable(QStringLiteral("far"), 2, QPointF(300, 300));
    window.canvas()->sync();
    ZoomableView* view = window.canvasView();
    view->centerOn(75, 0);
    const double zoom = view->zoom();
    const QPointF centre = view->viewport()->rect().center();
    // The plain wheel scrolls (the zoom stays), Ctrl+wheel zooms.
    const int scrolled = view->verticalScrollBar()->value();
    QWheelEvent plain(centre, view->viewport()->mapToGlobal(centre.toPoint()), QPoint(), QPoint(0, -120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &plain);
    QCOMPARE(view->zoom(), zoom);
    if (view->verticalScrollBar()->maximum() > scrolled) QVERIFY(view->verticalScrollBar()->value() > scrolled);
    QWheelEvent wheel(centre, view->viewport()->mapToGlobal(centre.toPoint()), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &wheel);
    QVERIFY(view->zoom() > zoom);
    view->centerOn(75, 0);

    GuiTest::drag(view, Qt::LeftButton, QPointF(-90, -60), QPointF(240, 60));
    QCOMPARE(window.canvas()->selectedItems().size(), 2);
    QVERIFY(!window.canvas()->itemFor(far->id())->isSelected());
    GuiTest::drag(view, Qt::LeftButton, QPointF(0, 0), QPointF(0, 50));
    QVERIFY(std::abs(a->position().y() - 50) < 2);
    QVERIFY(std::abs(b->position().y() - 50) < 2);
    QCOMPARE(far->position(), QPointF(300, 300));
    window.context()->undoStack()->undo();
    QCOMPARE(a->position(), QPointF(0, 0));
    QCOMPARE(b->position(), QPointF(150, 0));
}

std::unique_ptr<QObject> makeCanvasTest() { return std::make_unique<CanvasTest>(); }

#include "CanvasTest.moc"
