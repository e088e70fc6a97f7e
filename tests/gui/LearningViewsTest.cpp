// The learning and pendulum views: each visualizer comes from
// the registry for its model type and shows the model's data; the trainer
// dock trains on a worker thread, can be stopped, and shows errors.
#include "GuiTestSupport.h"

#include "control/PendulumController.h"
#include "control/PendulumEvaluation.h"
#include "control/PendulumExperiment.h"
#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/views/ViewRegistry.h"
#include "gui/visualizers/DataVariableEncodingVisualizer.h"
#include "gui/visualizers/ExperimentVisualizer.h"
#include "gui/visualizers/GraphTrainerVisualizer.h"
#include "gui/visualizers/LogLikelihoodPlotVisualizer.h"
#include "gui/visualizers/ObservedMessagesVisualizer.h"
#include "gui/visualizers/PendulumVisualizer.h"
#include "gui/visualizers/TracePlotVisualizer.h"
#include "trainers/CountingTrainer.h"
#include "trainers/GraphTrainer.h"

#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>

#include <memory>

namespace {
template <class T>
T* findNamed(FWSerializable* object, const QString& name) {
    if (!object) return nullptr;
    if (auto* t = dynamic_cast<T*>(object); t && object->name() == name) return t;
    for (FWSerializable* child : object->children())
        if (T* found = findNamed<T>(child, name)) return found;
    return nullptr;
}

template <class View>
std::unique_ptr<View> createView(FWSerializable* object, const QString& kind, EditorContext* context) {
    BasicSerializableVisualizer* v = ViewRegistry::instance().createVisualizer(object, kind, context, nullptr);
    if (v && context && !v->context()) v->setContext(context);
    auto* view = dynamic_cast<View*>(v);
    if (!view) delete v;
    return std::unique_ptr<View>(view);
}

void waitForCoalescedDelivery() { QTest::qWait(3 * ChangeCoalescer::intervalMs); }
}  // namespace

class LearningViewsTest : public QObject {
    Q_OBJECT
private slots:
    void pendulumViewIsRegisteredForBothPendulums();
    void pendulumViewShowsTheStateAfterSetState();
    void pendulumControllerRunsLiveAndRecords();
    void pendulumControllerMissingIsShown();
    void serialPendulumConnectsFromItsView();
    void tracePlotFollowsTheRecording();
    void encodingViewShowsTheMessage();
    void encodingViewNeverSeesAnEmptyRange();
    void trainerDockTrainsNRoundsOnAWorker();
    void trainerDockStopCancels();
    void afterAStoppedContinuousRunTheProgressAgreesWithTheRounds();
    void trainerDockShowsAnErrorAndKeepsTheWindow();
    void experimentRunsOnAWorkerAndShowsItsMetrics();
    void pendulumWorkflowExploreTrainControlEvaluate();
    void inputAndOutputPanelShowsTheChosenObservedVariables();
    void aViewDockKeepsItsWidthWhenItsStatusTextGrows();
};

void LearningViewsTest::pendulumViewIsRegisteredForBothPendulums() {
    for (const QString& type : {QStringLiteral("SimulatedPendulum"), QStringLiteral("SerialPendulum")}) {
        const auto kinds = ViewRegistry::instance().visualizersFor(type);
        QVERIFY(!kinds.empty());
        QCOMPARE(kinds.front().kind, QStringLiteral("pendulum"));
        bool trace = false;
        for (const auto& k : kinds) trace = trace || k.kind == QLatin1String("trace");
        QVERIFY2(trace, "a pendulum is a DataModel and gets the trace plot too");
    }
    QCOMPARE(ViewRegistry::instance().visualizersFor(QStringLiteral("GraphTrainer")).front().kind,
             QStringLiteral("trainer"));
    QCOMPARE(ViewRegistry::instance().visualizersFor(QStringLiteral("DataVariable")).front().kind,
             QStringLiteral("encoding"));
}

