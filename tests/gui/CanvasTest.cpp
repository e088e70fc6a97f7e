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
#include "gui/configuration/ConfigurationScene.h"
#include "gui/dialogs/CreateTrainersDialog.h"
#include "trainers/AbstractTrainer.h"
#include "trainers/GraphTrainer.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/commands/FactorContentsCommand.h"
#include "gui/views/ViewRegistry.h"

#include <QDir>
#include <QAction>
#include <QClipboard>
#include <QComboBox>
#include <QLineEdit>
#include <QListWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QMimeData>
#include <QStatusBar>
#include <QDialogButtonBox>
#include <QLabel>
#include <QMenu>
#include <QRegularExpression>
#include <QStatusBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QSignalSpy>
#include <QScreen>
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
    void openingManyViewsNeverMakesTheWindowTallerThanTheScreen();
    void beliefBarsNeverCoverAnArrowBox();
    void copyAndPasteWithinAGraphKeepsTablesAndInnerConnections();
    void pasteIntoAnotherGraphAndIntoAnotherEditor();
    void cutIsOneUndoStep();
    void pasteRefusesGarbageWithOneLineAndChangesNothing();
    void createTrainersForTheSelectedFactorsInOneStep();
    void messageDisplaysAreUndoableEditsThatStayWithTheirGraph();
    void softEvidenceDialogKeepsRefusedInputForCorrection();
    void inferenceStatusCountsPassesAndSweepsAsTheCliDoes();
    void bpThatDoesNotConvergeSuggestsWhatToTry();
    void errorLinesNameObjectsByNameAndAddTheIdOnlyWhenNamesClash();
    void inferenceErrorsNameTheNodesNotTheEnginesIndices();
    void aNewConnectionBendsAroundANodeInItsWay();
    void draggingAMessageDisplayIsOneUndoStep();
    void undoingANodeDeleteBringsItsMessageDisplaysBack();
};

namespace {
FactorGraph* graphOf(MainWindow& w) { return w.context()->canvasGraph(); }

QAction* editAction(MainWindow& w, const char* name) {
    auto* action = w.findChild<QAction*>(QString::fromLatin1(name));
    if (!action) qWarning("no action %s", name);
    return action;
}

void selectOnCanvas(MainWindow& w, const std::vector<FWSerializable*>& nodes) {
    w.canvas()->clearSelection();
    for (FWSerializable* n : nodes) w.canvas()->itemFor(n->id())->setSelected(true);
}

FWSerializable* childNamed(FactorGraph* g, const QString& name) {
    for (FWSerializable* c : g->children())
        if (c->name() == name) return c;
    return nullptr;
}

// The window's action whose text starts with `prefix` (menus: "&Undo", ...).
QAction* actionStartingWith(MainWindow& w, const QString& prefix) {
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text().startsWith(prefix)) return a;
    return nullptr;
}

// "Edit on the canvas" from the graph's right-click menu in the configuration window.
bool editOnTheCanvas(MainWindow& w, qint64 graphId) {
    std::unique_ptr<QMenu> menu(w.configuration()->contextMenuFor(graphId, &w));
    if (!menu) return false;
    for (QAction* a : menu->actions())
        if (a->text() == QStringLiteral("Edit on the canvas")) {
            a->trigger();
            return true;
        }
    return false;
}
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

void CanvasTest::openingManyViewsNeverMakesTheWindowTallerThanTheScreen() {
    MainWindow window;
    GuiTest::prepare(window);
    const QRect screen = window.screen()->availableGeometry();
    window.resize(std::min(MainWindow::defaultWidth, screen.width()), screen.height() - 40);
    QApplication::processEvents();
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-f.xml")), FWSetupFile::DataUse::Ignore));
    int opened = 0;
    std::function<void(FWSerializable*)> openAll = [&](FWSerializable* o) {
        if (!ViewRegistry::instance().visualizersFor(o).empty() && opened < 10 && window.openVisualizer(o)) ++opened;
        for (FWSerializable* child : o->children()) openAll(child);
    };
    openAll(window.context()->root());
    QVERIFY(opened >= 8);
    QApplication::processEvents();
    QVERIFY2(window.minimumSizeHint().height() <= screen.height(),
             qPrintable(QStringLiteral("%1 > %2").arg(window.minimumSizeHint().height()).arg(screen.height())));
    QVERIFY(window.height() <= screen.height());
}

