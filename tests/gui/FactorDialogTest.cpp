// The factor node dialog: expressions (and their errors), cells, normalising, fills.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/factortable/FactorExpression.h"
#include "gui/factortable/FactorSliceView.h"
#include "gui/factortable/FactorTableWidget.h"
#include "gui/app/MainWindow.h"
#include "gui/views/ViewRegistry.h"
#include "gui/dialogs/FactorGraphDialog.h"
#include "gui/dialogs/FactorNodeDialog.h"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

class FactorDialogTest : public QObject {
    Q_OBJECT
private slots:
    void expressionNamesVariablesAndIsUndoable();
    void syntaxErrorIsShownWithItsPosition();
    void normaliseAlongAnAxisMakesACpd();
    void fillsAndCellEditsAreOneUndoStepEach();
    void threeDimensionalFactorShowsSlices();
    void graphDialogBuildsItsControlsFromTheRegistry();
};

namespace {
struct Fixture {
    MainWindow window;
    FactorGraph* graph = nullptr;
    FactorNode* factor = nullptr;
    std::unique_ptr<FactorNodeDialog> dialog;
    explicit Fixture(int dims) {
        GuiTest::prepare(window);
        graph = window.context()->canvasGraph();
        std::vector<VariableNode*> vars;
        const char* names[] = {"A", "A+1", "C"};
        for (int i = 0; i < dims; ++i) vars.push_back(graph->addVariable(QString::fromLatin1(names[i]), 3 + i));
        factor = graph->addFactor(QStringLiteral("f"), vars);
        dialog.reset(dynamic_cast<FactorNodeDialog*>(ViewRegistry::instance().createDialog(factor, window.context(), &window)));
        dialog->setUpControls();
    }
};
}  // namespace

void FactorDialogTest::expressionNamesVariablesAndIsUndoable() {
    Fixture fx(2);
    QVERIFY(fx.dialog);
    QCOMPARE(FactorExpression::identifiersFor(*fx.factor), (QStringList{QStringLiteral("A"), QStringLiteral("A_1")}));
    fx.dialog->expressionEdit()->setText(QStringLiteral("exp(-abs(A - A_1))"));
    QVERIFY(fx.dialog->applyExpression());
    QVERIFY(fx.dialog->expressionError()->text().isEmpty());
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 4; ++b) QCOMPARE(fx.factor->entry({a, b}), std::exp(-std::abs(a - b)));
    fx.dialog->expressionEdit()->setText(QStringLiteral("A == A_1 ? 1 : 0.01"));
    QVERIFY(fx.dialog->applyExpression());
    QCOMPARE(fx.factor->entry({2, 2}), 1.0);
    QCOMPARE(fx.factor->entry({0, 2}), 0.01);
    fx.window.context()->undoStack()->undo();
    QCOMPARE(fx.factor->entry({0, 2}), std::exp(-2.0));
    fx.window.context()->undoStack()->undo();
    QCOMPARE(fx.factor->entry({0, 2}), 1.0);  // the fresh uniform table
}

void FactorDialogTest::syntaxErrorIsShownWithItsPosition() {
    Fixture fx(2);
    const std::vector<double> before = fx.factor->table();
    fx.dialog->expressionEdit()->setText(QStringLiteral("A + * 2"));
    QVERIFY(!fx.dialog->applyExpression());
    const QString shown = fx.dialog->expressionError()->text();
    QVERIFY2(shown.contains(QStringLiteral("position 4")), qPrintable(shown));
    QVERIFY(shown.contains(QLatin1Char('^')));
    QCOMPARE(fx.factor->table(), before);
    QCOMPARE(fx.window.context()->undoStack()->count(), 0);
    // An unknown name and a negative value are refused as well.
    fx.dialog->expressionEdit()->setText(QStringLiteral("B * 2"));
    QVERIFY(!fx.dialog->applyExpression());
    fx.dialog->expressionEdit()->setText(QStringLiteral("A - 5"));
    QVERIFY(!fx.dialog->applyExpression());
    QVERIFY(fx.dialog->expressionError()->text().contains(QStringLiteral(">= 0")));
    QCOMPARE(fx.factor->table(), before);
}