void LearningViewsTest::pendulumViewShowsTheStateAfterSetState() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    QVERIFY(pendulum);
    auto view = createView<PendulumVisualizer>(pendulum, QString(), window.context());
    QVERIFY(view);
    view->resize(400, 420);
    view->show();
    pendulum->setState(90.0, 0.0);
    pendulum->contentsChanged();
    waitForCoalescedDelivery();
    QVERIFY(std::abs(view->shownAngle() - 90.0) < 1e-6);
    QVERIFY2(view->shownText().contains(QStringLiteral("angle 90.0°")), qPrintable(view->shownText()));
    QVERIFY(view->shownStatus().contains(QStringLiteral("ok")));
    view->setTargetDegrees(-30);
    QCOMPARE(view->targetDegrees(), 330.0);
    // And in the window, from the menu's registry lookup.
    QVERIFY(window.openVisualizer(pendulum, QStringLiteral("pendulum")));
}

void LearningViewsTest::pendulumControllerRunsLiveAndRecords() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    QVERIFY(pendulum);
    pendulum->setRecording(true);
    auto view = createView<PendulumVisualizer>(pendulum, QStringLiteral("pendulum"), window.context());
    QVERIFY(view);
    QVERIFY(view->findController());
    view->setTargetDegrees(120);
    const double before = pendulum->simulatedSeconds();
    QVERIFY2(view->setControllerRunning(true), qPrintable(view->lastError()));
    QVERIFY(view->isControllerRunning());
    FactorGraph* graph = view->findController()->graph();
    QVERIFY(graph);
    QVERIFY(window.context()->isBusy(graph));
    // The loop runs on its own thread; the pendulum and the controller are
    // its while it runs, so the test reads the view's copy of its state.
    QVERIFY(window.context()->isBusy(pendulum));
    QTRY_VERIFY_WITH_TIMEOUT(view->loopSteps() >= 4, 5000);
    // Stop returns at once; the loop ends after its step and the display
    // tick frees what it used.
    QVERIFY(view->setControllerRunning(false));
    QTRY_VERIFY_WITH_TIMEOUT(!view->isControllerRunning(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!window.context()->isBusy(graph), 5000);
    QVERIFY(!window.context()->isBusy(pendulum));
    QVERIFY(pendulum->recordedSteps() >= 4);
    QVERIFY(pendulum->simulatedSeconds() > before);
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));
}

void LearningViewsTest::pendulumControllerMissingIsShown() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* pendulum = new SimulatedPendulum(QStringLiteral("lonely"), window.context()->root());
    auto view = createView<PendulumVisualizer>(pendulum, QString(), window.context());
    QVERIFY(view);
    QVERIFY(!view->setControllerRunning(true));
    QVERIFY(!view->isControllerRunning());
    QVERIFY(view->lastError().contains(QStringLiteral("PendulumController")));

    // A controller without a graph: refused with the controller's own message.
    auto* controller = new PendulumController(QStringLiteral("ctl"), window.context()->root());
    controller->setConnectedSerializable(QStringLiteral("pendulum"), pendulum);
    QCOMPARE(view->findController(), controller);
    QVERIFY(!view->setControllerRunning(true));
    QVERIFY(!view->isControllerRunning());
    QVERIFY2(view->lastError().startsWith(QStringLiteral("Cannot run the controller: 'ctl'")), qPrintable(view->lastError()));
    // Named as the user named it, not by its id.
    QVERIFY2(!view->lastError().contains(QStringLiteral("object ")), qPrintable(view->lastError()));

    // A serial pendulum gets the same view, with its connection status.
    auto* serial = new SerialPendulum(QStringLiteral("serial"), window.context()->root());
    auto serialView = createView<PendulumVisualizer>(serial, QString(), window.context());
    QVERIFY(serialView);
    QVERIFY2(serialView->shownStatus().contains(serial->status()), qPrintable(serialView->shownStatus()));
    QVERIFY(serialView->shownStatus().contains(QStringLiteral("SerialPendulum")));
}