void CanvasTest::beliefBarsNeverCoverAnArrowBox() {
    for (const QString& example : {QStringLiteral("default.xml"), QStringLiteral("grid-4x4.xml")}) {
        MainWindow window;
        GuiTest::prepare(window);
        QVERIFY(window.openFileAndWait(GuiTest::example(example), FWSetupFile::DataUse::Ignore));
        window.runInference();
        window.inference()->waitForFinished();
        QApplication::processEvents();
        FactorGraph* graph = window.context()->canvasGraph();
        QStringList covered;
        for (FactorNode* f : graph->factors())
            for (VariableNode* v : f->variables()) {
                ConnectionItem* c = window.canvas()->connectionItem(f->id(), v->id());
                QVERIFY(c);
                for (auto d : {ConnectionItem::Direction::FactorToVariable, ConnectionItem::Direction::VariableToFactor})
                    for (FWSerializable* node : graph->children())
                        if (NodeItem* item = window.canvas()->itemFor(node->id());
                            item && item->sceneBoundingRect().contains(c->arrowBoxCenter(d)))
                            covered << f->name() + QStringLiteral("-") + v->name() + QStringLiteral(" under ") + item->name();
            }
        QVERIFY2(covered.isEmpty(), qPrintable(example + QStringLiteral(": ") + covered.join(QStringLiteral(", "))));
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

void CanvasTest::copyAndPasteWithinAGraphKeepsTablesAndInnerConnections() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 3, QPointF(-150, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), 2, QPointF(150, 0));
    VariableNode* c = g->addVariable(QStringLiteral("C"), 2, QPointF(0, 150));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b}, QPointF(0, 0));
    FactorNode* h = g->addFactor(QStringLiteral("h"), {a, c}, QPointF(-100, 100));
    f->fillRandom(3);
    h->fillRandom(4);
    window.canvas()->sync();
    QAction* copy = editAction(window, "copyNodes");
    QAction* paste = editAction(window, "pasteNodes");
    QVERIFY(copy && paste);
    QApplication::clipboard()->clear();
    QVERIFY(!copy->isEnabled());  // nothing selected
    QVERIFY(!paste->isEnabled());  // nothing to paste

    // A, B, f and h, but not C: h keeps its axis A and sums C out.
    selectOnCanvas(window, {a, b, f, h});
    QVERIFY(copy->isEnabled());
    window.canvasView()->setFocus();
    QTest::keySequence(window.canvasView()->viewport(), QKeySequence::Copy);
    const QMimeData* data = QApplication::clipboard()->mimeData();
    QVERIFY(data->hasFormat(QStringLiteral("application/x-fgcontrol-nodes+xml")));
    QVERIFY(data->text().contains(QStringLiteral("<fgcontrol-setup")));
    QVERIFY(paste->isEnabled());
    QCOMPARE(g->children().size(), std::size_t(5));  // copying changes nothing

    QUndoStack* stack = window.context()->undoStack();
    const int steps = stack->count();
    QTest::keySequence(window.canvasView()->viewport(), QKeySequence::Paste);
    QCOMPARE(stack->count(), steps + 1);
    QCOMPARE(g->children().size(), std::size_t(9));
    auto* a1 = dynamic_cast<VariableNode*>(childNamed(g, QStringLiteral("A1")));
    auto* b1 = dynamic_cast<VariableNode*>(childNamed(g, QStringLiteral("B1")));
    auto* f1 = dynamic_cast<FactorNode*>(childNamed(g, QStringLiteral("f1")));
    auto* h1 = dynamic_cast<FactorNode*>(childNamed(g, QStringLiteral("h1")));
    QVERIFY(a1 && b1 && f1 && h1);
    QCOMPARE(a1->states(), 3);
    QCOMPARE(f1->variables(), (std::vector<VariableNode*>{a1, b1}));
    QCOMPARE(f1->table(), f->table());
    QCOMPARE(h1->variables(), std::vector<VariableNode*>{a1});
    for (int s = 0; s < 3; ++s) QCOMPARE(h1->table()[s], h->table()[s] + h->table()[s + 3]);
    // The arrangement is kept, moved away from the originals; the pasted
    // nodes are the selection now, with their connection items.
    QCOMPARE(f1->position() - a1->position(), f->position() - a->position());
    QVERIFY(a1->position() != a->position());
    QCOMPARE(window.canvas()->selectedNodeIds(), (std::vector<qint64>{a1->id(), b1->id(), f1->id(), h1->id()}));
    QVERIFY(window.canvas()->connectionItem(f1->id(), b1->id()));

    // One step: undo removes all four, redo brings them back with their ids.
    const qint64 f1Id = f1->id(), a1Id = a1->id();
    window.context()->undo();
    QCOMPARE(g->children().size(), std::size_t(5));
    QVERIFY(!window.canvas()->itemFor(f1Id));
    QCOMPARE(f->table().size(), std::size_t(6));
    window.context()->redo();
    auto* again = dynamic_cast<FactorNode*>(window.context()->findById(f1Id));
    QVERIFY(again);
    QCOMPARE(again->variables().front()->id(), a1Id);
    QCOMPARE(again->table(), f->table());

    // Pasting once more: fresh names and ids, and not on top of the first copy.
    QVERIFY(window.pasteNodes());
    QCOMPARE(g->children().size(), std::size_t(13));
    QVERIFY(childNamed(g, QStringLiteral("A2")) && childNamed(g, QStringLiteral("f2")));
    QVERIFY(dynamic_cast<Node*>(childNamed(g, QStringLiteral("A2")))->position() !=
            dynamic_cast<Node*>(window.context()->findById(a1Id))->position());
}

