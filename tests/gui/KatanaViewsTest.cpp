// The Katana views: the arm view (two projections, jogging through the
// collision filter, Recording as an undo step, reaching movements as a job
// and one undo step) and the message panel of a graph that observes the arm.
#include "GuiTestSupport.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/SerialKatana.h"
#include "datasources/katana/SimulatedKatana.h"
#include "support/EmulatorProcess.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/jobs/InferenceRunner.h"
#include "gui/views/ViewRegistry.h"
#include "control/katana/KatanaExperiment.h"
#include "gui/visualizers/KatanaArmVisualizer.h"
#include "gui/visualizers/KatanaExperimentVisualizer.h"
#include "gui/visualizers/KatanaMessagesVisualizer.h"

#include <QDialog>
#include <QDockWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>
#include <numeric>

class KatanaViewsTest : public QObject {
    Q_OBJECT
private slots:
    void viewsAreOfferedWhereTheyFit();
    void armViewDrawsAndItsTipFollowsASlider();
    void joggingWithRecordingOnGrowsTheTraceAndTheRecordingToggleIsUndoable();
    void aMoveIntoTheTableShowsTheFiltersReason();
    void reachingMovementsRunAsAJobAndOneUndoStep();
    void reachingMovementsFromTheButtonCanBeCancelledAndRepeatSeeds();
    void messagePanelShowsInputsAndOutputsOfTheSevenVariables();
    void messagePanelFollowsTheEditorsInference();
    void messagePanelOfAGraphWithoutAnArmSaysSo();
    void experimentViewRunsAShortExperimentOnACopy();
    void aSerialArmConnectsJogsAndDisconnectsFromTheView();
};

namespace {
constexpr double pi = 3.14159265358979323846;

template <class View>
View* openView(MainWindow& window, FWSerializable* object, const QString& kind) {
    QDockWidget* dock = window.openVisualizer(object, kind);
    if (!dock) return nullptr;
    dock->setFloating(true);
    dock->resize(900, 720);
    QApplication::processEvents();
    return qobject_cast<View*>(dock->widget());
}

int darkPixels(QWidget* widget) {
    const QImage image = widget->grab().toImage();
    int dark = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (qGray(image.pixel(x, y)) < 140) ++dark;
    return dark;
}

// A simulated arm in the window's setup, its view open.
KatanaArmVisualizer* openArm(MainWindow& window, SimulatedKatana*& arm) {
    GuiTest::prepare(window);
    arm = new SimulatedKatana(QStringLiteral("arm"), window.context()->root());
    return openView<KatanaArmVisualizer>(window, arm, QStringLiteral("arm"));
}

double distance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

bool waitUntilAtRest(KatanaArmVisualizer* view) {
    QElapsedTimer clock;
    clock.start();
    while (view->isStepping() && clock.elapsed() < 20000) QTest::qWait(20);
    QTest::qWait(3 * ChangeCoalescer::intervalMs);  // the last step's delivery
    return !view->isStepping();
}

// A graph with X, Y, Z, A1–A4 (10 states each) observing the arm's standard
// variables, and factors tying the position to the angles.
FactorGraph* graphObserving(SimulatedKatana* arm, FWSerializable* parent) {
    const std::vector<DataVariable*> variables = arm->createStandardVariables(10);
    auto* graph = new FactorGraph(QStringLiteral("katana-graph"), parent);
    std::vector<VariableNode*> nodes;
    for (DataVariable* d : variables) {
        VariableNode* v = graph->addVariable(d->name(), 10);
        v->setEvidenceSource(d);
        v->setObserved(true);
        nodes.push_back(v);
    }
    // Pairs that prefer equal state indices, so the outputs are not flat.
    std::vector<double> near(100);
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) near[static_cast<std::size_t>(i * 10 + j)] = std::exp(-std::abs(i - j));
    graph->addFactor(QStringLiteral("f_x"), {nodes[0], nodes[3]})->setTable(near);
    graph->addFactor(QStringLiteral("f_y"), {nodes[1], nodes[4]})->setTable(near);
    graph->addFactor(QStringLiteral("f_z"), {nodes[2], nodes[5]})->setTable(near);
    graph->addFactor(QStringLiteral("f_w"), {nodes[5], nodes[6]})->setTable(near);
    return graph;
}
}  // namespace