void LearningViewsTest::serialPendulumConnectsFromItsView() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* simulated = new SimulatedPendulum(QStringLiteral("sim"), window.context()->root());
    auto simView = createView<PendulumVisualizer>(simulated, QString(), window.context());
    QVERIFY(!simView->findChild<QPushButton*>(QStringLiteral("connectDevice"))->isVisibleTo(simView.get()));

    auto* serial = new SerialPendulum(QStringLiteral("serial"), window.context()->root());
    serial->setDevicePath(QStringLiteral("/nonexistent/ttyFGC"));
    auto view = createView<PendulumVisualizer>(serial, QString(), window.context());
    auto* button = view->findChild<QPushButton*>(QStringLiteral("connectDevice"));
    QVERIFY(button && button->isVisibleTo(view.get()));
    QCOMPARE(button->text(), QStringLiteral("Connect"));
    // A missing device: a clear error, still disconnected.
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY2(view->lastError().startsWith(QStringLiteral("Cannot connect")), qPrintable(view->lastError()));
    QVERIFY2(view->lastError().contains(QStringLiteral("/nonexistent/ttyFGC")), qPrintable(view->lastError()));
    QVERIFY2(!view->lastError().contains(QStringLiteral("object ")), qPrintable(view->lastError()));
    QVERIFY(!serial->isOpen());
    QCOMPARE(button->text(), QStringLiteral("Connect"));

    // A pseudo-terminal stands in for the pendulum's USB serial port.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    QVERIFY(master >= 0);
    QVERIFY(::grantpt(master) == 0 && ::unlockpt(master) == 0);
    serial->setDevicePath(QString::fromLocal8Bit(::ptsname(master)));
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));
    QVERIFY(serial->isOpen());
    QCOMPARE(button->text(), QStringLiteral("Disconnect"));
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(!serial->isOpen());
    QCOMPARE(button->text(), QStringLiteral("Connect"));
    ::close(master);
}

void LearningViewsTest::tracePlotFollowsTheRecording() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* model = new RecordedDataModel(QStringLiteral("trace"), window.context()->root());
    model->setQuantities({QStringLiteral("x"), QStringLiteral("y")});
    for (int i = 0; i < 30; ++i) model->appendDataPoint({double(i), 2.0 * i});
    auto view = createView<TracePlotVisualizer>(model, QString(), window.context());
    QVERIFY(view);
    QCOMPARE(view->seriesCount(), 2);
    QCOMPARE(view->seriesLength(0), model->recordedSteps());
    QCOMPARE(view->seriesLength(1), 30);
    QCOMPARE(view->seriesValue(1, 29), 58.0);
    // Appended without a notification: the poll picks it up.
    for (int i = 30; i < 45; ++i) model->appendDataPoint({double(i), 2.0 * i});
    QTRY_COMPARE_WITH_TIMEOUT(view->seriesLength(0), 45, 3000);
    // A window of the last 20 steps, then scrolled back to the start.
    view->setWindowSteps(20);
    QCOMPARE(view->seriesLength(0), 20);
    QCOMPARE(view->seriesValue(0, 19), 44.0);
    view->setFirstStep(0);
    QCOMPARE(view->seriesValue(0, 0), 0.0);
    model->appendDataPoint({100.0, 200.0});
    model->contentsChanged();
    waitForCoalescedDelivery();
    QCOMPARE(view->firstShownStep(), 0);  // scrolled back: it stays there
    view->setFirstStep(-1);
    QCOMPARE(view->seriesValue(0, 19), 100.0);
}

void LearningViewsTest::encodingViewShowsTheMessage() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* model = new RecordedDataModel(QStringLiteral("data"), window.context()->root());
    DataVariable* v = model->addVariable(QStringLiteral("X"), QStringLiteral("x"), 8, -1.0, 1.0);
    v->setEncoding(DataVariable::Encoding::PopulationCode);
    v->setDecay(0.5);
    auto view = createView<DataVariableEncodingVisualizer>(v, QString(), window.context());
    QVERIFY(view);
    for (double x : {-1.0, -0.3, 0.0, 0.42, 1.0}) {
        view->setValue(x);
        const std::vector<double> expected = v->encode(x);
        const std::vector<double> bars = view->shownBars();
        QCOMPARE(bars.size(), expected.size());
        for (std::size_t i = 0; i < bars.size(); ++i) QVERIFY(std::abs(bars[i] - expected[i]) < 1e-12);
        QCOMPARE(view->decodedValue(), v->decode(expected));
    }
    // The encoding changes: the view follows.
    v->setEncoding(DataVariable::Encoding::SingleState);
    waitForCoalescedDelivery();
    view->setValue(0.42);
    QCOMPARE(view->shownBars().size(), std::size_t(8));
    QCOMPARE(view->shownBars()[static_cast<std::size_t>(v->stateOf(0.42))], 1.0);
}

