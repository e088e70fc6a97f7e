#include "TestObjects.h"

#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableFactory.h"

#include <gtest/gtest.h>

namespace {

struct CountingObserver : FWSerializableObserver {
    int changes = 0;
    int destroyed = 0;
    void serializableChanged(FWSerializable*) override { ++changes; }
    void serializableDestroyed(FWSerializable*) override { ++destroyed; }
};

TEST(FWSerializable, NewObjectsGetDistinctIds) {
    TestSquare a, b;
    EXPECT_NE(a.id(), b.id());
    EXPECT_GE(a.id(), FWSerializable::firstId);
}

TEST(FWSerializable, ParentOwnsAndDeletesChildren) {
    auto* drawing = new TestDrawing(QStringLiteral("d"));
    CountingObserver watch;
    auto* square = new TestSquare(QStringLiteral("s"), drawing);
    square->addObserver(&watch);
    new TestCircle(QStringLiteral("c"), drawing);
    ASSERT_EQ(drawing->children().size(), 2u);
    EXPECT_EQ(drawing->shapes().size(), 2u);
    EXPECT_EQ(drawing->structureChanges, 2);
    delete drawing;
    EXPECT_EQ(watch.destroyed, 1);
}

TEST(FWSerializable, DeletingChildRemovesItFromParent) {
    TestDrawing drawing;
    auto* square = new TestSquare(QStringLiteral("s"), &drawing);
    delete square;
    EXPECT_TRUE(drawing.children().empty());
    EXPECT_TRUE(drawing.shapes().empty());
    EXPECT_EQ(drawing.structureChanges, 2);
}

TEST(FWSerializable, MoveChildRepositionsOneChildAndKeepsTheOthersInOrder) {
    TestDrawing drawing(QStringLiteral("d"));
    auto* a = new TestSquare(QStringLiteral("a"), &drawing);
    auto* b = new TestCircle(QStringLiteral("b"), &drawing);
    auto* c = new TestSquare(QStringLiteral("c"), &drawing);
    using Children = std::vector<FWSerializable*>;
    drawing.moveChild(c, 0);
    EXPECT_EQ(drawing.children(), (Children{c, a, b}));
    drawing.moveChild(c, 1);
    EXPECT_EQ(drawing.children(), (Children{a, c, b}));
    drawing.moveChild(a, 99);  // past the end: last
    EXPECT_EQ(drawing.children(), (Children{c, b, a}));
    EXPECT_EQ(drawing.indexOfChild(b), 1);
    TestSquare stranger(QStringLiteral("x"));
    drawing.moveChild(&stranger, 0);  // not a child: nothing happens
    EXPECT_EQ(drawing.children(), (Children{c, b, a}));
    EXPECT_EQ(drawing.indexOfChild(&stranger), -1);
}

TEST(FWSerializable, FindsAlongTheTreeByIdNameAndType) {
    FWRoot root;
    auto* drawing = new TestDrawing(QStringLiteral("drawing"), &root);
    auto* square = new TestSquare(QStringLiteral("sq"), drawing);
    auto* circle = new TestCircle(QStringLiteral("ci"), drawing);
    EXPECT_EQ(root.findById(circle->id()), circle);
    EXPECT_EQ(root.findByName(QStringLiteral("sq")), square);
    EXPECT_EQ(root.findByType(QStringLiteral("TestShape")).size(), 2u);
    EXPECT_EQ(root.findByType(QStringLiteral("TestCircle")).size(), 1u);
    EXPECT_EQ(square->root(), &root);
    EXPECT_EQ(root.findById(42), nullptr);
}

TEST(FWSerializable, AnObserverDestroyedFirstUnregistersItself) {
    TestSquare s;
    {
        CountingObserver gone;
        s.addObserver(&gone);
    }
    s.contentsChanged();  // must not reach the destroyed observer (ASan/UBSan would report it)
    SUCCEED();
}

TEST(FWSerializable, ContentsChangedNotifiesEveryObserver) {
    TestSquare s;
    CountingObserver a, b;
    s.addObserver(&a);
    s.addObserver(&b);
    s.addObserver(&a);  // registering twice notifies once
    s.contentsChanged();
    EXPECT_EQ(a.changes, 1);
    EXPECT_EQ(b.changes, 1);
    s.removeObserver(&a);
    s.contentsChanged();
    EXPECT_EQ(a.changes, 1);
    EXPECT_EQ(b.changes, 2);
}

TEST(FWSerializableFactory, KnowsTheClassHierarchy) {
    auto& f = FWSerializableFactory::instance();
    EXPECT_EQ(f.parentOf(QStringLiteral("TestSquare")), QStringLiteral("TestShape"));
    EXPECT_TRUE(f.isAbstract(QStringLiteral("TestShape")));
    EXPECT_FALSE(f.isAbstract(QStringLiteral("TestSquare")));
    EXPECT_TRUE(f.isA(QStringLiteral("TestSquare"), QStringLiteral("FWConnectorClass")));
    EXPECT_FALSE(f.isA(QStringLiteral("TestSquare"), QStringLiteral("TestCircle")));
    EXPECT_EQ(f.subclassesOf(QStringLiteral("TestShape"), true),
              QStringList({QStringLiteral("TestCircle"), QStringLiteral("TestSquare")}));
    EXPECT_EQ(f.hierarchyOf(QStringLiteral("TestLinker")),
              QStringList({"FWSerializable", "FWConnectorClass", "ExtendedConnectorClass", "TestLinker"}));
}

TEST(FWSerializableFactory, CreatesByTypeNameAndRefusesAbstractOrUnknown) {
    auto& f = FWSerializableFactory::instance();
    TestDrawing parent;
    FWSerializable* made = f.create(QStringLiteral("TestCircle"), QStringLiteral("c"), &parent);
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->getType(), QStringLiteral("TestCircle"));
    EXPECT_EQ(made->parent(), &parent);
    EXPECT_EQ(f.create(QStringLiteral("TestShape")), nullptr);
    EXPECT_EQ(f.create(QStringLiteral("NoSuchType")), nullptr);
}

