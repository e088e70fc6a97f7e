// A node type that exists only in this test gets its own canvas look,
// palette entry and dialog through the registries, without any change to
// the scene or the main window.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/Node.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ZoomableView.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/NodeItem.h"
#include "gui/dialogs/SerializableDialog.h"
#include "gui/views/ViewRegistry.h"

#include <QAction>
#include <QUndoStack>
#include <QtTest>

#include <memory>

namespace {

// The test's node type: a "beacon" with one integer parameter.
class TestBeaconNode : public Node {
public:
    explicit TestBeaconNode(const QString& name = QString(), FWSerializable* parent = nullptr) : Node(name, parent) {}
    QString getType() const override { return QStringLiteral("TestBeaconNode"); }
    int strength = 0;

protected:
    void serializeParameters(FWParameterSynchronizationInterface& archive) override {
        Node::serializeParameters(archive);
        if (archive.openSection(QStringLiteral("TestBeaconNode")) == ARCHIVE_OK) {
            archive.synchronize(QStringLiteral("strength"), strength);
            archive.closeSection();
        }
    }
};

// Its canvas look: a yellow diamond showing the strength.
class TestBeaconItem : public NodeItem {
public:
    explicit TestBeaconItem(qint64 nodeId)
        : NodeItem(nodeId, NodeStyle{NodeShape::Diamond, QColor(0xff, 0xee, 0x88), QSizeF(70, 50), 4}) {}

protected:
    void syncDetails(Node* node) override {
        auto* beacon = dynamic_cast<TestBeaconNode*>(node);
        setDetail(QStringLiteral("strength %1").arg(beacon ? beacon->strength : -1));
    }
};

// Its dialog.
class TestBeaconDialog : public SerializableDialog {
public:
    TestBeaconDialog(TestBeaconNode* node, QWidget* parent) : SerializableDialog(node, parent) {}
};

CanvasRegistry::PaletteEntry beaconEntry() {
    CanvasRegistry::PaletteEntry e;
    e.label = QStringLiteral("Add beacons");
    e.tooltip = QStringLiteral("A test node type");
    e.namePrefix = QStringLiteral("b");
    e.order = 50;
    // New beacons start at strength 7.
    e.initialize = [](Node* node, const CanvasRegistry::Creation&) {
        if (auto* b = dynamic_cast<TestBeaconNode*>(node)) b->strength = 7;
    };
    return e;
}

}  // namespace

REGISTER_SERIALIZABLE(TestBeaconNode, Node)
REGISTER_CANVAS_ITEM(TestBeaconNode, TestBeaconItem)
REGISTER_PALETTE_ENTRY(TestBeaconNode, beaconEntry)
REGISTER_DIALOG(TestBeaconNode, TestBeaconDialog)

class CanvasRegistryTest : public QObject {
    Q_OBJECT
private slots:
    void paletteIsBuiltFromRegisteredNodeTypes();
    void aTestNodeTypeIsAddedThroughItsPaletteModeAndUndone();
    void aNewFactorIsConnectedToTheSelectedVariablesInOneUndoStep();
    void aRefusedPluginsViewsAreRolledBack();
};

// What FWPluginHost does with a plugin's views: registrations over existing
// ones are conflicts, and a rollback leaves the registries as they were.
void CanvasRegistryTest::aRefusedPluginsViewsAreRolledBack() {
    ViewRegistry& views = ViewRegistry::instance();
    CanvasRegistry& canvas = CanvasRegistry::instance();
    const QString beacon = QStringLiteral("TestBeaconNode");
    const std::size_t paletteBefore = canvas.palette().size();
    TestBeaconNode node;

    views.beginTransaction();
    canvas.beginTransaction();
    views.registerDialog(beacon, [](FWSerializable*, EditorContext*, QWidget*) -> SerializableDialog* { return nullptr; });
    views.registerDialog(QStringLiteral("TransactionOnlyType"),
                         [](FWSerializable*, EditorContext*, QWidget*) -> SerializableDialog* { return nullptr; });
    canvas.registerItem(beacon, [](qint64) -> NodeItem* { return nullptr; });
    QCOMPARE(views.transactionConflicts(), QStringList({QStringLiteral("dialog of TestBeaconNode")}));
    QCOMPARE(canvas.transactionConflicts(), QStringList({QStringLiteral("canvas item of TestBeaconNode")}));
    views.rollbackTransaction();
    canvas.rollbackTransaction();

    // The test's own dialog and item are back, the plugin's are gone.
    std::unique_ptr<SerializableDialog> dialog(views.createDialog(&node, nullptr, nullptr));
    QVERIFY(dynamic_cast<TestBeaconDialog*>(dialog.get()));
    std::unique_ptr<NodeItem> item(canvas.createItem(beacon, 1));
    QVERIFY(dynamic_cast<TestBeaconItem*>(item.get()));
    QCOMPARE(canvas.palette().size(), paletteBefore);
    QVERIFY(views.transactionConflicts().isEmpty());
}