// An empty range cannot be set (DataVariable::setRange refuses it), so the
// view always has a message to show.
void LearningViewsTest::encodingViewNeverSeesAnEmptyRange() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* model = new RecordedDataModel(QStringLiteral("data"), window.context()->root());
    DataVariable* v = model->addVariable(QStringLiteral("X"), QStringLiteral("x"), 4, 0.0, 1.0);
    bool refused = false;
    try {
        v->setRange(v->minimum(), v->minimum());
    } catch (const FWError&) {
        refused = true;
    }
    QVERIFY(refused);
    auto view = createView<DataVariableEncodingVisualizer>(v, QString(), window.context());
    QVERIFY(view);
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));
    QCOMPARE(view->shownBars().size(), std::size_t(4));
}

void LearningViewsTest::trainerDockTrainsNRoundsOnAWorker() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    auto* trainer = findNamed<GraphTrainer>(window.context()->root(), QStringLiteral("trainer"));
    QVERIFY(pendulum && trainer && trainer->graph());
    pendulum->explore(400);
    const int recorded = pendulum->recordedSteps();
    QVERIFY(recorded >= 400);
    FactorNode* factor = trainer->graph()->factors().front();
    const std::vector<double> tableBefore = factor->table();

    QVERIFY(window.openVisualizer(trainer, QStringLiteral("trainer")));
    GraphTrainerVisualizer* dock = nullptr;
    for (BasicSerializableVisualizer* v : window.visualizers())
        if (auto* d = dynamic_cast<GraphTrainerVisualizer*>(v)) dock = d;
    QVERIFY(dock);
    auto plot = createView<LogLikelihoodPlotVisualizer>(trainer, QStringLiteral("loglikelihood"), window.context());
    QVERIFY(plot);
    QCOMPARE(plot->pointCount(), 0);

    const int n = 3;
    dock->stepsBox()->setValue(n);
    QSignalSpy finished(dock, &GraphTrainerVisualizer::trainingFinished);
    QVERIFY2(dock->trainSteps(), qPrintable(dock->lastError()));
    QVERIFY(dock->isRunning());
    // Structural edits of the graph are refused meanwhile; the GUI runs on.
    QVERIFY(window.context()->isBusy(trainer->graph()));
    QVERIFY(window.context()->refuseIfBusy(factor, QStringLiteral("delete")));
    QVERIFY(dock->waitUntilIdle(60000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.front().at(0).toBool(), true);
    QVERIFY2(dock->lastError().isEmpty(), qPrintable(dock->lastError()));
    QCOMPARE(dock->roundsThisRun(), n);
    QCOMPARE(trainer->stepsDone(), n);
    QCOMPARE(int(trainer->logLikelihoodHistory().size()), n);
    QVERIFY(!window.context()->isBusy(trainer->graph()));
    QVERIFY(factor->table() != tableBefore);  // the trained table came back
    waitForCoalescedDelivery();
    QCOMPARE(plot->pointCount(), n);
    QCOMPARE(dock->plot()->pointCount(), n);
    QVERIFY(dock->shownLogLikelihood().contains(QString::number(trainer->logLikelihoodHistory().back(), 'g', 8)));
    QCOMPARE(pendulum->recordedSteps(), recorded);  // the data is kept

    // The run is one undo step: undo restores the tables and the trainer's
    // state before it, redo the trained ones.
    const std::vector<double> trained = factor->table();
    QUndoStack* stack = window.context()->undoStack();
    QVERIFY(stack->undoText().startsWith(QStringLiteral("Train 'trainer'")));
    QVERIFY(window.context()->undo());
    QCOMPARE(factor->table(), tableBefore);
    QCOMPARE(trainer->stepsDone(), 0);
    QVERIFY(trainer->logLikelihoodHistory().empty());
    QVERIFY(window.context()->redo());
    QCOMPARE(factor->table(), trained);
    QCOMPARE(trainer->stepsDone(), n);
    QCOMPARE(int(trainer->logLikelihoodHistory().size()), n);
    // While a job uses the graph, its undo is refused in one place.
    window.context()->setBusy(trainer->graph()->id(), true);
    QVERIFY(!window.context()->undo());
    QCOMPARE(factor->table(), trained);
    window.context()->setBusy(trainer->graph()->id(), false);
    QVERIFY(window.context()->undo());
    QCOMPARE(factor->table(), tableBefore);
}

