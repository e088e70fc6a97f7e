// The HNN views: the world view (maze walls toggled by clicks, undoable;
// graph layout), the trainer dock (trains on a worker, one undo step, Stop
// keeps nothing, the agent reaches the world view), the soft regions and
// the experiment view.
#include "GuiTestSupport.h"

#include "control/hnn/HnnExperiment.h"
#include "control/hnn/HnnGraphTraining.h"
#include "datasources/worlds/GraphWorld.h"
#include "datasources/worlds/MazeWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnGraphBuilder.h"
#include "framework/FWRoot.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/views/ChartView.h"
#include "gui/views/ViewRegistry.h"
#include "gui/visualizers/HnnExperimentVisualizer.h"
#include "gui/visualizers/HnnPenaltyChart.h"
#include "gui/visualizers/HnnSoftRegionsVisualizer.h"
#include "gui/visualizers/HnnTrainerVisualizer.h"
#include "gui/visualizers/NavigationWorldVisualizer.h"
#include "trainers/hnn/HnnTrainer.h"

#include <QDockWidget>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include <memory>
#include <set>

class HnnViewsTest : public QObject {
    Q_OBJECT
private slots:
    void viewsAreRegisteredForTheirModels();
    void worldViewDrawsAMazeAndTogglesAWallUndoably();
    void worldViewRefusesAWallThatCutsTheMaze();
    void worldViewLaysOutAGraphInLayers();
    void trainerDockTrainsAsOneUndoStep();
    void trainerDockStopKeepsNothingAndShowsTheAgentLive();
    void softRegionsShowOnePanelPerStateAndFollowTraining();
    void softRegionsOfAGraphWorldAreSmallGraphs();
    void experimentViewRunsTwoWorldsAndShowsItsMetrics();
    void penaltyChartKeepsItsAxisTitlesWholeInASmallDock();
};

namespace {
using GuiTest::findFirst;
using GuiTest::typeInto;

template <class View>
View* openView(MainWindow& window, FWSerializable* object, const QString& kind) {
    QDockWidget* dock = window.openVisualizer(object, kind);
    if (!dock) return nullptr;
    window.resizeDocks({dock}, {620}, Qt::Horizontal);
    QApplication::processEvents();
    return qobject_cast<View*>(dock->widget());
}

std::vector<std::vector<double>> tablesOf(const FactorGraph& g) {
    std::vector<std::vector<double>> t;
    for (const FactorNode* f : g.factors()) t.push_back(f->table());
    return t;
}

void waitForCoalescedDelivery() { QTest::qWait(3 * ChangeCoalescer::intervalMs); }

// Pixels that are clearly not background in a widget's rendering.
int darkPixels(QWidget* widget) {
    const QImage image = widget->grab().toImage();
    int dark = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (qGray(image.pixel(x, y)) < 100) ++dark;
    return dark;
}

void click(QWidget* widget, const QString& objectName) { QVERIFY2(GuiTest::clickButton(widget, objectName), qPrintable(objectName)); }
}  // namespace

void HnnViewsTest::viewsAreRegisteredForTheirModels() {
    auto kindsOf = [](const QString& type) {
        QStringList kinds;
        for (const auto& k : ViewRegistry::instance().visualizersFor(type)) kinds << k.kind;
        return kinds;
    };
    QCOMPARE(kindsOf(QStringLiteral("MazeWorld")).value(0), QStringLiteral("world"));
    QCOMPARE(kindsOf(QStringLiteral("GraphWorld")).value(0), QStringLiteral("world"));
    const QStringList trainer = kindsOf(QStringLiteral("HnnTrainer"));
    QCOMPARE(trainer.value(0), QStringLiteral("trainer"));
    QVERIFY(trainer.contains(QStringLiteral("regions")));
    QCOMPARE(kindsOf(QStringLiteral("HnnExperiment")).value(0), QStringLiteral("experiment"));
}

