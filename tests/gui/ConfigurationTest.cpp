// The configuration window: create, select, delete with undo (ids, data and
// links restored), child inspector, Foo's visualizer and dialog.
#include "GuiTestSupport.h"

#include "examplemodule/Foo.h"
#include "examplemodule/views/FooDialog.h"
#include "examplemodule/views/FooVisualizer.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "datasources/DataModel.h"
#include "framework/FWSerializableFactory.h"
#include "gui/configuration/ConfigurationItem.h"
#include "gui/configuration/ConfigurationScene.h"
#include "gui/configuration/CreateObjectDialog.h"
#include "gui/configuration/ObjectGroups.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/properties/PropertiesWindow.h"
#include "gui/views/ViewRegistry.h"
#include "framework/FWPropertiesModel.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include <memory>

class ConfigurationTest : public QObject {
    Q_OBJECT
private slots:
    void createDialogGroupsClassesByKindOfObject();
    void createSelectAndDeleteWithUndo();
    void deletingAGraphIsUndoneWithIdsDataAndLinks();
    void contextMenuOffersVisualizersAndChildren();
    void fooVisualizerAndDialogFollowListings();
    void deletingANodeInTheChildInspectorRestoresItsFactors();
};

namespace {
// Classes as a module plugin would add them: one derived from a class the
// groups know, one from nothing they know.
class TestPluginRecorder : public RecordedDataModel {
public:
    using RecordedDataModel::RecordedDataModel;
    QString getType() const override { return QStringLiteral("TestPluginRecorder"); }
};
class TestPluginGadget : public FWConnectorClass {
public:
    using FWConnectorClass::FWConnectorClass;
    QString getType() const override { return QStringLiteral("TestPluginGadget"); }
};
// And one whose editor plugin names a group for it.
class TestPluginProbe : public FWConnectorClass {
public:
    using FWConnectorClass::FWConnectorClass;
    QString getType() const override { return QStringLiteral("TestPluginProbe"); }
};

// Group title -> the classes listed under it, in the dialog's order.
QList<QPair<QString, QStringList>> groupsOf(const CreateObjectDialog& dialog) {
    QList<QPair<QString, QStringList>> groups;
    QTreeWidget* list = dialog.classList();
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
        QTreeWidgetItem* group = list->topLevelItem(i);
        QStringList types;
        for (int j = 0; j < group->childCount(); ++j) types << group->child(j)->text(0);
        groups.append({group->text(0), types});
    }
    return groups;
}

QString groupHolding(const QList<QPair<QString, QStringList>>& groups, const QString& type) {
    for (const auto& g : groups)
        if (g.second.contains(type)) return g.first;
    return QString();
}
}  // namespace
REGISTER_SERIALIZABLE(TestPluginRecorder, RecordedDataModel)
REGISTER_SERIALIZABLE(TestPluginGadget, FWConnectorClass)
REGISTER_SERIALIZABLE(TestPluginProbe, FWConnectorClass)
REGISTER_OBJECT_GROUP(TestPluginProbe, QStringLiteral("Probes"), 55)