void CanvasTest::pasteIntoAnotherGraphAndIntoAnotherEditor() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))), qPrintable(window.lastError()));
    FactorGraph* g = graphOf(window);
    VariableNode* linked = nullptr;
    for (VariableNode* v : g->variables())
        if (v->evidenceSourceObject() && !linked) linked = v;
    QVERIFY(linked);
    FactorNode* f = nullptr;
    for (FactorNode* candidate : g->factors())
        if (candidate->axisOf(linked) >= 0 && !f) f = candidate;
    QVERIFY(f);
    selectOnCanvas(window, {linked, f});
    editAction(window, "copyNodes")->trigger();

    // Another graph of the same setup: the link to the data variable stays.
    const qint64 secondId = window.configuration()->createObject(QStringLiteral("FactorGraph"), QStringLiteral("second"));
    auto* second = dynamic_cast<FactorGraph*>(window.context()->findById(secondId));
    QVERIFY(second);
    std::unique_ptr<QMenu> menu(window.configuration()->contextMenuFor(secondId, &window));
    for (QAction* action : menu->actions())
        if (action->text() == QStringLiteral("Edit on the canvas")) action->trigger();
    QCOMPARE(graphOf(window), second);
    editAction(window, "pasteNodes")->trigger();
    QCOMPARE(second->children().size(), std::size_t(2));
    VariableNode* pastedVariable = second->variables().front();
    QCOMPARE(pastedVariable->name(), linked->name());  // free in this graph: unchanged
    QCOMPARE(pastedVariable->states(), linked->states());
    QCOMPARE(pastedVariable->evidenceSourceObject(), linked->evidenceSourceObject());
    FactorNode* pastedFactor = second->factors().front();
    QCOMPARE(pastedFactor->dimensionality(), 1);
    QCOMPARE(pastedFactor->variables().front(), pastedVariable);

    // Another editor with another setup: the nodes come over, the link
    // (meaningless there) does not.
    MainWindow other;
    GuiTest::prepare(other);
    QAction* otherPaste = editAction(other, "pasteNodes");
    QVERIFY(otherPaste->isEnabled());
    otherPaste->trigger();
    FactorGraph* target = graphOf(other);
    QCOMPARE(target->children().size(), std::size_t(2));
    QCOMPARE(target->variables().front()->states(), linked->states());
    QVERIFY(!target->variables().front()->evidenceSourceObject());
    QCOMPARE(target->factors().front()->table(), pastedFactor->table());
    QCOMPARE(other.context()->undoStack()->count(), 1);
}

void CanvasTest::cutIsOneUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 3, QPointF(-150, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), 2, QPointF(150, 0));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b}, QPointF(0, 0));
    f->fillRandom(9);
    const std::vector<double> before = f->table();
    window.canvas()->sync();
    const qint64 aId = a->id(), fId = f->id();
    selectOnCanvas(window, {a, f});
    window.canvasView()->setFocus();
    QTest::keySequence(window.canvasView()->viewport(), QKeySequence::Cut);
    QCOMPARE(g->children().size(), std::size_t(1));
    QVERIFY(QApplication::clipboard()->mimeData()->hasFormat(QStringLiteral("application/x-fgcontrol-nodes+xml")));
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 1);
    QCOMPARE(stack->undoText(), QStringLiteral("Cut 2 node(s)"));

    window.context()->undo();
    QCOMPARE(g->children().size(), std::size_t(3));
    auto* restored = dynamic_cast<FactorNode*>(window.context()->findById(fId));
    QVERIFY(restored);
    QCOMPARE(restored->variables().front()->id(), aId);
    QCOMPARE(restored->table(), before);

    // What was cut pastes back as it was (A and f, connected; B stays out).
    window.context()->redo();
    editAction(window, "pasteNodes")->trigger();
    QCOMPARE(g->children().size(), std::size_t(3));
    auto* pasted = dynamic_cast<FactorNode*>(childNamed(g, QStringLiteral("f")));
    QVERIFY(pasted);
    QCOMPARE(pasted->dimensionality(), 1);
    QCOMPARE(pasted->variables().front()->name(), QStringLiteral("A"));
    for (int s = 0; s < 3; ++s) QCOMPARE(pasted->table()[s], before[s] + before[s + 3]);
}

void CanvasTest::pasteRefusesGarbageWithOneLineAndChangesNothing() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 3, QPointF(0, 0));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a}, QPointF(100, 0));
    window.canvas()->sync();
    selectOnCanvas(window, {a, f});
    QVERIFY(window.copyNodes());
    const QString good = QApplication::clipboard()->text();
    QAction* paste = editAction(window, "pasteNodes");

    QFile setupFile(GuiTest::example(QStringLiteral("default.xml")));
    QVERIFY(setupFile.open(QIODevice::ReadOnly));
    QString wrongShape = good;
    wrongShape.replace(QStringLiteral("<ints name=\"shape\">3</ints>"), QStringLiteral("<ints name=\"shape\">4</ints>"));
    QVERIFY(wrongShape != good);
    const struct {
        QString text;
        QString expected;
    } cases[] = {
        {QStringLiteral("just some words"), QStringLiteral("holds no FGControl nodes (it holds text that is not XML)")},
        {QStringLiteral("<html><body>hi</body></html>"), QStringLiteral("holds no FGControl nodes (it holds a <html> document)")},
        {QString::fromUtf8(setupFile.readAll()), QStringLiteral("holds a setup, not copied nodes")},
        {good.left(good.size() / 2), QStringLiteral("clipboard:")},
        {wrongShape, QStringLiteral("shape")},
        {QStringLiteral("<fgcontrol-setup formatVersion=\"1\">") + QStringLiteral("<a>").repeated(300),
         QStringLiteral("nested deeper than")},
    };
    for (const auto& c : cases) {
        QApplication::clipboard()->setText(c.text);
        QVERIFY(paste->isEnabled());
        paste->trigger();
        QVERIFY2(window.lastError().startsWith(QStringLiteral("Cannot paste: ")), qPrintable(window.lastError()));
        QVERIFY2(window.lastError().contains(c.expected), qPrintable(window.lastError()));
        QVERIFY(!window.lastError().contains(QLatin1Char('\n')));
        QCOMPARE(window.statusBar()->currentMessage(), window.lastError());
        QCOMPARE(g->children().size(), std::size_t(2));
        QCOMPARE(window.context()->undoStack()->count(), 0);
    }
    // The good fragment as plain text still pastes.
    QApplication::clipboard()->setText(good);
    paste->trigger();
    QCOMPARE(g->children().size(), std::size_t(4));
}