void KatanaViewsTest::viewsAreOfferedWhereTheyFit() {
    const auto armKinds = ViewRegistry::instance().visualizersFor(QStringLiteral("SimulatedKatana"));
    QVERIFY(!armKinds.empty());
    QCOMPARE(armKinds.front().kind, QStringLiteral("arm"));

    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    auto* plain = new FactorGraph(QStringLiteral("plain"), &root);
    plain->addVariable(QStringLiteral("a"), 2);
    FactorGraph* observing = graphObserving(arm, &root);
    auto kindsOf = [](const FWSerializable* object) {
        QStringList kinds;
        for (const auto& k : ViewRegistry::instance().visualizersFor(object)) kinds << k.kind;
        return kinds;
    };
    QVERIFY(!kindsOf(plain).contains(QStringLiteral("katana-messages")));
    QVERIFY(kindsOf(observing).contains(QStringLiteral("katana-messages")));
    QVERIFY(!ViewRegistry::instance().createVisualizer(plain, QStringLiteral("katana-messages"), nullptr, nullptr));
}

void KatanaViewsTest::armViewDrawsAndItsTipFollowsASlider() {
    MainWindow window;
    SimulatedKatana* arm = nullptr;
    KatanaArmVisualizer* view = openArm(window, arm);
    QVERIFY(view);
    QVERIFY2(darkPixels(view->drawing()) > 2000, "axes, table, column and links are drawn");
    const QPointF topBefore = view->tipMarkerInTopView();
    const katana::Point tipBefore = view->shownTip();

    // A1 up by 10° with the keyboard (PageUp is 100 tenths of a degree).
    QSlider* a1 = view->jointSlider(0);
    QVERIFY(a1);
    const int before = a1->value();
    QTest::keyClick(a1, Qt::Key_PageUp);
    QCOMPARE(a1->value(), before + 100);
    QVERIFY(view->isStepping());
    QVERIFY(waitUntilAtRest(view));
    QVERIFY(!arm->isMoving());
    QVERIFY(std::abs(arm->jointAngles()[0] - (before + 100) / (1800.0 / pi)) < 1e-3);
    const katana::Point tipAfter = view->shownTip();
    QVERIFY(std::hypot(tipAfter.x - tipBefore.x, tipAfter.y - tipBefore.y) > 10);
    QVERIFY2(distance(view->tipMarkerInTopView(), topBefore) > 3, "the tip's marker moved in the top view");
    QVERIFY(view->trailSize() > 2);
    QVERIFY(view->lastError().isEmpty());

    // A2 changes the height: the side view's marker moves.
    const QPointF sideBefore = view->tipMarkerInSideView();
    QSlider* a2 = view->jointSlider(1);
    a2->setValue(a2->value() + 150);
    QVERIFY(waitUntilAtRest(view));
    QVERIFY2(distance(view->tipMarkerInSideView(), sideBefore) > 3, "the tip's marker moved in the side view");

    // A Cartesian target marker shows up in the drawing.
    const int darkWithout = darkPixels(view->drawing());
    view->setTargetPoint({300, -300, 100});
    QVERIFY(view->targetPoint().has_value());
    QVERIFY(darkPixels(view->drawing()) != darkWithout);
    view->clearTargetPoint();
    QVERIFY(!view->targetPoint());
}