void LearningViewsTest::trainerDockStopCancels() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    auto* trainer = findNamed<GraphTrainer>(window.context()->root(), QStringLiteral("trainer"));
    QVERIFY(pendulum && trainer);
    pendulum->explore(300);
    auto dock = createView<GraphTrainerVisualizer>(trainer, QStringLiteral("trainer"), window.context());
    QVERIFY(dock);
    QVERIFY(dock->startContinuous());
    QTRY_VERIFY_WITH_TIMEOUT(dock->roundsThisRun() >= 2, 30000);
    dock->stop();
    QVERIFY(dock->waitUntilIdle(30000));
    QVERIFY(!dock->isRunning());
    QVERIFY(dock->lastError().isEmpty());
    QCOMPARE(trainer->stepsDone(), dock->roundsThisRun());
    QCOMPARE(int(trainer->logLikelihoodHistory().size()), dock->roundsThisRun());
    QVERIFY(!window.context()->isBusy(trainer));
    // Idle: Stop does nothing, a second run starts again.
    const int stepsBefore = trainer->stepsDone();
    dock->stop();
    QVERIFY(dock->start(1));
    QVERIFY(dock->waitUntilIdle(30000));
    QCOMPARE(dock->roundsThisRun(), 1);
    QCOMPARE(trainer->stepsDone(), stepsBefore + 1);
    QCOMPARE(int(trainer->logLikelihoodHistory().size()), stepsBefore + 1);
}

void LearningViewsTest::afterAStoppedContinuousRunTheProgressAgreesWithTheRounds() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    auto* trainer = findNamed<GraphTrainer>(window.context()->root(), QStringLiteral("trainer"));
    QVERIFY(pendulum && trainer);
    pendulum->explore(300);
    auto dock = createView<GraphTrainerVisualizer>(trainer, QStringLiteral("trainer"), window.context());
    QVERIFY(dock);
    dock->show();
    auto* progress = dock->findChild<QProgressBar*>(QStringLiteral("trainingProgress"));
    QVERIFY(progress);
    auto shows = [&dock](const QString& text) {
        for (QLabel* l : dock->findChildren<QLabel*>())
            if (l->isVisible() && l->text() == text) return true;
        return false;
    };
    // Two continuous runs, each stopped with the button: the bar counts the
    // run's rounds (not a full 100 %), the message says the same and the
    // trainer's total.
    for (int run = 0; run < 2; ++run) {
        QVERIFY(GuiTest::clickButton(dock.get(), QStringLiteral("startTraining")));
        QTRY_VERIFY_WITH_TIMEOUT(dock->roundsThisRun() >= 2, 30000);
        QVERIFY(GuiTest::clickButton(dock.get(), QStringLiteral("stopTraining")));
        QVERIFY(dock->waitUntilIdle(30000));
        const int rounds = dock->roundsThisRun();
        QCOMPARE(progress->value(), rounds);
        QCOMPARE(progress->text(), QStringLiteral("%1 rounds, stopped").arg(rounds));
        QCOMPARE(int(trainer->logLikelihoodHistory().size()), trainer->stepsDone());
        const QString message =
            QStringLiteral("Training stopped after %1 rounds; %2 done in total").arg(rounds).arg(trainer->stepsDone());
        QVERIFY2(shows(message), qPrintable(message));
    }
    // Train N counts towards its N.
    dock->stepsBox()->setValue(2);
    QVERIFY(GuiTest::clickButton(dock.get(), QStringLiteral("trainSteps")));
    QVERIFY(dock->waitUntilIdle(30000));
    QCOMPARE(progress->text(), QStringLiteral("2 of 2 rounds"));
}