void CanvasTest::createTrainersForTheSelectedFactorsInOneStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("A"), 2, QPointF(-150, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), 2, QPointF(150, 0));
    VariableNode* c = g->addVariable(QStringLiteral("C"), 2, QPointF(0, 150));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b}, QPointF(0, 0));
    FactorNode* h = g->addFactor(QStringLiteral("h"), {a, c}, QPointF(-100, 100));
    FactorNode* k = g->addFactor(QStringLiteral("k"), {b, c}, QPointF(100, 100));
    window.canvas()->sync();
    QAction* create = editAction(window, "createTrainers");
    QVERIFY(create);
    selectOnCanvas(window, {a});
    QVERIFY(!create->isEnabled());  // no factor selected

    // Edit menu, a variable and two factors selected: trainers for the factors.
    selectOnCanvas(window, {a, f, k});
    QVERIFY(create->isEnabled());
    create->trigger();
    auto* dialog = window.findChild<CreateTrainersDialog*>();
    QVERIFY(dialog && dialog->isVisible());
    QCOMPARE(dialog->findChild<QListWidget*>(QStringLiteral("factors"))->count(), 2);
    auto* type = dialog->findChild<QComboBox*>(QStringLiteral("trainerType"));
    QVERIFY(type->findText(QStringLiteral("EMTrainer")) >= 0 && type->findText(QStringLiteral("GradientAscentTrainer")) >= 0);
    type->setCurrentIndex(type->findText(QStringLiteral("CountingTrainer")));
    auto* graphTrainer = dialog->findChild<QComboBox*>(QStringLiteral("graphTrainer"));
    QCOMPARE(graphTrainer->count(), 1);  // the setup has none yet: a new one
    auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("graphTrainerName"));
    name->clear();
    QTest::keyClicks(name, QStringLiteral("learner"));
    QVERIFY(GuiTest::clickButton(dialog, QStringLiteral("create")));

    auto* learner = dynamic_cast<GraphTrainer*>(window.context()->root()->findByName(QStringLiteral("learner")));
    QVERIFY(learner);
    QCOMPARE(learner->graph(), g);
    std::vector<AbstractTrainer*> trainers = learner->trainers();
    QCOMPARE(trainers.size(), std::size_t(2));
    QCOMPARE(trainers[0]->getType(), QStringLiteral("CountingTrainer"));
    QCOMPARE(trainers[0]->factor(), f);
    QCOMPARE(trainers[0]->name(), QStringLiteral("f trainer"));
    QCOMPARE(trainers[1]->factor(), k);
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 1);
    const qint64 learnerId = learner->id(), firstId = trainers[0]->id();
    window.context()->undo();
    QVERIFY(!window.context()->findById(learnerId));
    window.context()->redo();
    learner = dynamic_cast<GraphTrainer*>(window.context()->findById(learnerId));
    QVERIFY(learner);
    QCOMPARE(learner->trainers().front()->id(), firstId);
    QCOMPARE(learner->trainers().front()->factor(), f);

    // The canvas context menu on a selected factor: its selection (f, h)
    // into the existing graph trainer, where f is trained already.
    selectOnCanvas(window, {f, h});
    std::unique_ptr<QMenu> menu(window.canvas()->contextMenuAt(h->position(), &window));
    QAction* fromMenu = nullptr;
    for (QAction* action : menu->actions())
        if (action->objectName() == QStringLiteral("createTrainers")) fromMenu = action;
    QVERIFY(fromMenu);
    fromMenu->trigger();
    dialog = nullptr;
    for (auto* d : window.findChildren<CreateTrainersDialog*>())
        if (d->isVisible()) dialog = d;
    QVERIFY(dialog);
    graphTrainer = dialog->findChild<QComboBox*>(QStringLiteral("graphTrainer"));
    QCOMPARE(graphTrainer->count(), 2);
    graphTrainer->setCurrentIndex(graphTrainer->findText(QStringLiteral("learner")));
    QVERIFY(!dialog->findChild<QLineEdit*>(QStringLiteral("graphTrainerName"))->isEnabled());
    QCOMPARE(dialog->findChild<QComboBox*>(QStringLiteral("trainerType"))->currentText(), QStringLiteral("EMTrainer"));
    QVERIFY(GuiTest::clickButton(dialog, QStringLiteral("create")));
    trainers = learner->trainers();
    QCOMPARE(trainers.size(), std::size_t(3));
    QCOMPARE(trainers[2]->factor(), h);
    QCOMPARE(trainers[2]->getType(), QStringLiteral("EMTrainer"));
    QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("already trained there: f")));
    QCOMPARE(stack->count(), 2);
    window.context()->undo();
    QCOMPARE(learner->trainers().size(), std::size_t(2));
}