void KatanaViewsTest::joggingWithRecordingOnGrowsTheTraceAndTheRecordingToggleIsUndoable() {
    MainWindow window;
    SimulatedKatana* arm = nullptr;
    KatanaArmVisualizer* view = openArm(window, arm);
    QVERIFY(view);
    EditorContext* context = window.context();
    const int commands = context->undoStack()->count();
    QVERIFY(!view->recordingButton()->isChecked());
    QTest::mouseClick(view->recordingButton(), Qt::LeftButton);
    QVERIFY(arm->isRecording());
    QCOMPARE(context->undoStack()->count(), commands + 1);

    QSlider* a1 = view->jointSlider(0);
    a1->setValue(a1->value() + 300);  // 30°
    QVERIFY(waitUntilAtRest(view));
    const int recorded = arm->recordedSteps();
    QVERIFY2(recorded > 5, qPrintable(QString::number(recorded)));
    QVERIFY2(view->shownRecordedCount().contains(QString::number(recorded)), qPrintable(view->shownRecordedCount()));
    // Jogging itself is no undo step.
    QCOMPARE(context->undoStack()->count(), commands + 1);

    // Stop halts a move half-way.
    a1->setValue(a1->value() - 600);
    QTest::qWait(120);
    QVERIFY(arm->isMoving());
    QTest::mouseClick(view->stopButton(), Qt::LeftButton);
    QVERIFY(!view->isStepping());
    QVERIFY(!arm->isMoving());
    QTest::qWait(3 * ChangeCoalescer::intervalMs);
    QCOMPARE(a1->value(), static_cast<int>(std::lround(arm->targetAngles()[0] * 1800.0 / pi)));

    QVERIFY(context->undo());
    QVERIFY(!arm->isRecording());
    QTest::qWait(3 * ChangeCoalescer::intervalMs);
    QVERIFY(!view->recordingButton()->isChecked());
    const int kept = arm->recordedSteps();
    a1->setValue(a1->value() + 100);
    QVERIFY(waitUntilAtRest(view));
    QCOMPARE(arm->recordedSteps(), kept);

    // Switching Recording during a move does not end the move.
    a1->setValue(a1->value() + 400);
    QTest::qWait(80);
    QVERIFY(arm->isMoving());
    QTest::mouseClick(view->recordingButton(), Qt::LeftButton);
    QVERIFY(arm->isRecording());
    QVERIFY(arm->isMoving());
    QVERIFY(waitUntilAtRest(view));
    QVERIFY(std::abs(arm->jointAngles()[0] - a1->value() / (1800.0 / pi)) < 1e-3);
    QVERIFY(arm->recordedSteps() > kept);
}

void KatanaViewsTest::aMoveIntoTheTableShowsTheFiltersReason() {
    MainWindow window;
    GuiTest::prepare(window);
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), window.context()->root());
    arm->setPose({1.0, pi / 2, pi, 4.57});
    auto* view = openView<KatanaArmVisualizer>(window, arm, QStringLiteral("arm"));
    QVERIFY(view);
    // A2 down to its lowest angle swings the gripper into the table.
    QSlider* a2 = view->jointSlider(1);
    a2->setValue(a2->minimum());
    QVERIFY2(view->lastError().contains(QStringLiteral("collision filter")), qPrintable(view->lastError()));
    QVERIFY2(view->lastError().contains(QStringLiteral("table")), qPrintable(view->lastError()));
    auto* line = view->findChild<QLabel*>(QStringLiteral("katanaError"));
    QVERIFY(line && line->isVisible());
    // The slider shows where the filter lets the arm go, not the minimum.
    QVERIFY(a2->value() > a2->minimum());
    QVERIFY(waitUntilAtRest(view));
    QVERIFY(arm->isSafe(arm->trueAngles()));
    // A harmless move clears the line.
    QSlider* a1 = view->jointSlider(0);
    a1->setValue(a1->value() + 50);
    QVERIFY(view->lastError().isEmpty());
    QVERIFY(waitUntilAtRest(view));
}