void LearningViewsTest::trainerDockShowsAnErrorAndKeepsTheWindow() {
    MainWindow window;
    GuiTest::prepare(window);
    EditorContext* context = window.context();
    FWSerializable* root = context->root();
    auto* data = new RecordedDataModel(QStringLiteral("data"), root);
    data->setQuantities({QStringLiteral("x")});
    for (int i = 0; i < 5; ++i) data->appendDataPoint({double(i)});
    auto* graph = new FactorGraph(QStringLiteral("g"), root);
    VariableNode* a = graph->addVariable(QStringLiteral("a"), 3);
    FactorNode* f = graph->addFactor(QStringLiteral("f"), {a});
    auto* trainer = new GraphTrainer(QStringLiteral("t"), root);
    trainer->setGraph(graph);
    trainer->setDataModel(data);
    auto* counting = new CountingTrainer(QStringLiteral("c"), trainer);
    counting->setFactor(f);  // 'a' is not observed anywhere: nothing to learn

    auto dock = createView<GraphTrainerVisualizer>(trainer, QStringLiteral("trainer"), context);
    QVERIFY(dock);
    QSignalSpy status(context, &EditorContext::statusMessage);
    QVERIFY(!dock->trainSteps());
    QVERIFY(!dock->isRunning());
    QVERIFY2(!dock->lastError().isEmpty(), "the error is shown in the dock");
    // Objects are named by name, not by id and class.
    QCOMPARE(dock->lastError(),
             QStringLiteral("Cannot train 't': trainer 'c': the graph has no observed variable; nothing to learn"));
    QVERIFY(status.count() >= 1);
    QVERIFY(status.back().at(0).toString().contains(dock->lastError()));
    QVERIFY(!context->isBusy(graph));
    QCOMPARE(data->recordedSteps(), 5);
    QCOMPARE(trainer->stepsDone(), 0);
    QVERIFY(window.isVisible());
}

void LearningViewsTest::experimentRunsOnAWorkerAndShowsItsMetrics() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* experiment = findNamed<PendulumExperiment>(window.context()->root(), QStringLiteral("pendulum-a"));
    QVERIFY(experiment && experiment->evaluation() && experiment->pendulum());
    experiment->setTrainingPoints(300);
    experiment->evaluation()->setTargetCount(3);
    auto view = createView<ExperimentVisualizer>(experiment, QString(), window.context());
    QVERIFY(view);
    QSignalSpy finished(view.get(), &ExperimentVisualizer::experimentFinished);
    QVERIFY(view->start());
    QVERIFY(view->isRunning());
    QVERIFY(view->waitUntilIdle(120000));
    QCOMPARE(finished.count(), 1);
    QVERIFY2(finished.front().at(0).toBool(), qPrintable(view->lastError()));
    QVERIFY(view->shownMetrics().contains(QStringLiteral("average_angle_deviation_deg")));
    // 3 targets of 2.5 s at 50 ms a step.
    QVERIFY2(view->deviationPoints() >= 3 * 50 - 3, qPrintable(QString::number(view->deviationPoints())));
    QCOMPARE(experiment->pendulum()->recordedSteps(), 0);  // the setup itself is unchanged
}