void ConfigurationTest::createDialogGroupsClassesByKindOfObject() {
    const QStringList types = CreateObjectDialog::offeredTypes({QStringLiteral("FWConnectorClass")}, {QStringLiteral("Node")});
    QVERIFY(types.contains(QStringLiteral("FactorGraph")));
    QVERIFY(types.contains(QStringLiteral("Foo")));
    QVERIFY(!types.contains(QStringLiteral("FactorNode")));
    QVERIFY(!types.contains(QStringLiteral("ExtendedConnectorClass")));  // abstract
    CreateObjectDialog dialog({QStringLiteral("FWConnectorClass")}, {QStringLiteral("Node")});
    const auto groups = groupsOf(dialog);
    QStringList titles;
    for (const auto& g : groups) titles << g.first;
    // What the objects are, in a fixed order, never the framework's base classes.
    QCOMPARE(titles, (QStringList{QStringLiteral("Factor graphs"), QStringLiteral("Data sources"), QStringLiteral("Worlds"),
                                  QStringLiteral("Trainers"), QStringLiteral("Controllers"), QStringLiteral("Probes"),
                                  QStringLiteral("Experiments and evaluations"), QStringLiteral("Other")}));
    QCOMPARE(groupHolding(groups, QStringLiteral("FactorGraph")), QStringLiteral("Factor graphs"));
    QCOMPARE(groupHolding(groups, QStringLiteral("SimulatedPendulum")), QStringLiteral("Data sources"));
    QCOMPARE(groupHolding(groups, QStringLiteral("DataVariable")), QStringLiteral("Data sources"));
    QCOMPARE(groupHolding(groups, QStringLiteral("MazeWorld")), QStringLiteral("Worlds"));
    QCOMPARE(groupHolding(groups, QStringLiteral("GraphTrainer")), QStringLiteral("Trainers"));
    QCOMPARE(groupHolding(groups, QStringLiteral("EMTrainer")), QStringLiteral("Trainers"));
    QCOMPARE(groupHolding(groups, QStringLiteral("HnnMapTrainer")), QStringLiteral("Trainers"));
    QCOMPARE(groupHolding(groups, QStringLiteral("PidController")), QStringLiteral("Controllers"));
    QCOMPARE(groupHolding(groups, QStringLiteral("KatanaController")), QStringLiteral("Controllers"));
    QCOMPARE(groupHolding(groups, QStringLiteral("PendulumExperiment")), QStringLiteral("Experiments and evaluations"));
    QCOMPARE(groupHolding(groups, QStringLiteral("KatanaEvaluation")), QStringLiteral("Experiments and evaluations"));
    // A plugin's classes: under their base class's kind, else Other.
    QCOMPARE(groupHolding(groups, QStringLiteral("TestPluginRecorder")), QStringLiteral("Data sources"));
    QCOMPARE(groupHolding(groups, QStringLiteral("TestPluginGadget")), QStringLiteral("Other"));
    QCOMPARE(groupHolding(groups, QStringLiteral("TestPluginProbe")), QStringLiteral("Probes"));
    QCOMPARE(groupHolding(groups, QStringLiteral("Foo")), QStringLiteral("Other"));
    QVERIFY(dialog.selectType(QStringLiteral("Foo")));
    QCOMPARE(dialog.chosenType(), QStringLiteral("Foo"));
    QCOMPARE(dialog.chosenName(), QStringLiteral("foo"));
    QVERIFY(dialog.classList()->currentItem()->toolTip(0).contains(QStringLiteral("ExtendedConnectorClass")));

    // Inside a graph: the node classes, variables and factors apart.
    CreateObjectDialog nodesDialog({QStringLiteral("FactorNode"), QStringLiteral("VariableNode")}, {});
    const auto nodeGroups = groupsOf(nodesDialog);
    QCOMPARE(nodeGroups.size(), 2);
    QCOMPARE(groupHolding(nodeGroups, QStringLiteral("HnnPositionNode")), QStringLiteral("Variable nodes"));
    QCOMPARE(groupHolding(nodeGroups, QStringLiteral("HnnSumNode")), QStringLiteral("Factor nodes"));
    const QStringList nodes = CreateObjectDialog::offeredTypes({QStringLiteral("FactorNode"), QStringLiteral("VariableNode")}, {});
    QVERIFY(nodes.contains(QStringLiteral("FactorNode")) && nodes.contains(QStringLiteral("VariableNode")));
    QVERIFY(!nodes.contains(QStringLiteral("Foo")));
}

void ConfigurationTest::createSelectAndDeleteWithUndo() {
    MainWindow window;
    GuiTest::prepare(window);
    ConfigurationScene* scene = window.configuration();
    const qint64 id = scene->createObject(QStringLiteral("Foo"), QStringLiteral("myFoo"));
    QVERIFY(id);
    ConfigurationItem* item = scene->itemFor(id);
    QVERIFY(item);
    item->setSelected(true);
    QCOMPARE(window.context()->selected()->name(), QStringLiteral("myFoo"));
    QCOMPARE(window.properties()->model()->serializable(), window.context()->selected());
    scene->deleteSelection();
    QVERIFY(!window.context()->findById(id));
    QVERIFY(!scene->itemFor(id));
    window.context()->undoStack()->undo();
    QVERIFY(window.context()->findById(id));
    QVERIFY(scene->itemFor(id));
    window.context()->undoStack()->undo();
    QVERIFY(!window.context()->findById(id));
}

void ConfigurationTest::deletingAGraphIsUndoneWithIdsDataAndLinks() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    FactorGraph* g = window.context()->canvasGraph();
    const qint64 graphId = g->id();
    std::vector<std::vector<double>> tables;
    std::vector<qint64> ids;
    for (FactorNode* f : g->factors()) {
        tables.push_back(f->table());
        ids.push_back(f->id());
    }
    Foo* foo = window.context()->root()->childrenOfType<Foo>().front();
    QCOMPARE(static_cast<FWSerializable*>(foo->factorGraph), static_cast<FWSerializable*>(g));

    window.configuration()->clearSelection();
    window.configuration()->itemFor(graphId)->setSelected(true);
    window.configuration()->deleteSelection();
    QVERIFY(!window.context()->findById(graphId));
    QVERIFY(!foo->factorGraph);  // the link was nulled

    window.context()->undoStack()->undo();
    auto* restored = dynamic_cast<FactorGraph*>(window.context()->findById(graphId));
    QVERIFY(restored);
    QCOMPARE(static_cast<FWSerializable*>(foo->factorGraph), static_cast<FWSerializable*>(restored));
    for (std::size_t i = 0; i < ids.size(); ++i) {
        auto* f = dynamic_cast<FactorNode*>(window.context()->findById(ids[i]));
        QVERIFY(f);
        QCOMPARE(f->table(), tables[i]);
    }
}