void FactorDialogTest::normaliseAlongAnAxisMakesACpd() {
    Fixture fx(2);
    fx.dialog->expressionEdit()->setText(QStringLiteral("A + A_1 + 1"));
    QVERIFY(fx.dialog->applyExpression());
    QVERIFY(fx.dialog->normalizeAlongAxis(0));
    for (int b = 0; b < 4; ++b) {
        double sum = 0;
        for (int a = 0; a < 3; ++a) sum += fx.factor->entry({a, b});
        QVERIFY(std::abs(sum - 1) < 1e-12);
    }
    QVERIFY(fx.dialog->normalizeWhole());
    double total = 0;
    for (double x : fx.factor->table()) total += x;
    QVERIFY(std::abs(total - 1) < 1e-12);
    QCOMPARE(fx.window.context()->undoStack()->count(), 3);
}

void FactorDialogTest::fillsAndCellEditsAreOneUndoStepEach() {
    Fixture fx(2);
    QVERIFY(fx.dialog->fillRandom());
    const std::vector<double> random = fx.factor->table();
    QVERIFY(random != std::vector<double>(random.size(), 1.0));
    QVERIFY(fx.dialog->setCell({1, 2}, 5.0));
    QCOMPARE(fx.factor->entry({1, 2}), 5.0);
    QVERIFY(!fx.dialog->setCell({1, 2}, -1.0));  // refused
    QVERIFY(fx.dialog->fillUniform());
    QCOMPARE(fx.factor->table(), std::vector<double>(12, 1.0));
    QUndoStack* stack = fx.window.context()->undoStack();
    stack->undo();
    QCOMPARE(fx.factor->entry({1, 2}), 5.0);
    stack->undo();
    QCOMPARE(fx.factor->table(), random);
    stack->redo();
    stack->redo();
    QCOMPARE(fx.factor->table(), std::vector<double>(12, 1.0));
}

void FactorDialogTest::threeDimensionalFactorShowsSlices() {
    Fixture fx(3);
    fx.dialog->expressionEdit()->setText(QStringLiteral("C"));
    QVERIFY(fx.dialog->applyExpression());
    FactorTableWidget* table = fx.dialog->table();
    QCOMPARE(table->columnAxis(), 0);
    QCOMPARE(table->rowAxis(), 1);
    table->setIndex(2, 3);
    QCOMPARE(table->statesAt(1, 2), (std::vector<int>{1, 2, 3}));
    table->setAxes(2, 0);
    QCOMPARE(table->statesAt(4, 1)[2], 4);
    QCOMPARE(table->statesAt(4, 1)[0], 1);
    QVERIFY(table->sliceView()->cellRect(0, 0).isValid());
}

// The factor graph's dialog: one control per setting of the chosen method
// (from the registry), the settings' text below, one undo step per OK.
void FactorDialogTest::graphDialogBuildsItsControlsFromTheRegistry() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* graph = window.context()->canvasGraph();
    std::unique_ptr<FactorGraphDialog> dialog(
        dynamic_cast<FactorGraphDialog*>(ViewRegistry::instance().createDialog(graph, window.context(), &window)));
    QVERIFY(dialog);
    dialog->setUpControls();
    auto* method = dialog->findChild<QComboBox*>(QStringLiteral("inferenceMethod"));
    auto* text = dialog->findChild<QLineEdit*>(QStringLiteral("inferenceSettingsText"));
    QVERIFY(method && text);
    QCOMPARE(text->text(), QString::fromStdString(graph->inference().toString()));
    auto* schedule = dialog->findChild<QComboBox*>(QStringLiteral("schedule"));
    QVERIFY(schedule);
    QVERIFY(schedule->findText(QStringLiteral("residual")) >= 0);
    schedule->setCurrentText(QStringLiteral("residual"));
    QVERIFY(text->text().contains(QStringLiteral("schedule=residual")));
    // Another method: its own controls.
    method->setCurrentText(QStringLiteral("exact"));
    QVERIFY(!dialog->findChild<QComboBox*>(QStringLiteral("schedule")));
    auto* entries = dialog->findChild<QLineEdit*>(QStringLiteral("maxentries"));
    QVERIFY(entries);
    entries->setText(QStringLiteral("5000"));
    emit entries->textEdited(entries->text());  // as typing does: the text follows
    QCOMPARE(text->text(), QStringLiteral("exact[maxentries=5000]"));
    const int steps = window.context()->undoStack()->count();
    dialog->accept();
    QCOMPARE(graph->inference().toString(), std::string("exact[maxentries=5000]"));
    QCOMPARE(window.context()->undoStack()->count(), steps + 1);
    window.context()->undoStack()->undo();
    QCOMPARE(graph->inference().method(), std::string("bp"));
}

std::unique_ptr<QObject> makeFactorDialogTest() { return std::make_unique<FactorDialogTest>(); }

#include "FactorDialogTest.moc"