void CanvasTest::messageDisplaysAreUndoableEditsThatStayWithTheirGraph() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))), qPrintable(window.lastError()));
    EditorContext* context = window.context();
    FactorGraph* first = graphOf(window);
    auto* second = new FactorGraph(QStringLiteral("second"), context->root());
    VariableNode* w = second->addVariable(QStringLiteral("w"), 2);
    second->addFactor(QStringLiteral("g"), {w});
    QVERIFY(!window.isWindowModified());
    FactorNode* f = first->factors().back();
    VariableNode* v = f->variables().front();
    ConnectionItem* c = window.canvas()->connectionItem(f->id(), v->id());
    QVERIFY(c);
    const int before = window.canvas()->messageDisplays().size();

    // Dropping a display is an edit: the window is modified, and undo and redo take it away and back.
    const QPointF box = c->arrowBoxCenter(ConnectionItem::Direction::VariableToFactor);
    const QPointF dropAt = box + QPointF(90, 70);
    window.canvasView()->centerOn(box);
    GuiTest::drag(window.canvasView(), Qt::RightButton, box, dropAt);
    QCOMPARE(window.canvas()->messageDisplays().size(), before + 1);
    QVERIFY(window.isWindowModified());
    QAction* undo = actionStartingWith(window, QStringLiteral("&Undo"));
    QAction* redo = actionStartingWith(window, QStringLiteral("&Redo"));
    QVERIFY(undo && redo);
    QCOMPARE(undo->text(), QStringLiteral("&Undo add message display"));
    undo->trigger();
    QCOMPARE(window.canvas()->messageDisplays().size(), before);
    QVERIFY(!window.isWindowModified());
    redo->trigger();
    QCOMPARE(window.canvas()->messageDisplays().size(), before + 1);
    QVERIFY(window.isWindowModified());
    auto displayOfTheDrop = [&]() -> MessageDisplayItem* {
        for (MessageDisplayItem* m : window.canvas()->messageDisplays())
            if (m->factorId() == f->id() && m->direction() == ConnectionItem::Direction::VariableToFactor) return m;
        return nullptr;
    };
    QVERIFY(displayOfTheDrop());
    const QPointF placed = displayOfTheDrop()->pos();

    // Another graph on the canvas and back: the display comes back where it was.
    QVERIFY(editOnTheCanvas(window, second->id()));
    QCOMPARE(graphOf(window), second);
    QCOMPARE(window.canvas()->messageDisplays().size(), 0);
    QVERIFY(editOnTheCanvas(window, first->id()));
    QCOMPARE(window.canvas()->messageDisplays().size(), before + 1);
    QVERIFY(displayOfTheDrop());
    QCOMPARE(displayOfTheDrop()->pos(), placed);

    // Removed with Delete: one more edit, undone while another graph is shown
    // it comes back with its graph.
    window.canvas()->clearSelection();
    displayOfTheDrop()->setSelected(true);
    window.canvasView()->setFocus();
    QTest::keyClick(window.canvasView()->viewport(), Qt::Key_Delete);
    QVERIFY(!displayOfTheDrop());
    QCOMPARE(undo->text(), QStringLiteral("&Undo remove message display"));
    QVERIFY(editOnTheCanvas(window, second->id()));
    undo->trigger();
    QCOMPARE(window.canvas()->messageDisplays().size(), 0);
    QVERIFY(editOnTheCanvas(window, first->id()));
    QVERIFY(displayOfTheDrop());
    QCOMPARE(displayOfTheDrop()->pos(), placed);

    // Quit asks to save; cancelling keeps the window open.
    window.setInteractive(true);
    bool asked = false;
    QTimer::singleShot(0, [&asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box);
        asked = true;
        box->button(QMessageBox::Cancel)->click();
    });
    QAction* quit = actionStartingWith(window, QStringLiteral("&Quit"));
    QVERIFY(quit);
    quit->trigger();
    window.setInteractive(false);
    QVERIFY(asked);
    QVERIFY(window.isVisible());
}

void CanvasTest::softEvidenceDialogKeepsRefusedInputForCorrection() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* v = g->addVariable(QStringLiteral("x"), 2, QPointF(0, 0));
    window.canvas()->sync();
    std::unique_ptr<QMenu> menu(window.canvas()->contextMenuAt(QPointF(0, 0), &window));
    QVERIFY(menu);
    QAction* soft = nullptr;
    for (QAction* a : menu->actions())
        if (a->text() == QStringLiteral("Soft evidence...")) soft = a;
    QVERIFY(soft);
    // Typed as a user would: a bad entry, then the wrong count, then a good vector.
    QStringList errorsSeen, textsKept;
    bool closed = false;
    QTimer::singleShot(0, [&] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog);
        auto* values = dialog->findChild<QLineEdit*>(QStringLiteral("softEvidenceValues"));
        auto* error = dialog->findChild<QLabel*>(QStringLiteral("softEvidenceError"));
        auto* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(values && error && ok);
        for (const QString& typed : {QStringLiteral("0.2 O.8"), QStringLiteral("0.2 0.8 0.1")}) {
            values->clear();
            QTest::keyClicks(values, typed);
            QTest::mouseClick(ok, Qt::LeftButton);
            QVERIFY(dialog->isVisible());
            errorsSeen << (error->isVisible() ? error->text() : QString());
            textsKept << values->text();
        }
        values->clear();
        QTest::keyClicks(values, QStringLiteral("0.2 0.8"));
        QTest::mouseClick(ok, Qt::LeftButton);
        closed = !dialog->isVisible();
    });
    soft->trigger();
    QVERIFY(closed);
    QCOMPARE(textsKept, QStringList({QStringLiteral("0.2 O.8"), QStringLiteral("0.2 0.8 0.1")}));
    QCOMPARE(errorsSeen.size(), 2);
    QCOMPARE(errorsSeen[0], QStringLiteral("'O.8' is not a number"));
    QVERIFY2(errorsSeen[1].contains(QStringLiteral("3 entries, but the variable has 2 states")), qPrintable(errorsSeen[1]));
    QCOMPARE(v->localEvidence(), std::vector<double>({0.2, 0.8}));
    QCOMPARE(window.context()->undoStack()->count(), 1);
}

