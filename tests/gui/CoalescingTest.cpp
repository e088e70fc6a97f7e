// 10^4 changes per second must not freeze the window: visualizers repaint
// at a bounded rate and the event loop keeps running.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/BasicSerializableVisualizer.h"
#include "gui/ChangeCoalescer.h"
#include "gui/EditorContext.h"
#include "gui/MainWindow.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>

#include <memory>

class CoalescingTest : public QObject {
    Q_OBJECT
private slots:
    void tenThousandChangesInATightLoopGiveOneRepaint();
    void tenThousandChangesPerSecondKeepTheWindowResponsive();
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
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < 10000; ++i) f->contentsChanged();
    const qint64 loopMs = clock.elapsed();
    QVERIFY2(loopMs < 2000, qPrintable(QStringLiteral("notifying took %1 ms").arg(loopMs)));
    QTest::qWait(3 * ChangeCoalescer::intervalMs);
    QCOMPARE(v->deliveries() - before, 1);
}

void CoalescingTest::tenThousandChangesPerSecondKeepTheWindowResponsive() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* a = g->addVariable(QStringLiteral("a"), 6);
    VariableNode* b = g->addVariable(QStringLiteral("b"), 6);
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b});
    QVERIFY(window.openVisualizer(f, QStringLiteral("contents")));
    QVERIFY(window.openVisualizer(a, QStringLiteral("belief")));
    BasicSerializableVisualizer* contents = window.visualizers().first();
    const int before = contents->deliveries();

    // A "training run": 100 batches of 100 table changes over about a second;
    // a timer measures how late the event loop serves it.
    int ticks = 0;
    qint64 worstGapMs = 0;
    QElapsedTimer sinceTick;
    sinceTick.start();
    QTimer heartbeat;
    heartbeat.setInterval(10);
    connect(&heartbeat, &QTimer::timeout, this, [&] {
        worstGapMs = std::max(worstGapMs, sinceTick.restart());
        ++ticks;
    });
    heartbeat.start();
    QElapsedTimer clock;
    clock.start();
    std::uint64_t seed = 1;
    for (int batch = 0; batch < 100; ++batch) {
        for (int i = 0; i < 100; ++i) f->fillRandom(seed++);  // each one is a contentsChanged
        while (clock.elapsed() < 10 * (batch + 1)) QApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    const qint64 elapsed = clock.elapsed();
    QTest::qWait(3 * ChangeCoalescer::intervalMs);
    heartbeat.stop();
    const int repaints = contents->deliveries() - before;
    // At most one delivery per interval (plus the trailing one).
    QVERIFY2(repaints <= elapsed / ChangeCoalescer::intervalMs + 2,
             qPrintable(QStringLiteral("%1 repaints in %2 ms").arg(repaints).arg(elapsed)));
    QVERIFY(repaints >= 5);  // but live: it did follow the run
    QVERIFY2(ticks > 20, qPrintable(QStringLiteral("only %1 heartbeats").arg(ticks)));
    QVERIFY2(worstGapMs < 250, qPrintable(QStringLiteral("the event loop stalled for %1 ms").arg(worstGapMs)));
}

std::unique_ptr<QObject> makeCoalescingTest() { return std::make_unique<CoalescingTest>(); }

#include "CoalescingTest.moc"