void KatanaViewsTest::reachingMovementsRunAsAJobAndOneUndoStep() {
    MainWindow window;
    SimulatedKatana* arm = nullptr;
    KatanaArmVisualizer* view = openArm(window, arm);
    QVERIFY(view);
    EditorContext* context = window.context();
    const int commands = context->undoStack()->count();
    QSignalSpy finished(view, &KatanaArmVisualizer::reachingMovementsFinished);
    QVERIFY(view->recordReachingMovements(1200, 5));
    QVERIFY(view->isRecordingReachingMovements());
    QVERIFY(context->isBusy(arm));
    QVERIFY(!view->jointSlider(0)->isEnabled());
    QVERIFY(view->waitUntilIdle(60000));
    QCOMPARE(finished.count(), 1);
    QVERIFY2(finished.front().at(0).toBool(), qPrintable(view->lastError()));
    QCOMPARE(arm->recordedSteps(), 1200);
    QCOMPARE(view->progressBar()->value(), 1200);
    QVERIFY(!arm->isRecording());  // the run records whatever the toggle says
    QVERIFY(!context->isBusy(arm));
    QVERIFY(view->jointSlider(0)->isEnabled());
    QCOMPARE(context->undoStack()->count(), commands + 1);
    arm->validateTrace();
    const std::vector<double> trace = arm->trace();
    QVERIFY(context->undo());
    QCOMPARE(arm->recordedSteps(), 0);
    QVERIFY(context->redo());
    QVERIFY(arm->trace() == trace);
}

void KatanaViewsTest::reachingMovementsFromTheButtonCanBeCancelledAndRepeatSeeds() {
    MainWindow window;
    SimulatedKatana* arm = nullptr;
    KatanaArmVisualizer* view = openArm(window, arm);
    QVERIFY(view);
    EditorContext* context = window.context();
    const int commands = context->undoStack()->count();
    // The button asks for points and seed; the dialog is answered as a user would.
    QTimer::singleShot(0, [] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog);
        const QList<QSpinBox*> boxes = dialog->findChildren<QSpinBox*>();
        QCOMPARE(boxes.size(), 2);
        boxes[0]->setValue(40000);
        boxes[1]->setValue(9);
        dialog->accept();
    });
    auto* start = view->findChild<QPushButton*>(QStringLiteral("katanaReaching"));
    QVERIFY(start);
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY(view->isRecordingReachingMovements());
    auto* cancel = view->findChild<QPushButton*>(QStringLiteral("katanaCancelReaching"));
    QVERIFY(cancel && cancel->isEnabled());
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(view->waitUntilIdle(60000));
    // Cancel ends the run after its chunk; what was recorded stays, as one undo step.
    const int kept = arm->recordedSteps();
    QVERIFY2(kept > 0 && kept < 40000 && kept % KatanaArmVisualizer::chunkPoints == 0,
             qPrintable(QString::number(kept)));
    QCOMPARE(context->undoStack()->count(), commands + 1);

    // Another arm at the same pose, the same points and seed: the same trace.
    auto* twin = new SimulatedKatana(QStringLiteral("twin"), context->root());
    auto* twinView = openView<KatanaArmVisualizer>(window, twin, QStringLiteral("arm"));
    QVERIFY(twinView);
    auto* third = new SimulatedKatana(QStringLiteral("third"), context->root());
    auto* thirdView = openView<KatanaArmVisualizer>(window, third, QStringLiteral("arm"));
    QVERIFY(thirdView);
    QVERIFY(twinView->recordReachingMovements(700, 3));
    QVERIFY(twinView->waitUntilIdle(60000));
    QVERIFY(thirdView->recordReachingMovements(700, 3));
    QVERIFY(thirdView->waitUntilIdle(60000));
    QCOMPARE(twin->recordedSteps(), 700);
    QVERIFY(twin->trace() == third->trace());
}