void HnnViewsTest::worldViewDrawsAMazeAndTogglesAWallUndoably() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-maze-trainer.xml"))), qPrintable(window.lastError()));
    EditorContext* context = window.context();
    auto* maze = findFirst<MazeWorld>(context->root());
    QVERIFY(maze);
    auto* view = openView<NavigationWorldVisualizer>(window, maze, QStringLiteral("world"));
    QVERIFY(view);
    QVERIFY(view->isMaze());
    QVERIFY2(darkPixels(view->drawing()) > 200, "the walls are drawn");

    // An inner wall: opening it never disconnects the maze.
    int a = -1, b = -1;
    for (int p = 0; p < maze->maze().cellCount() && a < 0; ++p)
        if (p % maze->width() + 1 < maze->width() && maze->hasWallBetween(p, p + 1)) {
            a = p;
            b = p + 1;
        }
    QVERIFY(a >= 0);
    const Maze before = maze->maze();
    const int commands = context->undoStack()->count();
    QTest::mouseClick(view->drawing(), Qt::LeftButton, Qt::NoModifier, view->wallPoint(a, b));
    QVERIFY(!maze->hasWallBetween(a, b));
    QCOMPARE(context->undoStack()->count(), commands + 1);
    QVERIFY2(view->statusText().contains(QStringLiteral("Opened")), qPrintable(view->statusText()));
    QVERIFY(context->undo());
    QVERIFY(maze->hasWallBetween(a, b));
    QVERIFY(maze->maze() == before);
    QVERIFY(context->redo());
    QVERIFY(!maze->hasWallBetween(a, b));
    QVERIFY(context->undo());

    // A click inside a cell, away from its sides, changes nothing.
    QTest::mouseClick(view->drawing(), Qt::LeftButton, Qt::NoModifier, view->positionPoint(a));
    QVERIFY(maze->maze() == before);
    QCOMPARE(context->undoStack()->index(), commands);
}

void HnnViewsTest::worldViewRefusesAWallThatCutsTheMaze() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-maze-trainer.xml"))));
    EditorContext* context = window.context();
    auto* maze = findFirst<MazeWorld>(context->root());
    QVERIFY(maze);
    auto* view = openView<NavigationWorldVisualizer>(window, maze, QStringLiteral("world"));
    QVERIFY(view);
    // A dead end: closing its one open side would cut it off.
    const Maze& m = maze->maze();
    int cell = -1, exit = -1;
    for (int p = 0; p < m.cellCount() && cell < 0; ++p) {
        int open = 0, to = -1;
        for (int k = 0; k < Maze::actionCount; ++k)
            if (!m.hasWall(p, k)) {
                ++open;
                to = m.neighbour(p, k);
            }
        if (open == 1) {
            cell = p;
            exit = to;
        }
    }
    QVERIFY2(cell >= 0, "the example maze has a dead end");
    const Maze before = maze->maze();
    const int commands = context->undoStack()->count();
    QTest::mouseClick(view->drawing(), Qt::LeftButton, Qt::NoModifier, view->wallPoint(cell, exit));
    QVERIFY(maze->maze() == before);
    QCOMPARE(context->undoStack()->count(), commands);
    QVERIFY2(view->statusText().contains(QStringLiteral("cut the maze")), qPrintable(view->statusText()));
    QVERIFY(!view->statusText().contains(QLatin1Char('\n')));
}

void HnnViewsTest::worldViewLaysOutAGraphInLayers() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-random.xml"))));
    auto* world = findFirst<GraphWorld>(window.context()->root());
    QVERIFY(world);
    auto* view = openView<NavigationWorldVisualizer>(window, world, QStringLiteral("world"));
    QVERIFY(view);
    QVERIFY(!view->isMaze());
    const NavigationLayout& layout = view->layout();
    const NavigationGraph& graph = world->graph();
    const std::vector<int> distance = graph.distancesTo(0);  // undirected: the same both ways
    QCOMPARE(layout.positions, graph.positions);
    int selfEdges = 0;
    std::set<std::pair<int, int>> points;
    for (int p = 0; p < graph.positions; ++p) {
        QCOMPARE(layout.layerOf[std::size_t(p)], distance[std::size_t(p)]);
        selfEdges += layout.selfEdges[std::size_t(p)];
        const QPoint at = view->positionPoint(p);
        QVERIFY(view->drawing()->rect().contains(at));
        points.insert({at.x(), at.y()});
    }
    QCOMPARE(selfEdges, graph.selfEdgeCount());
    QCOMPARE(int(points.size()), graph.positions);  // no two nodes on one spot
    QCOMPARE(layout.layerCount, world->diameter() >= 0 ? *std::max_element(distance.begin(), distance.end()) + 1 : 0);
    // The same table gives the same picture.
    const NavigationLayout again = NavigationLayout::layered(graph);
    QVERIFY(again.placeInLayer == layout.placeInLayer);
    QVERIFY(darkPixels(view->drawing()) > 100);
}