namespace {
// Inference → Run inference, as a user starts it; the status line it leaves.
QString runInferenceFromTheMenu(MainWindow& window) {
    QAction* run = actionStartingWith(window, QStringLiteral("&Run inference"));
    if (!run) return QStringLiteral("no Run inference action");
    run->trigger();
    window.inference()->waitForFinished();
    QApplication::processEvents();
    return window.statusBar()->currentMessage();
}
}  // namespace

void CanvasTest::inferenceStatusCountsPassesAndSweepsAsTheCliDoes() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))), qPrintable(window.lastError()));
    FactorGraph* g = graphOf(window);
    // fgcontrol-cli infer: exact methods report "converged yes 1", one pass.
    g->setInference("exact");
    QString status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("): exact, 1 pass, log Z = ")), qPrintable(status));
    QVERIFY2(!status.contains(QStringLiteral("iteration")), qPrintable(status));
    // Loopy BP counts sweeps.
    g->setInference("bp[schedule=seq]");
    status = runInferenceFromTheMenu(window);
    QVERIFY2(QRegularExpression(QStringLiteral("\\): converged after \\d+ sweeps, log Z = ")).match(status).hasMatch(),
             qPrintable(status));
    // BP on a tree is one exact pass, as the CLI reports it.
    window.newSetup();
    FactorGraph* chain = graphOf(window);
    VariableNode* a = chain->addVariable(QStringLiteral("a"), 2);
    VariableNode* b = chain->addVariable(QStringLiteral("b"), 3);
    chain->addFactor(QStringLiteral("f"), {a, b})->fillRandom(3);
    chain->addFactor(QStringLiteral("g"), {b})->fillRandom(4);
    chain->setInference("bp");
    status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("): converged, 1 pass (exact on a forest), log Z = ")), qPrintable(status));
}

void CanvasTest::bpThatDoesNotConvergeSuggestsWhatToTry() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))), qPrintable(window.lastError()));
    FactorGraph* g = graphOf(window);
    // One sweep is not enough on a loopy grid.
    g->setInference("bp[maxiter=1]");
    QString status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("not converged after 1 sweep (largest change ")), qPrintable(status));
    QVERIFY2(status.contains(QStringLiteral("try damping (e.g. damping=0.5), another schedule (schedule=residual) or "
                                            "exact inference, which is cheap here (its junction tree has ")),
             qPrintable(status));
    g->setInference("bp[maxiter=1,damping=0.2,schedule=residual]");
    status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("try more damping (now 0.2, e.g. damping=0.5), another schedule (schedule=seq)")),
             qPrintable(status));

    // A 30 x 30 grid: loopy, and its junction tree is far from small, so
    // exact inference is not suggested.
    window.newSetup();
    FactorGraph* big = graphOf(window);
    constexpr int side = 30;
    std::vector<VariableNode*> cells;
    for (int i = 0; i < side * side; ++i)
        cells.push_back(big->addVariable(QStringLiteral("x%1").arg(i), 2, QPointF(i % side * 60, i / side * 60)));
    std::uint64_t seed = 1;
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c) {
            VariableNode* here = cells[static_cast<std::size_t>(r * side + c)];
            if (c + 1 < side) big->addFactor(QStringLiteral("h%1_%2").arg(r).arg(c), {here, cells[static_cast<std::size_t>(r * side + c + 1)]})->fillRandom(seed++);
            if (r + 1 < side) big->addFactor(QStringLiteral("v%1_%2").arg(r).arg(c), {here, cells[static_cast<std::size_t>((r + 1) * side + c)]})->fillRandom(seed++);
        }
    big->setInference("bp[maxiter=1]");
    status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("not converged after 1 sweep")), qPrintable(status));
    QVERIFY2(status.contains(QStringLiteral("try damping (e.g. damping=0.5) or another schedule (schedule=residual)")),
             qPrintable(status));
    QVERIFY2(!status.contains(QStringLiteral("exact")), qPrintable(status));
}

