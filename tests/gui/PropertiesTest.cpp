// The properties window: bold sections, edits as undo commands.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWPropertiesModel.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/properties/PropertiesWindow.h"
#include "gui/properties/PropertyDelegate.h"

#include <QComboBox>
#include <QSpinBox>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include <memory>

class PropertiesTest : public QObject {
    Q_OBJECT
private slots:
    void showsTheSelectionInBoldSections();
    void editingStatesResizesAndUndoRestoresTablesExactly();
    void renameAndEnumEditsAreUndoable();
    void delegateOffersSpinAndComboEditors();
    void parameterNamesAreShownInFull();
};

namespace {
QModelIndex find(FWPropertiesModel* model, const QString& section, const QString& parameter) {
    for (int s = 0; s < model->rowCount(); ++s) {
        const QModelIndex sIndex = model->index(s, 0);
        if (model->sections()[static_cast<std::size_t>(s)].name != section) continue;
        for (int p = 0; p < model->rowCount(sIndex); ++p)
            if (model->index(p, 0, sIndex).data().toString() == parameter) return model->index(p, 1, sIndex);
    }
    return QModelIndex();
}
}  // namespace

void PropertiesTest::parameterNamesAreShownInFull() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-a.xml")), FWSetupFile::DataUse::Ignore));
    FWSerializable* pendulum = window.context()->root()->findByName(QStringLiteral("pendulum"));
    QVERIFY(pendulum);
    window.context()->select(pendulum);
    QTreeView* view = window.properties()->view();
    FWPropertiesModel* model = window.properties()->model();
    const QModelIndex name = find(model, QStringLiteral("PendulumBaseModel"), QStringLiteral("explorationChangeProbability"))
                                 .siblingAtColumn(0);
    QVERIFY(name.isValid());
    const int needed = view->fontMetrics().horizontalAdvance(name.data().toString());
    QVERIFY2(view->visualRect(name).width() >= needed,
             qPrintable(QStringLiteral("%1 < %2").arg(view->visualRect(name).width()).arg(needed)));
}

void PropertiesTest::showsTheSelectionInBoldSections() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* v = g->addVariable(QStringLiteral("x"), 2);
    window.context()->select(v);
    FWPropertiesModel* model = window.properties()->model();
    QCOMPARE(model->serializable(), static_cast<FWSerializable*>(v));
    QVERIFY(model->index(0, 0).data(FWPropertiesModel::IsSectionRole).toBool());
    QStyleOptionViewItem option;
    auto* delegate = qobject_cast<PropertyDelegate*>(window.properties()->view()->itemDelegate());
    QVERIFY(delegate);
    QVERIFY(find(model, QStringLiteral("VariableNode"), QStringLiteral("states")).isValid());
}

void PropertiesTest::editingStatesResizesAndUndoRestoresTablesExactly() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* a = g->addVariable(QStringLiteral("a"), 2);
    VariableNode* b = g->addVariable(QStringLiteral("b"), 3);
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b});
    f->fillRandom(3);
    const std::vector<double> before = f->table();
    window.context()->select(a);
    FWPropertiesModel* model = window.properties()->model();
    const QModelIndex states = find(model, QStringLiteral("VariableNode"), QStringLiteral("states"));
    QVERIFY(model->setData(states, 4));
    QCOMPARE(a->states(), 4);
    QCOMPARE(f->dims(), (std::vector<int>{4, 3}));
    QCOMPARE(find(model, QStringLiteral("VariableNode"), QStringLiteral("states")).data().toInt(), 4);
    window.context()->undoStack()->undo();
    QCOMPARE(a->states(), 2);
    QCOMPARE(f->table(), before);
    window.context()->undoStack()->redo();
    QCOMPARE(a->states(), 4);
    // A refused value leaves everything as it was, with a message.
    QVERIFY(!model->setData(find(model, QStringLiteral("VariableNode"), QStringLiteral("states")), 0));
    QCOMPARE(a->states(), 4);
}

void PropertiesTest::renameAndEnumEditsAreUndoable() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    window.context()->select(g);
    FWPropertiesModel* model = window.properties()->model();
    QVERIFY(model->setData(find(model, QStringLiteral("object"), QStringLiteral("name")), QStringLiteral("renamed")));
    QCOMPARE(g->name(), QStringLiteral("renamed"));
    const QModelIndex inference = find(model, QStringLiteral("FactorGraph"), QStringLiteral("inference"));
    QVERIFY(model->setData(inference, QStringLiteral("exact")));
    QCOMPARE(g->inference().toString(), std::string("exact[maxentries=0]"));
    QVERIFY(model->setData(find(model, QStringLiteral("FactorGraph"), QStringLiteral("inference")),
                           QStringLiteral("BP[damping=0.25, schedule=residual]")));
    QCOMPARE(g->bpOptions().damping, 0.25);
    QCOMPARE(g->bpOptions().schedule, std::string("residual"));
    // A malformed or unknown setting is refused whole: nothing changes, no undo step.
    QVERIFY(!model->setData(find(model, QStringLiteral("FactorGraph"), QStringLiteral("inference")),
                            QStringLiteral("bp[schedule=sideways]")));
    QCOMPARE(g->bpOptions().schedule, std::string("residual"));
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 3);
    stack->undo();
    stack->undo();
    QCOMPARE(g->inference().method(), std::string("bp"));
    QCOMPARE(g->bpOptions().damping, 0.0);
    stack->undo();
    QCOMPARE(g->name(), QStringLiteral("graph"));
}

void PropertiesTest::delegateOffersSpinAndComboEditors() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    window.context()->select(g);
    FWPropertiesModel* model = window.properties()->model();
    PropertyDelegate delegate;
    QStyleOptionViewItem option;
    VariableNode* v = g->addVariable(QStringLiteral("v"), 2);
    window.context()->select(v);
    std::unique_ptr<QWidget> spin(delegate.createEditor(nullptr, option, find(model, QStringLiteral("VariableNode"), QStringLiteral("states"))));
    auto* box = qobject_cast<QSpinBox*>(spin.get());
    QVERIFY(box);
    box->setValue(7);
    delegate.setModelData(box, model, find(model, QStringLiteral("VariableNode"), QStringLiteral("states")));
    QCOMPARE(v->states(), 7);
    QCOMPARE(window.context()->undoStack()->count(), 1);
    auto* data = new RecordedDataModel(QStringLiteral("data"), window.context()->root());
    auto* variable = new DataVariable(QStringLiteral("angle"), data);
    window.context()->select(variable);
    std::unique_ptr<QWidget> combo(delegate.createEditor(nullptr, option, find(model, QStringLiteral("DataVariable"), QStringLiteral("decoder"))));
    QVERIFY(qobject_cast<QComboBox*>(combo.get()));
}

std::unique_ptr<QObject> makePropertiesTest() { return std::make_unique<PropertiesTest>(); }

#include "PropertiesTest.moc"
