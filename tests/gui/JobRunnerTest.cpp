// The one job runner: busy marks, steps and deliveries, cancel in both
// modes, errors.
#include "GuiTestSupport.h"
#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/commands/RenameCommand.h"
#include "factorgraph/VariableNode.h"
#include "gui/jobs/JobRunner.h"

#include <QSignalSpy>
#include <QtTest>

#include <atomic>
#include <memory>

class JobRunnerTest : public QObject {
    Q_OBJECT
private slots:
    void stepsAreDeliveredOnTheGuiThreadAndMarksReleased();
    void anErrorEndsTheJobWithItsMessage();
    void dropResultEndsAtOnceAndDropsTheLateResult();
    void finishStepDeliversTheCancelledStep();
    void marksOfAnotherJobAreLeftAlone();
    void theSetupCopyKeepsIdsAndIsIndependent();
    void editsUndoAndRedoOfABusyObjectAreRefusedInOnePlace();
};

namespace {
struct Fixture {
    MainWindow window;
    FactorGraph* graph = nullptr;
    Fixture() {
        GuiTest::prepare(window);
        graph = window.context()->canvasGraph();
    }
    EditorContext* context() { return window.context(); }
};
}  // namespace

void JobRunnerTest::stepsAreDeliveredOnTheGuiThreadAndMarksReleased() {
    Fixture f;
    JobRunner runner(f.context());
    QSignalSpy finished(&runner, &JobRunner::finished);
    int delivered = 0;
    QThread* gui = QThread::currentThread();
    bool onGuiThread = true, workerOffGui = true;
    JobRunner::Job job;
    job.title = QStringLiteral("count");
    job.busy = {f.graph->id()};
    job.step = [&](const std::atomic<bool>&) -> JobRunner::Delivery {
        workerOffGui = workerOffGui && QThread::currentThread() != gui;
        return [&] {
            onGuiThread = onGuiThread && QThread::currentThread() == gui;
            ++delivered;
        };
    };
    job.another = [&] { return delivered < 3; };
    QVERIFY(runner.start(job));
    QVERIFY(f.context()->isBusy(f.graph));
    QVERIFY(!runner.start(job));  // one job at a time
    QVERIFY(runner.waitUntilIdle(10000));
    QCOMPARE(delivered, 3);
    QVERIFY(onGuiThread && workerOffGui);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.front().at(0).toBool(), true);
    QVERIFY(!f.context()->isBusy(f.graph));
}

void JobRunnerTest::anErrorEndsTheJobWithItsMessage() {
    Fixture f;
    JobRunner runner(f.context());
    QSignalSpy finished(&runner, &JobRunner::finished);
    JobRunner::Job job;
    job.title = QStringLiteral("failing");
    job.busy = {f.graph->id()};
    job.step = [](const std::atomic<bool>&) -> JobRunner::Delivery { throw FWError("the model is broken"); };
    QVERIFY(runner.start(job));
    QVERIFY(runner.waitUntilIdle(10000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.front().at(0).toBool(), false);
    QCOMPARE(finished.front().at(1).toString(), QStringLiteral("the model is broken"));
    QVERIFY(!f.context()->isBusy(f.graph));
}

void JobRunnerTest::dropResultEndsAtOnceAndDropsTheLateResult() {
    Fixture f;
    JobRunner runner(f.context());
    QSignalSpy finished(&runner, &JobRunner::finished);
    std::atomic<bool> inStep{false};
    bool delivered = false;
    JobRunner::Job job;
    job.title = QStringLiteral("long");
    job.busy = {f.graph->id()};
    job.cancel = JobRunner::Cancel::DropResult;
    job.step = [&](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        inStep = true;
        while (!cancel.load()) QThread::msleep(1);  // a step that only stops when asked
        return [&] { delivered = true; };
    };
    QVERIFY(runner.start(job));
    QTRY_VERIFY(inStep.load());
    runner.cancel();
    QVERIFY(!runner.isRunning());
    QVERIFY(!f.context()->isBusy(f.graph));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.front().at(0).toBool(), false);
    runner.waitForStep();
    QTest::qWait(50);
    QVERIFY(!delivered);
    QCOMPARE(finished.count(), 1);
}

void JobRunnerTest::finishStepDeliversTheCancelledStep() {
    Fixture f;
    JobRunner runner(f.context());
    std::atomic<bool> inStep{false};
    int delivered = 0;
    JobRunner::Job job;
    job.title = QStringLiteral("rounds");
    job.cancel = JobRunner::Cancel::FinishStep;
    job.step = [&](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        inStep = true;
        while (!cancel.load()) QThread::msleep(1);
        return [&] { ++delivered; };
    };
    job.another = [] { return true; };  // would go on for ever without the cancel
    QVERIFY(runner.start(job));
    QTRY_VERIFY(inStep.load());
    runner.cancel();
    QVERIFY(runner.isRunning());  // the step finishes first
    QVERIFY(runner.waitUntilIdle(10000));
    QCOMPARE(delivered, 1);
}

void JobRunnerTest::marksOfAnotherJobAreLeftAlone() {
    Fixture f;
    f.context()->setBusy(f.graph->id(), true);  // another job's mark
    JobRunner runner(f.context());
    JobRunner::Job job;
    job.title = QStringLiteral("second");
    job.busy = {f.graph->id()};
    job.step = [](const std::atomic<bool>&) -> JobRunner::Delivery { return {}; };
    QVERIFY(runner.start(job));
    QVERIFY(runner.waitUntilIdle(10000));
    QVERIFY(f.context()->isBusy(f.graph));  // still the other job's
    f.context()->setBusy(f.graph->id(), false);
}

void JobRunnerTest::theSetupCopyKeepsIdsAndIsIndependent() {
    Fixture f;
    f.graph->addVariable(QStringLiteral("x"), 3);
    const std::shared_ptr<FWRoot> copy = JobRunner::copySetup(f.graph, QStringLiteral("(copy)"));
    auto* copied = dynamic_cast<FactorGraph*>(copy->findById(f.graph->id()));
    QVERIFY(copied);
    QVERIFY(copied != f.graph);
    QCOMPARE(int(copied->variables().size()), int(f.graph->variables().size()));
    copied->addVariable(QStringLiteral("y"), 2);
    QCOMPARE(int(copied->variables().size()), int(f.graph->variables().size()) + 1);
}

void JobRunnerTest::editsUndoAndRedoOfABusyObjectAreRefusedInOnePlace() {
    Fixture f;
    VariableNode* v = f.graph->addVariable(QStringLiteral("x"), 2);
    QVERIFY(f.context()->push(new RenameCommand(f.context(), v->id(), QStringLiteral("renamed"))));
    f.context()->setBusy(f.graph->id(), true);  // a job uses the graph (and so its nodes)
    QVERIFY(!f.context()->push(new RenameCommand(f.context(), v->id(), QStringLiteral("again"))));
    QCOMPARE(v->name(), QStringLiteral("renamed"));
    QVERIFY(f.context()->lastRefusal().contains(QStringLiteral("in use by a running job")));
    QVERIFY(!f.context()->undo());
    QCOMPARE(v->name(), QStringLiteral("renamed"));
    f.context()->setBusy(f.graph->id(), false);
    QVERIFY(f.context()->undo());
    QCOMPARE(v->name(), QStringLiteral("x"));
    QVERIFY(f.context()->redo());
    QCOMPARE(v->name(), QStringLiteral("renamed"));
}

std::unique_ptr<QObject> makeJobRunnerTest() { return std::make_unique<JobRunnerTest>(); }

#include "JobRunnerTest.moc"