void CanvasTest::errorLinesNameObjectsByNameAndAddTheIdOnlyWhenNamesClash() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* v = g->addVariable(QStringLiteral("x"), 2, QPointF(0, 0));
    window.canvas()->sync();
    // The soft-evidence dialog with one value too many: its error line.
    auto refusalFor = [&window]() {
        std::unique_ptr<QMenu> menu(window.canvas()->contextMenuAt(QPointF(0, 0), &window));
        QString shown;
        QAction* soft = nullptr;
        for (QAction* a : menu->actions())
            if (a->text() == QStringLiteral("Soft evidence...")) soft = a;
        if (!soft) return QStringLiteral("no Soft evidence entry");
        QTimer::singleShot(0, [&shown] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            QTest::keyClicks(dialog->findChild<QLineEdit*>(QStringLiteral("softEvidenceValues")), QStringLiteral("1 2 3"));
            QTest::mouseClick(dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
            shown = dialog->findChild<QLabel*>(QStringLiteral("softEvidenceError"))->text();
            dialog->reject();
        });
        soft->trigger();
        return shown;
    };
    const QString problem = QStringLiteral("parameter 'evidence': evidence has 3 entries, but the variable has 2 states");
    QCOMPARE(refusalFor(), QStringLiteral("'x', ") + problem);
    // Another object called x elsewhere in the setup: now the id tells them apart.
    auto* other = new FactorGraph(QStringLiteral("other"), window.context()->root());
    other->addVariable(QStringLiteral("x"), 2);
    QCOMPARE(refusalFor(), QStringLiteral("'x' (id %1), ").arg(v->id()) + problem);
    QVERIFY(v->localEvidence().empty());
}

void CanvasTest::inferenceErrorsNameTheNodesNotTheEnginesIndices() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* a = g->addVariable(QStringLiteral("a"), 2, QPointF(0, 0));
    VariableNode* b = g->addVariable(QStringLiteral("b"), 2, QPointF(120, 0));
    g->addFactor(QStringLiteral("prior"), {a}, QPointF(0, 80))->setTable({1.0, 0.0});
    FactorNode* wall = g->addFactor(QStringLiteral("wall"), {a, b}, QPointF(60, 80));
    wall->setTable({0.0, 0.0, 0.0, 0.0});
    g->setInference("bp[schedule=seq]");
    // The engine reports "factor 1: the table is all zero".
    QString status = runInferenceFromTheMenu(window);
    QCOMPARE(status, QStringLiteral("'wall': the table is all zero"));

    // Evidence the prior rules out: the engine's message names a factor and a
    // variable by index; the editor says their names.
    wall->setTable({1.0, 2.0, 3.0, 4.0});
    a->clamp(1);
    status = runInferenceFromTheMenu(window);
    QVERIFY2(status.contains(QStringLiteral("evidence has probability zero")), qPrintable(status));
    QVERIFY2(status.contains(QStringLiteral("'prior'")) || status.contains(QStringLiteral("'a'")), qPrintable(status));
    QVERIFY2(!QRegularExpression(QStringLiteral("(factor|variable) \\d")).match(status).hasMatch(), qPrintable(status));
}

namespace {
// The nodes (other than its own two) that a connection's drawn lines cross.
QStringList nodesCrossedBy(FactorGraphScene* scene, ConnectionItem* c) {
    // A path's intersects() is about the area it encloses; the line itself
    // is its thin stroke.
    QPainterPathStroker line;
    line.setWidth(1);
    QStringList crossed;
    for (QGraphicsItem* item : scene->items())
        if (auto* node = dynamic_cast<NodeItem*>(item); node && node != c->factorItem() && node != c->variableItem())
            for (auto d : {ConnectionItem::Direction::FactorToVariable, ConnectionItem::Direction::VariableToFactor})
                if (line.createStroke(c->pathOf(d)).intersects(node->sceneBoundingRect())) crossed << node->name();
    crossed.removeDuplicates();
    return crossed;
}
}  // namespace

void CanvasTest::aNewConnectionBendsAroundANodeInItsWay() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    ZoomableView* view = window.canvasView();
    view->centerOn(0, 0);
    // A factor, a variable to its right and, between them, another variable.
    scene->setAddMode(QStringLiteral("FactorNode"));
    GuiTest::click(view, QPointF(-160, 0));
    scene->setAddMode(QStringLiteral("VariableNode"));
    GuiTest::click(view, QPointF(0, 0));
    GuiTest::click(view, QPointF(160, 0));
    FactorGraph* g = graphOf(window);
    QCOMPARE(int(g->variables().size()), 2);
    FactorNode* f = g->factors()[0];
    VariableNode* between = g->variables()[0];
    VariableNode* far = g->variables()[1];
    QCOMPARE(far->position(), QPointF(160, 0));

    // Connect the factor to the far variable, past the one in the middle.
    scene->setMode(FactorGraphScene::Mode::Connect);
    GuiTest::drag(view, Qt::LeftButton, QPointF(-160, 0), QPointF(160, 0));
    ConnectionItem* c = scene->connectionItem(f->id(), far->id());
    QVERIFY(c);
    QVERIFY(c->isBent());
    QVERIFY2(nodesCrossedBy(scene, c).isEmpty(), qPrintable(nodesCrossedBy(scene, c).join(QStringLiteral(", "))));
    // Its arrow boxes are still on it and clear of every node.
    for (auto d : {ConnectionItem::Direction::FactorToVariable, ConnectionItem::Direction::VariableToFactor})
        for (NodeItem* node : {scene->itemFor(f->id()), scene->itemFor(between->id()), scene->itemFor(far->id())})
            QVERIFY(!node->sceneBoundingRect().contains(c->arrowBoxCenter(d)));

    // Moving the middle variable out of the way straightens the connection;
    // moving it back onto the line bends it again.
    scene->setMode(FactorGraphScene::Mode::Select);
    GuiTest::drag(view, Qt::LeftButton, QPointF(0, 0), QPointF(0, 200));
    QCOMPARE(between->position(), QPointF(0, 200));
    QVERIFY(!c->isBent());
    GuiTest::drag(view, Qt::LeftButton, QPointF(0, 200), QPointF(0, 0));
    QCOMPARE(between->position(), QPointF(0, 0));
    QVERIFY(c->isBent());
    QVERIFY2(nodesCrossedBy(scene, c).isEmpty(), qPrintable(nodesCrossedBy(scene, c).join(QStringLiteral(", "))));

    // A connection whose straight line is free stays straight.
    scene->setMode(FactorGraphScene::Mode::Connect);
    GuiTest::drag(view, Qt::LeftButton, QPointF(-160, 0), QPointF(0, 0));
    QVERIFY(!scene->connectionItem(f->id(), between->id())->isBent());
}