// The dissertation's loop from the shipped example, through the widgets a
// user clicks: Explore (progress, one undo step) -> Train (the trainer
// dock) -> Run controller (the button becomes Stop; the controller's
// evidence is cleared afterwards) -> Evaluate (the experiment view, its
// target count set there); Recording is a toggle.
void LearningViewsTest::pendulumWorkflowExploreTrainControlEvaluate() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    FWRoot* root = window.context()->root();
    auto* pendulum = findNamed<SimulatedPendulum>(root, QStringLiteral("pendulum"));
    auto* trainer = findNamed<GraphTrainer>(root, QStringLiteral("trainer"));
    auto* experiment = findNamed<PendulumExperiment>(root, QStringLiteral("pendulum-a"));
    QVERIFY(pendulum && trainer && experiment && experiment->evaluation());
    QUndoStack* stack = window.context()->undoStack();

    // Explore.
    QVERIFY(window.openVisualizer(pendulum, QStringLiteral("pendulum")));
    PendulumVisualizer* view = nullptr;
    for (BasicSerializableVisualizer* v : window.visualizers())
        if (auto* p = dynamic_cast<PendulumVisualizer*>(v)) view = p;
    QVERIFY(view);
    auto* points = view->findChild<QSpinBox*>(QStringLiteral("explorePoints"));
    auto* explore = view->findChild<QPushButton*>(QStringLiteral("explorePendulum"));
    QVERIFY(points && explore);
    const int before = pendulum->recordedSteps();
    points->setValue(1500);
    QTest::mouseClick(explore, Qt::LeftButton);
    QVERIFY(view->isExploring() || pendulum->recordedSteps() == before + 1500);
    QVERIFY(window.context()->isBusy(pendulum) || !view->isExploring());
    QTRY_VERIFY_WITH_TIMEOUT(!view->isExploring() && explore->text() == QStringLiteral("Explore"), 60000);
    QCOMPARE(pendulum->recordedSteps(), before + 1500);
    QVERIFY(!window.context()->isBusy(pendulum));
    QCOMPARE(stack->undoText(), QStringLiteral("Explore 1500 points on 'pendulum'"));
    stack->undo();
    QCOMPARE(pendulum->recordedSteps(), before);
    stack->redo();
    QCOMPARE(pendulum->recordedSteps(), before + 1500);

    // Train.
    QVERIFY(window.openVisualizer(trainer, QStringLiteral("trainer")));
    GraphTrainerVisualizer* dock = nullptr;
    for (BasicSerializableVisualizer* v : window.visualizers())
        if (auto* d = dynamic_cast<GraphTrainerVisualizer*>(v)) dock = d;
    QVERIFY(dock);
    dock->stepsBox()->setValue(2);
    QVERIFY(GuiTest::clickButton(dock, QStringLiteral("trainSteps")));
    QVERIFY(dock->waitUntilIdle(60000));
    QVERIFY2(dock->lastError().isEmpty(), qPrintable(dock->lastError()));
    QCOMPARE(trainer->stepsDone(), 2);

    // Run controller, then stop it.
    auto* run = view->findChild<QPushButton*>(QStringLiteral("runController"));
    QVERIFY(run);
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY2(view->isControllerRunning(), qPrintable(view->lastError()));
    QCOMPARE(run->text(), QStringLiteral("Stop controller"));
    QTRY_VERIFY_WITH_TIMEOUT(view->loopSteps() >= 5, 20000);
    QTest::mouseClick(run, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!view->isControllerRunning() && run->text() == QStringLiteral("Run controller"), 20000);
    PendulumController* controller = view->findController();
    QVERIFY(controller);
    for (const QString& name : {controller->angleVariable(), controller->speedVariable(),
                                controller->futureAngleVariable()}) {
        auto* variable = findNamed<DataVariable>(root, name);
        QVERIFY2(variable && !variable->hasValue(), qPrintable(name));
    }

    // Recording is a toggle, undoable.
    auto* recording = view->findChild<QPushButton*>(QStringLiteral("pendulumRecording"));
    QVERIFY(recording);
    const bool wasRecording = pendulum->isRecording();
    QTest::mouseClick(recording, Qt::LeftButton);
    QCOMPARE(pendulum->isRecording(), !wasRecording);
    stack->undo();
    QCOMPARE(pendulum->isRecording(), wasRecording);
    QTRY_COMPARE(recording->isChecked(), wasRecording);  // the view follows the undo

    // Evaluate, with the number of targets set in the experiment view.
    experiment->setTrainingPoints(300);
    auto evaluate = createView<ExperimentVisualizer>(experiment, QString(), window.context());
    QVERIFY(evaluate);
    auto* targets = evaluate->findChild<QSpinBox*>(QStringLiteral("experimentTargets"));
    QVERIFY(targets);
    QCOMPARE(targets->value(), experiment->evaluation()->targetCount());
    targets->setValue(2);
    QCOMPARE(experiment->evaluation()->targetCount(), 2);
    QCOMPARE(stack->undoText().isEmpty(), false);
    QSignalSpy finished(evaluate.get(), &ExperimentVisualizer::experimentFinished);
    QVERIFY(GuiTest::clickButton(evaluate.get(), QStringLiteral("runExperiment")));
    QVERIFY(evaluate->waitUntilIdle(120000));
    QCOMPARE(finished.count(), 1);
    QVERIFY2(finished.front().at(0).toBool(), qPrintable(evaluate->lastError()));
    QVERIFY(evaluate->shownMetrics().contains(QStringLiteral("average_angle_deviation_deg")));
}