void HnnViewsTest::trainerDockTrainsAsOneUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-maze-trainer.xml"))));
    EditorContext* context = window.context();
    auto* trainer = findFirst<HnnTrainer>(context->root());
    QVERIFY(trainer && trainer->graph() && trainer->world());
    auto* world = openView<NavigationWorldVisualizer>(window, trainer->world(), QStringLiteral("world"));
    auto* dock = openView<HnnTrainerVisualizer>(window, trainer, QStringLiteral("trainer"));
    QVERIFY(world && dock);
    QCOMPARE(dock->stepsBox()->value(), int(trainer->trainingSteps()));
    QCOMPARE(dock->chart()->xTitle(), QStringLiteral("training steps"));
    QCOMPARE(dock->chart()->yTitle(), QStringLiteral("path penalty"));
    QCOMPARE(dock->chart()->seriesCount(), 7);

    const auto before = tablesOf(*trainer->graph());
    const long stepsBefore = trainer->stepsTrained();
    const int commands = context->undoStack()->count();
    typeInto(dock->stepsBox(), 600);
    QCOMPARE(dock->stepsBox()->value(), 600);
    QCOMPARE(trainer->trainingSteps(), 70000L);  // the box is the dock's, not the trainer's
    click(dock, QStringLiteral("trainHnn"));
    QVERIFY(dock->isRunning());
    QVERIFY(context->isBusy(trainer->graph()));
    QVERIFY(context->isBusy(trainer));
    QVERIFY(!dock->findChild<QPushButton*>(QStringLiteral("trainHnn"))->isEnabled());
    QVERIFY2(dock->waitUntilIdle(20000), qPrintable(dock->lastError()));
    QVERIFY2(dock->lastError().isEmpty(), qPrintable(dock->lastError()));
    QVERIFY(!context->isBusy(trainer->graph()));

    const auto after = tablesOf(*trainer->graph());
    QVERIFY(after != before);
    QCOMPARE(trainer->stepsTrained(), stepsBefore + 600);
    QCOMPARE(dock->progressBar()->value(), 600);
    QCOMPARE(context->undoStack()->count(), commands + 1);
    QVERIFY2(dock->shownMeanPenalty().contains(QStringLiteral("mean path penalty")), qPrintable(dock->shownMeanPenalty()));
    // One evaluation at the end (the interval is longer than the run).
    QCOMPARE(dock->chart()->pointCount(0), 1);
    QVERIFY(dock->chart()->lastShown(0) >= 1.0);
    // The agent's last moves reached the world view.
    QVERIFY(!world->shownTrack().path.isEmpty());
    QVERIFY(world->shownTrack().path.size() <= HnnAgentTrack::length);

    QVERIFY(context->undo());
    QVERIFY(tablesOf(*trainer->graph()) == before);
    QCOMPARE(trainer->stepsTrained(), stepsBefore);
    waitForCoalescedDelivery();
    QCOMPARE(dock->chart()->pointCount(0), 0);  // the undone run's curve goes with it
    QVERIFY(context->redo());
    QVERIFY(tablesOf(*trainer->graph()) == after);
    QCOMPARE(trainer->stepsTrained(), stepsBefore + 600);
    waitForCoalescedDelivery();
    QCOMPARE(dock->chart()->pointCount(0), 1);
}