namespace {
// A display of the first connection of a new two-node graph, dropped as a
// user does (right-drag from its arrow box).
MessageDisplayItem* dropDisplay(MainWindow& window, FactorNode* f, VariableNode* v, const QPointF& offset) {
    ConnectionItem* c = window.canvas()->connectionItem(f->id(), v->id());
    if (!c) return nullptr;
    const QPointF box = c->arrowBoxCenter(ConnectionItem::Direction::FactorToVariable);
    window.canvasView()->centerOn(box);
    GuiTest::drag(window.canvasView(), Qt::RightButton, box, box + offset);
    for (MessageDisplayItem* m : window.canvas()->messageDisplays())
        if (m->factorId() == f->id() && m->variableId() == v->id()) return m;
    return nullptr;
}
}  // namespace

void CanvasTest::draggingAMessageDisplayIsOneUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* v = g->addVariable(QStringLiteral("x"), 2, QPointF(0, 0));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {v}, QPointF(0, 150));
    window.canvas()->sync();
    MessageDisplayItem* display = dropDisplay(window, f, v, QPointF(160, 0));
    QVERIFY(display);
    QUndoStack* stack = window.context()->undoStack();
    const int steps = stack->count();
    const QPointF placed = display->pos();
    window.context()->undoStack()->setClean();

    // Drag it by its middle with the left button.
    const QPointF grip = display->sceneBoundingRect().center();
    window.canvasView()->centerOn(grip);
    GuiTest::drag(window.canvasView(), Qt::LeftButton, grip, grip + QPointF(90, 70));
    QCOMPARE(display->pos(), placed + QPointF(90, 70));
    QCOMPARE(stack->count(), steps + 1);
    QCOMPARE(stack->undoText(), QStringLiteral("move message display"));
    QVERIFY(!stack->isClean());  // Quit asks

    stack->undo();
    QCOMPARE(display->pos(), placed);
    stack->redo();
    QCOMPARE(display->pos(), placed + QPointF(90, 70));
    // The saved layout has the new place.
    QVERIFY2(window.canvas()->messageDisplayLayout().contains(
                 QStringLiteral(",%1,%2").arg(display->pos().x()).arg(display->pos().y())),
             qPrintable(window.canvas()->messageDisplayLayout()));
}

void CanvasTest::undoingANodeDeleteBringsItsMessageDisplaysBack() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = graphOf(window);
    VariableNode* v = g->addVariable(QStringLiteral("x"), 2, QPointF(0, 0));
    FactorNode* f = g->addFactor(QStringLiteral("f"), {v}, QPointF(0, 150));
    window.canvas()->sync();
    MessageDisplayItem* display = dropDisplay(window, f, v, QPointF(160, 0));
    QVERIFY(display);
    const QPointF placed = display->pos();
    const qint64 factorId = f->id();

    // Select only the factor and press Delete: its connection and the
    // display of that connection's message go.
    window.canvas()->clearSelection();
    window.canvas()->itemFor(factorId)->setSelected(true);
    window.canvasView()->setFocus();
    QTest::keyClick(window.canvasView()->viewport(), Qt::Key_Delete);
    QTRY_VERIFY(!window.canvas()->itemFor(factorId));
    QVERIFY(window.canvas()->messageDisplays().isEmpty());

    // One undo brings the factor, its connection and the display back.
    window.context()->undoStack()->undo();
    QTRY_VERIFY(window.canvas()->itemFor(factorId));
    QCOMPARE(window.canvas()->messageDisplays().size(), 1);
    MessageDisplayItem* back = window.canvas()->messageDisplays().first();
    QCOMPARE(back->factorId(), factorId);
    QCOMPARE(back->pos(), placed);
    // Redo deletes both again.
    window.context()->undoStack()->redo();
    QTRY_VERIFY(!window.canvas()->itemFor(factorId));
    QVERIFY(window.canvas()->messageDisplays().isEmpty());
}

std::unique_ptr<QObject> makeCanvasTest() { return std::make_unique<CanvasTest>(); }

#include "CanvasTest.moc"
