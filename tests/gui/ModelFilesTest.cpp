// File -> Import / Export model (.fg, .uai) and opening a model: one undo
// step, laid out without overlaps, bad files refused with the reader's line.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"

#include <QDir>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

class ModelFilesTest : public QObject {
    Q_OBJECT
private slots:
    void importingAFgAddsOneLaidOutGraphAsOneUndoStep();
    void aBadModelFileShowsTheReadersLineAndChangesNothing();
    void exportWritesTheCanvasGraphAsFgAndUai();
    void openingAModelStartsAnUntitledLaidOutSetup();
};

namespace {
QString testData(const QString& name) { return QDir(QStringLiteral(FGC_TEST_DATA)).filePath(name); }

QAction* fileAction(MainWindow& window, const QString& name) {
    auto* action = window.findChild<QAction*>(name);
    QMenu* file = window.menuBar()->actions().front()->menu();
    return action && file && file->actions().contains(action) ? action : nullptr;
}

// Same variables (state counts), scopes and tables, entry by entry.
void compareFactors(const DiscreteModel& a, const DiscreteModel& b) {
    QCOMPARE(a.variables.size(), b.variables.size());
    for (std::size_t v = 0; v < a.variables.size(); ++v) QCOMPARE(a.variables[v].states, b.variables[v].states);
    QCOMPARE(a.factors.size(), b.factors.size());
    for (std::size_t f = 0; f < a.factors.size(); ++f) {
        QCOMPARE(a.factors[f].variables, b.factors[f].variables);
        QCOMPARE(a.factors[f].table, b.factors[f].table);
    }
}
}  // namespace

void ModelFilesTest::importingAFgAddsOneLaidOutGraphAsOneUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    EditorContext* context = window.context();
    FactorGraph* before = context->canvasGraph();
    const std::size_t children = context->root()->children().size();
    QAction* import = fileAction(window, QStringLiteral("importModel"));
    QVERIFY2(import, "no Import model action in the File menu");
    const QString fg = testData(QStringLiteral("libdai/testfast.fg"));
    window.setModelFileChooser([&](bool importing) { return importing ? fg : QString(); });
    const int steps = context->undoStack()->count();

    import->trigger();
    QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
    QCOMPARE(context->undoStack()->count(), steps + 1);
    QCOMPARE(context->root()->children().size(), children + 1);
    auto* imported = dynamic_cast<FactorGraph*>(context->root()->children().back());
    QVERIFY(imported);
    QCOMPARE(imported->name(), QStringLiteral("testfast"));
    QCOMPARE(context->canvasGraph(), imported);
    const DiscreteModel original = readFgFile(fg.toStdString());
    std::string difference;
    QVERIFY2(sameModel(original, imported->toDiscreteModel(), &difference), difference.c_str());
    const QStringList overlaps = GuiTest::overlappingNodes(window);
    QVERIFY2(overlaps.isEmpty(), qPrintable(overlaps.join(QStringLiteral(", "))));
    const qint64 graphId = imported->id();
    const qint64 firstNodeId = imported->variables().front()->id();
    const QPointF firstAt = imported->variables().front()->position();

    context->undo();
    QCOMPARE(context->root()->children().size(), children);
    QVERIFY(!context->findById(graphId));
    QCOMPARE(context->canvasGraph(), before);
    context->redo();
    auto* again = dynamic_cast<FactorGraph*>(context->findById(graphId));
    QVERIFY(again);
    QCOMPARE(context->canvasGraph(), again);
    QCOMPARE(again->variables().front()->id(), firstNodeId);
    QCOMPARE(again->variables().front()->position(), firstAt);
    QVERIFY(sameModel(original, again->toDiscreteModel()));
}

void ModelFilesTest::aBadModelFileShowsTheReadersLineAndChangesNothing() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    EditorContext* context = window.context();
    const std::size_t children = context->root()->children().size();
    const QString bad = dir.filePath(QStringLiteral("bad.uai"));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("MARKOV\n2\n2 2\n1\n2 0 7\n4\n1 2 3 4\n");
    }
    window.setModelFileChooser([&](bool) { return bad; });
    fileAction(window, QStringLiteral("importModel"))->trigger();
    QVERIFY2(window.lastError().startsWith(bad + QStringLiteral(":5:")), qPrintable(window.lastError()));
    QVERIFY(!window.lastError().contains(QLatin1Char('\n')));
    QCOMPARE(context->root()->children().size(), children);
    QCOMPARE(context->undoStack()->count(), 0);
    // Neither a model nor a known suffix.
    QVERIFY(!window.importModel(dir.filePath(QStringLiteral("model.txt"))));
    QVERIFY2(window.lastError().contains(QStringLiteral("expected .fg or .uai")), qPrintable(window.lastError()));
}

void ModelFilesTest::exportWritesTheCanvasGraphAsFgAndUai() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))));
    const DiscreteModel shown = window.context()->canvasGraph()->toDiscreteModel();
    QAction* exportAction = fileAction(window, QStringLiteral("exportModel"));
    QVERIFY2(exportAction, "no Export model action in the File menu");
    QString target;
    window.setModelFileChooser([&](bool importing) { return importing ? QString() : target; });

    target = dir.filePath(QStringLiteral("grid.fg"));
    exportAction->trigger();
    QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
    compareFactors(shown, readFgFile(target.toStdString()));
    target = dir.filePath(QStringLiteral("grid.uai"));
    exportAction->trigger();
    QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
    compareFactors(shown, readUaiFile(target.toStdString()));

    // A place that cannot be written: one line naming the file, no file.
    target = dir.filePath(QStringLiteral("missing/grid.fg"));
    exportAction->trigger();
    QVERIFY2(window.lastError().contains(target), qPrintable(window.lastError()));
    QVERIFY(!window.lastError().contains(QLatin1Char('\n')));
    QVERIFY(!QFile::exists(target));
}

void ModelFilesTest::openingAModelStartsAnUntitledLaidOutSetup() {
    MainWindow window;
    GuiTest::prepare(window);
    const QString uai = testData(QStringLiteral("uai/Grids_11.uai"));
    QVERIFY2(window.openFileAndWait(uai), qPrintable(window.lastError()));
    FactorGraph* graph = window.context()->canvasGraph();
    QVERIFY(graph);
    QCOMPARE(graph->name(), QStringLiteral("Grids_11"));
    QVERIFY(window.currentPath().isEmpty());
    QCOMPARE(window.context()->undoStack()->count(), 0);
    std::string difference;
    QVERIFY2(sameModel(readUaiFile(uai.toStdString()), graph->toDiscreteModel(), &difference), difference.c_str());
    const QStringList overlaps = GuiTest::overlappingNodes(window);
    QVERIFY2(overlaps.isEmpty(), qPrintable(overlaps.join(QStringLiteral(", "))));
}

std::unique_ptr<QObject> makeModelFilesTest() { return std::make_unique<ModelFilesTest>(); }

#include "ModelFilesTest.moc"