void ConfigurationTest::contextMenuOffersVisualizersAndChildren() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    std::unique_ptr<QMenu> menu(window.configuration()->contextMenuFor(g->id(), &window));
    QVERIFY(menu);
    QStringList texts;
    for (QAction* a : menu->actions()) texts << a->text();
    QVERIFY(texts.contains(QStringLiteral("Create visualizer")));
    QVERIFY(texts.contains(QStringLiteral("Show children")));
    QDockWidget* inspector = window.showChildren(g);
    QVERIFY(inspector);
    g->addVariable(QStringLiteral("v"), 2);
    g->contentsChanged();
    QTRY_VERIFY(inspector->findChild<ConfigurationScene*>() &&
                inspector->findChild<ConfigurationScene*>()->itemFor(g->variables().front()->id()));
    // A visualizer dock for any object (the fallback shows its parameters).
    QDockWidget* dock = window.openVisualizer(g);
    QVERIFY(dock);
    QCOMPARE(window.visualizers().first()->kind(), QStringLiteral("parameters"));
}

void ConfigurationTest::fooVisualizerAndDialogFollowListings() {
    MainWindow window;
    GuiTest::prepare(window);
    const qint64 id = window.configuration()->createObject(QStringLiteral("Foo"), QStringLiteral("foo"));
    auto* foo = dynamic_cast<Foo*>(window.context()->findById(id));
    QVERIFY(window.openVisualizer(foo));
    auto* visualizer = qobject_cast<FooVisualizer*>(window.visualizers().first());
    QVERIFY(visualizer);
    QCOMPARE(visualizer->shownText(), QStringLiteral("Hello World!"));

    std::unique_ptr<SerializableDialog> base(ViewRegistry::instance().createDialog(foo, window.context(), &window));
    auto* dialog = qobject_cast<FooDialog*>(base.get());
    QVERIFY(dialog);
    dialog->setUpControls();
    QComboBox* link = dialog->linkBox(QStringLiteral("factorGraph"));
    QVERIFY(link);
    QCOMPARE(link->count(), 2);  // (none) and the setup's graph
    link->setCurrentIndex(1);
    dialog->contentEdit()->setText(QStringLiteral("changed"));
    dialog->accept();
    QCOMPARE(foo->content, QStringLiteral("changed"));
    QCOMPARE(static_cast<FWSerializable*>(foo->factorGraph), static_cast<FWSerializable*>(window.context()->canvasGraph()));
    QTRY_COMPARE(visualizer->shownText(), QStringLiteral("changed"));
    // One OK is one undo step.
    window.context()->undoStack()->undo();
    QCOMPARE(foo->content, QStringLiteral("Hello World!"));
    QVERIFY(!foo->factorGraph);
}

void ConfigurationTest::deletingANodeInTheChildInspectorRestoresItsFactors() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraph* g = window.context()->canvasGraph();
    VariableNode* a = g->addVariable(QStringLiteral("a"), 3);
    VariableNode* b = g->addVariable(QStringLiteral("b"), 2);
    FactorNode* f = g->addFactor(QStringLiteral("f"), {a, b});
    f->fillRandom(5);
    const std::vector<double> before = f->table();
    QDockWidget* inspector = window.showChildren(g);
    auto* scene = inspector->findChild<ConfigurationScene*>();
    QVERIFY(scene);
    QVERIFY(scene->creatableTypes().contains(QStringLiteral("VariableNode")));
    QVERIFY(!scene->creatableTypes().contains(QStringLiteral("Foo")));
    scene->itemFor(a->id())->setSelected(true);
    const qint64 aId = a->id();
    scene->deleteSelection();
    QVERIFY(!window.context()->findById(aId));
    QCOMPARE(f->dimensionality(), 1);
    window.context()->undoStack()->undo();
    QCOMPARE(f->dimensionality(), 2);
    QCOMPARE(f->variables().front()->id(), aId);
    QCOMPARE(f->table(), before);
}

std::unique_ptr<QObject> makeConfigurationTest() { return std::make_unique<ConfigurationTest>(); }

#include "ConfigurationTest.moc"
