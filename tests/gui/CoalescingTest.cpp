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

#include <QtTest>

#include <memory>

class CoalescingTest : public QObject {
    Q_OBJECT
private slots:
    void tenThousandChangesInATightLoopGiveOneRepaint();
    void aTrainingRunRepaintsOncePerIntervalNotPerChange();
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

std::unique_ptr<QObject> makeCoalescingTest() { return std::make_unique<CoalescingTest>(); }

#include "CoalescingTest.moc"