void KatanaViewsTest::messagePanelShowsInputsAndOutputsOfTheSevenVariables() {
    MainWindow window;
    GuiTest::prepare(window);
    EditorContext* context = window.context();
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), context->root());
    FactorGraph* graph = graphObserving(arm, context->root());
    // The arm's pose as evidence.
    arm->setLiveValues({arm->jointAngles()[0], arm->jointAngles()[1], arm->jointAngles()[2], arm->jointAngles()[3],
                        arm->tipPosition().x, arm->tipPosition().y, arm->tipPosition().z, 0, 0, 0, 0});
    graph->runInference();
    auto* panel = openView<KatanaMessagesVisualizer>(window, graph, QStringLiteral("katana-messages"));
    QVERIFY(panel);
    const std::vector<KatanaMessagesVisualizer::Row>& rows = panel->rows();
    QCOMPARE(int(rows.size()), 7);
    const QStringList names = {QStringLiteral("X"),  QStringLiteral("Y"),  QStringLiteral("Z"), QStringLiteral("A1"),
                               QStringLiteral("A2"), QStringLiteral("A3"), QStringLiteral("A4")};
    for (int i = 0; i < 7; ++i) {
        const KatanaMessagesVisualizer::Row& row = rows[static_cast<std::size_t>(i)];
        QCOMPARE(row.name, names[i]);
        QCOMPARE(row.states, 10);
        QVERIFY2(row.label.contains(QStringLiteral("10 states")), qPrintable(row.label));
        QCOMPARE(int(row.input.size()), 10);
        QCOMPARE(int(row.output.size()), 10);
        QVERIFY(std::abs(std::accumulate(row.output.begin(), row.output.end(), 0.0) - 1) < 1e-9);
    }
    // The decoded angle appears in degrees, the position in mm.
    QVERIFY2(rows[3].label.contains(QStringLiteral("°")), qPrintable(rows[3].label));
    QVERIFY2(rows[0].label.contains(QStringLiteral("mm")), qPrintable(rows[0].label));
    // X's output is what A1 says through f_x: not flat.
    const auto [low, high] = std::minmax_element(rows[0].output.begin(), rows[0].output.end());
    QVERIFY(*high > *low * 1.5);
    QVERIFY(darkPixels(panel->drawing()) > 500);

    // A new run with another A1 reaches the panel (coalesced): X's output changes.
    const std::vector<double> before = rows[0].output;
    arm->setLiveValues({5.5, 0.0, 1.0, 1.2, -400, 300, 200, 0, 0, 0, 0});
    graph->runInference();
    QTRY_VERIFY_WITH_TIMEOUT(panel->rows().size() == 7 && panel->rows()[0].output != before, 2000);
}

void KatanaViewsTest::messagePanelFollowsTheEditorsInference() {
    MainWindow window;
    GuiTest::prepare(window);
    EditorContext* context = window.context();
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), context->root());
    FactorGraph* graph = graphObserving(arm, context->root());
    auto* panel = openView<KatanaMessagesVisualizer>(window, graph, QStringLiteral("katana-messages"));
    QVERIFY(panel);
    QCOMPARE(int(panel->rows().size()), 7);
    QVERIFY(panel->rows()[0].output.empty());  // no inference yet
    QVERIFY(panel->rows()[0].input.empty());   // and the arm has no value yet
    // Jogging passes the observation to the arm's variables: evidence.
    auto* armView = openView<KatanaArmVisualizer>(window, arm, QStringLiteral("arm"));
    QVERIFY(armView);
    armView->jointSlider(0)->setValue(armView->jointSlider(0)->value() + 50);
    QVERIFY(waitUntilAtRest(armView));
    QCOMPARE(int(panel->rows()[0].input.size()), 10);
    context->select(graph);
    window.runInference();
    window.inference()->waitForFinished();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->rows()[0].output.empty(), 2000);
    for (const auto& row : panel->rows()) QCOMPARE(int(row.output.size()), 10);
}

void KatanaViewsTest::messagePanelOfAGraphWithoutAnArmSaysSo() {
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("plain"), &root);
    graph->addVariable(QStringLiteral("a"), 3);
    KatanaMessagesVisualizer panel(graph, nullptr);
    QVERIFY(panel.rows().empty());
    QVERIFY2(panel.shownNotice().contains(QStringLiteral("observes no Katana arm")), qPrintable(panel.shownNotice()));
}