void LearningViewsTest::aViewDockKeepsItsWidthWhenItsStatusTextGrows() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    QVERIFY(pendulum);
    QDockWidget* dock = window.openVisualizer(pendulum, QStringLiteral("pendulum"));
    QVERIFY(dock);
    // A narrow dock, as a user may drag it.
    window.resizeDocks({dock}, {260}, Qt::Horizontal);
    QApplication::processEvents();
    const int width = dock->width();
    auto* view = dynamic_cast<PendulumVisualizer*>(dock->widget());
    QVERIFY(view);
    const QString before = view->shownText();
    pendulum->explore(3000);  // "recorded 3000 steps", a longer line
    pendulum->setState(123.4, -567.8);
    pendulum->contentsChanged();
    QTRY_VERIFY(view->shownText() != before);
    QApplication::processEvents();
    QCOMPARE(dock->width(), width);
}

// Fig. 3.21's panel on any graph that observes data: one row per observed
// variable the user keeps checked, input (evidence) and output (the
// factors' messages) side by side, following the data live.
void LearningViewsTest::inputAndOutputPanelShowsTheChosenObservedVariables() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml"))));
    auto* pendulum = findNamed<SimulatedPendulum>(window.context()->root(), QStringLiteral("pendulum"));
    auto* graph = findNamed<FactorGraph>(window.context()->root(), QStringLiteral("graph"));
    QVERIFY(pendulum && graph);
    QVERIFY(window.openVisualizer(graph, QStringLiteral("messages-io")));
    ObservedMessagesVisualizer* panel = nullptr;
    for (BasicSerializableVisualizer* v : window.visualizers())
        if (auto* p = dynamic_cast<ObservedMessagesVisualizer*>(v)) panel = p;
    QVERIFY(panel);
    QStringList shown;
    for (const auto& row : panel->rows()) shown << row.name;
    QCOMPARE(shown, QStringList({QStringLiteral("A"), QStringLiteral("S"), QStringLiteral("M"), QStringLiteral("A+1")}));
    for (const auto& row : panel->rows()) QVERIFY2(row.input.empty(), qPrintable(row.name));  // no evidence yet

    // The user unchecks S: its row goes.
    QListWidget* chooser = panel->chooser();
    QCOMPARE(chooser->count(), 4);
    QListWidgetItem* speed = chooser->findItems(QStringLiteral("S"), Qt::MatchExactly).value(0);
    QVERIFY(speed);
    chooser->setFocus();
    chooser->setCurrentItem(speed);
    QTest::keyClick(chooser, Qt::Key_Space);
    QCOMPARE(speed->checkState(), Qt::Unchecked);
    shown.clear();
    for (const auto& row : panel->rows()) shown << row.name;
    QCOMPARE(shown, QStringList({QStringLiteral("A"), QStringLiteral("M"), QStringLiteral("A+1")}));

    // Evidence from the pendulum and an inference fill both charts.
    pendulum->setState(90.0, 0.0);
    pendulum->setLiveValues({90.0, 0.0, 0.0});
    graph->runInference();
    graph->contentsChanged();
    pendulum->contentsChanged();
    QTRY_VERIFY(!panel->rows().empty() && !panel->rows().front().input.empty());
    QVERIFY(!panel->rows().front().output.empty());
    QVERIFY2(panel->rows().front().inputValue != QStringLiteral("—"), qPrintable(panel->rows().front().inputValue));
}

// Under ASan/LSan: Qt 5.15's offscreen platform plugin never frees the
// screen and cursor it creates inside QApplication's constructor; only that
// allocation site is suppressed. Qt is built without frame pointers, so the
// slow unwinder is needed to see the site. (No effect without sanitizers.)
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
    return "leak:QGuiApplicationPrivate::createPlatformIntegration\n";
}
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

// Its own executable (test_gui_learning), like test_gui: `test_gui_learning [QTest options]`.
int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FGControlTests"));
    LearningViewsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "LearningViewsTest.moc"