TEST(FWSerializableFactory, EveryInstantiableTypeReportsItsRegisteredName) {
    auto& f = FWSerializableFactory::instance();
    for (const QString& type : f.subclassesOf(QStringLiteral("FWSerializable"), true)) {
        std::unique_ptr<FWSerializable> object(f.create(type));
        ASSERT_NE(object, nullptr) << type.toStdString();
        EXPECT_EQ(object->getType(), type);
    }
}

TEST(ExtendedConnectorClass, DeclaredLinkIsNulledWhenTargetIsDeleted) {
    FWRoot root;
    auto* drawing = new TestDrawing(QStringLiteral("d"), &root);
    auto* linker = new TestLinker(QStringLiteral("l"), &root);
    linker->drawing = drawing;  // plain assignment, as Listing 2.2 allows
    CountingObserver watch;
    linker->addObserver(&watch);
    delete drawing;
    EXPECT_EQ(linker->drawing, nullptr);
    EXPECT_EQ(watch.changes, 1);
}

TEST(ExtendedConnectorClass, RefusesTargetOfWrongClass) {
    FWRoot root;
    auto* square = new TestSquare(QStringLiteral("s"), &root);
    auto* linker = new TestLinker(QStringLiteral("l"), &root);
    EXPECT_THROW(linker->setConnectedSerializable(QStringLiteral("drawing"), square), FWError);
    EXPECT_EQ(linker->drawing, nullptr);
    auto* drawing = new TestDrawing(QStringLiteral("d"), &root);
    linker->setConnectedSerializable(QStringLiteral("drawing"), drawing);
    EXPECT_EQ(linker->drawing, drawing);
    EXPECT_EQ(linker->candidatesFor(QStringLiteral("drawing")), std::vector<FWSerializable*>({drawing}));
}

}  // namespace

// A plugin's registrations (FWPluginHost): kept together or dropped together.
TEST(FWSerializableFactory, ATransactionRollsBackEveryRegistrationAndReportsNamesRegisteredTwice) {
    auto& f = FWSerializableFactory::instance();
    const QStringList before = f.allTypes();
    const auto makeCircle = [](const QString& name, FWSerializable* parent) -> FWSerializable* {
        return new TestCircle(name, parent);
    };
    f.beginTransaction();
    f.registerClass(QStringLiteral("TransactionNewType"), QStringLiteral("FWSerializable"), makeCircle);
    f.registerClass(QStringLiteral("TestSquare"), QStringLiteral("FWSerializable"), makeCircle);
    EXPECT_EQ(f.transactionConflicts(), QStringList({QStringLiteral("TestSquare")}));
    EXPECT_EQ(f.transactionTypes(), QStringList({QStringLiteral("TransactionNewType"), QStringLiteral("TestSquare")}));
    f.rollbackTransaction();
    EXPECT_EQ(f.allTypes(), before);
    EXPECT_EQ(f.parentOf(QStringLiteral("TestSquare")), QStringLiteral("TestShape"));
    EXPECT_FALSE(f.inTransaction());

    f.beginTransaction();
    f.registerClass(QStringLiteral("TransactionKeptType"), QStringLiteral("FWSerializable"), makeCircle);
    EXPECT_TRUE(f.transactionConflicts().isEmpty());
    f.commitTransaction();
    EXPECT_TRUE(f.isKnown(QStringLiteral("TransactionKeptType")));
    EXPECT_TRUE(f.transactionTypes().isEmpty());
}