void HnnViewsTest::trainerDockStopKeepsNothingAndShowsTheAgentLive() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-maze-trainer.xml"))));
    EditorContext* context = window.context();
    auto* trainer = findFirst<HnnTrainer>(context->root());
    QVERIFY(trainer);
    auto* world = openView<NavigationWorldVisualizer>(window, trainer->world(), QStringLiteral("world"));
    auto* dock = openView<HnnTrainerVisualizer>(window, trainer, QStringLiteral("trainer"));
    QVERIFY(world && dock);
    const auto before = tablesOf(*trainer->graph());
    const int commands = context->undoStack()->count();
    typeInto(dock->stepsBox(), 50000000);
    click(dock, QStringLiteral("trainHnn"));
    QVERIFY(dock->isRunning());
    // Live: the progress bar moves and the agent walks in the world view.
    QTRY_VERIFY_WITH_TIMEOUT(dock->progressBar()->value() > 0, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(dock->agentUpdates() >= 2, 5000);
    const HnnAgentTrack track = world->shownTrack();
    QVERIFY(!track.path.isEmpty());
    for (int p : track.path) QVERIFY(p >= 0 && p < trainer->world()->positionCount());
    // Edits of the busy world are refused while it trains.
    QVERIFY(!world->toggleWall(0, 1));
    click(dock, QStringLiteral("stopHnn"));
    QVERIFY(dock->waitUntilIdle(10000));
    QVERIFY(tablesOf(*trainer->graph()) == before);
    QCOMPARE(trainer->stepsTrained(), 0L);
    QCOMPARE(context->undoStack()->count(), commands);
    QVERIFY2(dock->lastMessage().contains(QStringLiteral("nothing was stored")), qPrintable(dock->lastMessage()));
    QVERIFY(!context->isBusy(trainer->graph()));
    QVERIFY(dock->findChild<QPushButton*>(QStringLiteral("trainHnn"))->isEnabled());
}

void HnnViewsTest::softRegionsShowOnePanelPerStateAndFollowTraining() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-maze-trainer.xml"))));
    auto* trainer = findFirst<HnnTrainer>(window.context()->root());
    QVERIFY(trainer);
    auto* view = openView<HnnSoftRegionsVisualizer>(window, trainer, QStringLiteral("regions"));
    QVERIFY(view);
    HnnGraphBinding binding(*trainer->graph());
    const int top = binding.levelCount() - 1;
    QCOMPARE(view->levelBox()->value(), top);
    QCOMPARE(view->panelCount(), binding.shape().levels[std::size_t(top)]);
    // Untrained, every state answers every position alike.
    QCOMPARE(view->shownActivation(0, 0), 1.0);
    QCOMPARE(view->shownActivation(view->panelCount() - 1, 35), 1.0);
    QVERIFY2(view->statusText().contains(QStringLiteral("alike")), qPrintable(view->statusText()));

    typeInto(view->levelBox(), 0);
    QCOMPARE(view->panelCount(), binding.shape().levels[0]);
    typeInto(view->levelBox(), 1);
    QCOMPARE(view->panelCount(), binding.shape().levels[1]);

    // After training the states prefer some positions over others.
    trainer->setTrainingSteps(3000);
    const HnnGraphTraining trained = trainHnnGraph(*trainer);
    binding.store(trained.network);
    waitForCoalescedDelivery();
    double lowest = 1;
    for (int s = 0; s < view->panelCount(); ++s)
        for (int p = 0; p < trainer->world()->positionCount(); ++p) lowest = std::min(lowest, view->shownActivation(s, p));
    QVERIFY2(lowest < 0.5, qPrintable(QString::number(lowest)));
    QVERIFY(!view->statusText().contains(QStringLiteral("alike")));
    QCOMPARE(view->levelBox()->value(), 1);  // the chosen level stays
    QVERIFY(darkPixels(view->panels()) > 100);
}

void HnnViewsTest::softRegionsOfAGraphWorldAreSmallGraphs() {
    // A setup built here, viewed outside an editor (no undo stack needed).
    FWRoot root;
    auto* world = new GraphWorld(QStringLiteral("graph"), &root);
    RandomGraphSpec spec;
    spec.positions = 12;
    spec.diameter = 5;
    world->setGeneration(spec, 3);
    auto* graph = new FactorGraph(QStringLiteral("hnn"), &root);
    buildHnnGraph(*graph, 12, 4, {12, 6, 3});
    auto* trainer = new HnnTrainer(QStringLiteral("trainer"), &root);
    trainer->setGraph(graph);
    trainer->setWorld(world);
    trainer->createNodeTrainers();
    trainer->setTrainingSteps(2000);
    trainer->setEvaluationInterval(0);
    trainer->setPhaseTwoStart(1000);
    std::unique_ptr<BasicSerializableVisualizer> base(
        ViewRegistry::instance().createVisualizer(trainer, QStringLiteral("regions"), nullptr, nullptr));
    auto* view = qobject_cast<HnnSoftRegionsVisualizer*>(base.get());
    QVERIFY(view);
    view->resize(600, 420);
    view->show();
    QCOMPARE(view->panelCount(), 3);
    HnnGraphBinding(*graph).store(trainHnnGraph(*trainer).network);
    waitForCoalescedDelivery();
    QCOMPARE(view->panelCount(), 3);
    // Each state has a position it answers most (1) and weaker ones.
    for (int s = 0; s < 3; ++s) {
        double top = 0, low = 1;
        for (int p = 0; p < 12; ++p) {
            top = std::max(top, view->shownActivation(s, p));
            low = std::min(low, view->shownActivation(s, p));
        }
        QCOMPARE(top, 1.0);
        QVERIFY(low < 1.0);
    }
    QVERIFY(darkPixels(view->panels()) > 50);
}