void CanvasRegistryTest::paletteIsBuiltFromRegisteredNodeTypes() {
    QStringList types;
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette()) types << e.type;
    // The built-in types, the test's beacon, then the HNN node types.
    const QStringList hnn = {QStringLiteral("HnnPositionNode"),    QStringLiteral("HnnDestinationNode"),
                             QStringLiteral("HnnSubgoalNode"),     QStringLiteral("HnnInstructionNode"),
                             QStringLiteral("HnnActionNode"),      QStringLiteral("HnnPositionMapNode"),
                             QStringLiteral("HnnDestinationMapNode"), QStringLiteral("HnnInstructorNode"),
                             QStringLiteral("HnnSumNode"),         QStringLiteral("HnnActionInstructorNode")};
    QCOMPARE(types, QStringList({QStringLiteral("VariableNode"), QStringLiteral("FactorNode"),
                                 QStringLiteral("TestBeaconNode")}) +
                        hnn);

    MainWindow window;
    GuiTest::prepare(window);
    QStringList modes;
    for (QAction* a : window.canvasModeActions()) modes << a->data().toString();
    QCOMPARE(modes, QStringList({QStringLiteral("select"), QStringLiteral("VariableNode"), QStringLiteral("FactorNode"),
                                 QStringLiteral("TestBeaconNode")}) +
                        hnn + QStringList({QStringLiteral("connect")}));
    QAction* beacon = window.canvasModeActions()[3];
    QCOMPARE(beacon->text(), QStringLiteral("Add beacons"));
    QCOMPARE(beacon->toolTip(), QStringLiteral("A test node type"));
    QVERIFY(!beacon->icon().isNull());  // drawn from the item, no resource needed
}

void CanvasRegistryTest::aTestNodeTypeIsAddedThroughItsPaletteModeAndUndone() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    ZoomableView* view = window.canvasView();
    view->centerOn(0, 0);
    FactorGraph* g = window.context()->canvasGraph();
    QVERIFY(g);

    QAction* beaconMode = nullptr;
    for (QAction* a : window.canvasModeActions())
        if (a->data().toString() == QLatin1String("TestBeaconNode")) beaconMode = a;
    QVERIFY(beaconMode);
    beaconMode->trigger();
    QCOMPARE(scene->mode(), FactorGraphScene::Mode::AddNode);
    QCOMPARE(scene->addNodeType(), QStringLiteral("TestBeaconNode"));
    QVERIFY(beaconMode->isChecked());

    GuiTest::click(view, QPointF(40, 60));
    QCOMPARE(int(g->children().size()), 1);
    auto* node = dynamic_cast<TestBeaconNode*>(g->children().front());
    QVERIFY(node);
    QCOMPARE(node->name(), QStringLiteral("b1"));
    QCOMPARE(node->strength, 7);
    QCOMPARE(node->position(), QPointF(40, 60));
    const qint64 id = node->id();
    auto* item = dynamic_cast<TestBeaconItem*>(scene->itemFor(id));
    QVERIFY(item);
    QCOMPARE(item->detail(), QStringLiteral("strength 7"));
    QVERIFY(!item->showsBelief());

    // The dialog comes from the view registry.
    std::unique_ptr<SerializableDialog> dialog(
        ViewRegistry::instance().createDialog(node, window.context(), &window));
    QVERIFY(dynamic_cast<TestBeaconDialog*>(dialog.get()));
    dialog.reset();

    // One undo step, by id: undo removes node and item, redo brings both back.
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 1);
    stack->undo();
    QVERIFY(!window.context()->findById(id));
    QCOMPARE(int(g->children().size()), 0);
    QVERIFY(!scene->itemFor(id));
    stack->redo();
    auto* again = dynamic_cast<TestBeaconNode*>(window.context()->findById(id));
    QVERIFY(again);
    QCOMPARE(again->strength, 7);
    QVERIFY(dynamic_cast<TestBeaconItem*>(scene->itemFor(id)));

    // Back to select mode: the beacon action is no longer checked.
    scene->setMode(FactorGraphScene::Mode::Select);
    QVERIFY(!beaconMode->isChecked());
}

void CanvasRegistryTest::aNewFactorIsConnectedToTheSelectedVariablesInOneUndoStep() {
    MainWindow window;
    GuiTest::prepare(window);
    FactorGraphScene* scene = window.canvas();
    FactorGraph* g = window.context()->canvasGraph();
    const qint64 a = scene->createNode(QStringLiteral("VariableNode"), QPointF(-100, 0));
    const qint64 b = scene->createNode(QStringLiteral("VariableNode"), QPointF(100, 0));
    QCOMPARE(window.context()->findById(a)->name(), QStringLiteral("x1"));
    scene->itemFor(a)->setSelected(true);
    scene->itemFor(b)->setSelected(true);
    const qint64 f = scene->createNode(QStringLiteral("FactorNode"), QPointF(0, 80));
    QCOMPARE(int(g->factors().size()), 1);
    QCOMPARE(g->factors()[0]->id(), f);
    QCOMPARE(g->factors()[0]->dimensionality(), 2);
    QVERIFY(scene->connectionItem(f, a));
    QVERIFY(scene->connectionItem(f, b));
    QUndoStack* stack = window.context()->undoStack();
    QCOMPARE(stack->count(), 3);
    stack->undo();
    QVERIFY(g->factors().empty());
    QVERIFY(!scene->connectionItem(f, a));
    stack->redo();
    QCOMPARE(g->factors()[0]->dimensionality(), 2);
}

std::unique_ptr<QObject> makeCanvasRegistryTest() { return std::make_unique<CanvasRegistryTest>(); }

#include "CanvasRegistryTest.moc"