void KatanaViewsTest::experimentViewRunsAShortExperimentOnACopy() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("katana-ik.xml"))));
    EditorContext* context = window.context();
    auto* experiment = GuiTest::findFirst<KatanaExperiment>(context->root());
    QVERIFY(experiment);
    experiment->setTrainingPoints(1500);
    experiment->setTrainingRounds(4);
    auto* view = openView<KatanaExperimentVisualizer>(window, experiment, QStringLiteral("experiment"));
    QVERIFY(view);
    QCOMPARE(view->targetsBox()->value(), 20);  // min(200, 20)
    GuiTest::typeInto(view->targetsBox(), 3);
    QCOMPARE(view->targetsBox()->value(), 3);
    const int commands = context->undoStack()->count();
    QVERIFY(GuiTest::clickButton(view, QStringLiteral("runKatanaExperiment")));
    QVERIFY(view->isRunning());
    QVERIFY2(view->waitUntilIdle(120000), "the run ends");
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));
    QCOMPARE(view->shownMetrics().value(QStringLiteral("targets")).toInt(), 3);
    QCOMPARE(view->shownMetric(QStringLiteral("targets"), 1), QStringLiteral("3"));
    QCOMPARE(view->shownMetric(QStringLiteral("targets"), 2), QStringLiteral("3"));
    QVERIFY(!view->shownMetric(QStringLiteral("median_final_error_mm"), 2).isEmpty());
    // Three 10-s intervals of 40-ms calls, each trial's first sample included.
    QVERIFY2(view->tracePoints() >= 3 * 250, qPrintable(QString::number(view->tracePoints())));
    // Nothing in the setup changed: the copy recorded and trained.
    QCOMPARE(experiment->arm()->recordedSteps(), 0);
    QVERIFY(experiment->metrics().isEmpty());
    QCOMPARE(context->undoStack()->count(), commands);
}

void KatanaViewsTest::aSerialArmConnectsJogsAndDisconnectsFromTheView() {
    EmulatorProcess emulator(FGC_KATANA_EMULATOR, {"--reply-delay-ms", "5"});
    QVERIFY2(!emulator.device().empty(), "the emulator prints its device");
    MainWindow window;
    GuiTest::prepare(window);
    auto* arm = new SerialKatana(QStringLiteral("serial arm"), window.context()->root());
    arm->setDevicePath(QString::fromStdString(emulator.device()));
    auto* view = openView<KatanaArmVisualizer>(window, arm, QStringLiteral("arm"));
    QVERIFY(view);
    QVERIFY(!arm->isOperational());
    QVERIFY(GuiTest::clickButton(view, QStringLiteral("katanaConnect")));
    QVERIFY2(arm->isOperational(), qPrintable(arm->status()));
    // The emulator's arm starts at the home pose.
    QVERIFY(katana::largestChange(arm->jointAngles(), katana::homePose()) < 1e-3);

    // A1 up by 10° with the keyboard, over the serial line.
    QSlider* a1 = view->jointSlider(0);
    QTest::keyClick(a1, Qt::Key_PageUp);
    QVERIFY(waitUntilAtRest(view));
    QVERIFY2(std::abs(arm->jointAngles()[0] - (katana::homePose()[0] + 10 * pi / 180)) <
                 SerialKatana::arrivalToleranceRadians,
             qPrintable(QString::number(arm->jointAngles()[0])));
    QVERIFY2(view->lastError().isEmpty(), qPrintable(view->lastError()));

    QVERIFY(GuiTest::clickButton(view, QStringLiteral("katanaConnect")));  // now Disconnect
    QVERIFY(!arm->isOperational());
}

std::unique_ptr<QObject> makeKatanaViewsTest() { return std::make_unique<KatanaViewsTest>(); }

#include "KatanaViewsTest.moc"