void HnnViewsTest::experimentViewRunsTwoWorldsAndShowsItsMetrics() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("hnn-random.xml"))));
    EditorContext* context = window.context();
    auto* experiment = findFirst<HnnExperiment>(context->root());
    QVERIFY(experiment);
    experiment->setTrainingSteps(4000);
    experiment->setEvaluationInterval(1000);
    experiment->setPhaseTwoStart(2000);
    auto* view = openView<HnnExperimentVisualizer>(window, experiment, QStringLiteral("experiment"));
    QVERIFY(view);
    QCOMPARE(view->worldsBox()->value(), 8);  // min(1000, 8)
    typeInto(view->worldsBox(), 2);
    QCOMPARE(view->worldsBox()->value(), 2);
    const int commands = context->undoStack()->count();
    click(view, QStringLiteral("runHnnExperiment"));
    QVERIFY(view->isRunning());
    QVERIFY2(view->waitUntilIdle(30000), "the run ends");
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));
    QCOMPARE(view->shownMetrics().value(QStringLiteral("runs")).toInt(), 2);
    QCOMPARE(view->shownMetric(QStringLiteral("runs")), QStringLiteral("2"));
    for (const QString& key : {QStringLiteral("final_penalty"), QStringLiteral("median_penalty"),
                               QStringLiteral("runs_converged")})
        QVERIFY2(!view->shownMetric(key).isEmpty(), qPrintable(key));
    QCOMPARE(view->progressBar()->value(), 2);
    QCOMPARE(view->progressBar()->maximum(), 2);
    if (view->shownMetrics().value(QStringLiteral("runs_converged")).toInt() > 0) {
        QCOMPARE(view->chart()->pointCount(0), 4);  // an evaluation every 1000 steps
    }
    // Nothing in the setup changed.
    QVERIFY(experiment->metrics().isEmpty());
    QCOMPARE(context->undoStack()->count(), commands);
}

void HnnViewsTest::penaltyChartKeepsItsAxisTitlesWholeInASmallDock() {
    // The chart as small as its dock lets it be: seven legend entries take
    // rows below the plot, which then is shorter than "path penalty".
    HnnPenaltyChart chart(QStringLiteral("Path penalty by goal distance"));
    chart.append(1000, {50, 40, 30, 20, 10, 5, 2});
    chart.resize(chart.minimumSizeHint());
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    QApplication::processEvents();
    auto* view = dynamic_cast<ChartView*>(chart.findChild<QtCharts::QChartView*>());
    QVERIFY(view);
    QTRY_VERIFY(view->axisTitleShortfall().height <= 0 && view->axisTitleShortfall().width <= 0);
    // What Qt Charts draws: both axis titles whole (it elides with "...").
    QApplication::processEvents();
    QStringList titles;
    for (QGraphicsItem* item : view->scene()->items())
        if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text && text->isVisible())
            if (const QString shown = text->toPlainText();
                shown.startsWith(QLatin1String("path")) || shown.startsWith(QLatin1String("training")))
                titles << shown;
    titles.sort();
    QCOMPARE(titles, QStringList({QStringLiteral("path penalty"), QStringLiteral("training steps")}));
}

std::unique_ptr<QObject> makeHnnViewsTest() { return std::make_unique<HnnViewsTest>(); }

#include "HnnViewsTest.moc"
