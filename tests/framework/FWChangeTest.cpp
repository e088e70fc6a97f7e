// Typed changes: an object says what changed, and the kind, the object and
// the other party are the right ones.
#include "TestObjects.h"

#include "framework/FWPropertiesModel.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

// Records typed changes, counts untyped ones.
struct Recorder : FWSerializableObserver {
    std::vector<FWChange> changes;
    int untyped = 0;
    void serializableChanged(FWSerializable*) override { ++untyped; }
    void changeReported(const FWChange& change) override { changes.push_back(change); }
};

// Does not override changeReported: sees every change as before.
struct PlainObserver : FWSerializableObserver {
    std::vector<FWSerializable*> seen;
    void serializableChanged(FWSerializable* s) override { seen.push_back(s); }
};

TEST(FWChange, AddingAndRemovingAChildIsReportedByTheParent) {
    TestDrawing drawing(QStringLiteral("d"));
    Recorder r;
    drawing.addObserver(&r);
    auto* square = new TestSquare(QStringLiteral("s"), &drawing);
    const qint64 squareId = square->id();
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::ChildAdded);
    EXPECT_EQ(r.changes[0].object, &drawing);
    EXPECT_EQ(r.changes[0].objectId, drawing.id());
    EXPECT_EQ(r.changes[0].other, square);
    EXPECT_EQ(r.changes[0].otherId, squareId);

    drawing.takeChild(square);
    ASSERT_EQ(r.changes.size(), 2u);
    EXPECT_EQ(r.changes[1].kind, FWChange::Kind::ChildRemoved);
    EXPECT_EQ(r.changes[1].otherId, squareId);

    square->setParent(&drawing);
    ASSERT_EQ(r.changes.size(), 3u);
    EXPECT_EQ(r.changes[2].kind, FWChange::Kind::ChildAdded);

    delete square;
    ASSERT_EQ(r.changes.size(), 4u);
    EXPECT_EQ(r.changes[3].kind, FWChange::Kind::ChildRemoved);
    EXPECT_EQ(r.changes[3].otherId, squareId);
    EXPECT_EQ(r.untyped, 0);
}

TEST(FWChange, ANewIdOfAnAttachedChildReadsAsRemovedAndAdded) {
    TestDrawing drawing;
    auto* square = new TestSquare(QString(), &drawing);
    const qint64 old = square->id();
    Recorder r;
    drawing.addObserver(&r);
    square->setId(old + 1000);
    ASSERT_EQ(r.changes.size(), 2u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::ChildRemoved);
    EXPECT_EQ(r.changes[0].otherId, old);
    EXPECT_EQ(r.changes[1].kind, FWChange::Kind::ChildAdded);
    EXPECT_EQ(r.changes[1].otherId, old + 1000);
}

TEST(FWChange, ADeclaredLinkReportsItsTarget) {
    TestDrawing drawing;
    TestLinker linker;
    Recorder r;
    linker.addObserver(&r);
    linker.setConnectedSerializable(QStringLiteral("drawing"), &drawing);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::LinkChanged);
    EXPECT_EQ(r.changes[0].object, &linker);
    EXPECT_EQ(r.changes[0].otherId, drawing.id());
    linker.setConnectedSerializable(QStringLiteral("drawing"), nullptr);
    ASSERT_EQ(r.changes.size(), 2u);
    EXPECT_EQ(r.changes[1].kind, FWChange::Kind::LinkChanged);
    EXPECT_EQ(r.changes[1].otherId, 0);
}

TEST(FWChange, DeletingALinkTargetReportsALinkChange) {
    auto* drawing = new TestDrawing;
    TestLinker linker;
    linker.setConnectedSerializable(QStringLiteral("drawing"), drawing);
    Recorder r;
    linker.addObserver(&r);
    delete drawing;
    EXPECT_EQ(linker.drawing, nullptr);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::LinkChanged);
}

TEST(FWChange, AParameterEditIsAParameterChange) {
    TestSquare square(QStringLiteral("sq"));
    Recorder r;
    square.addObserver(&r);
    QString error;
    ASSERT_TRUE(FWPropertiesModel::applyEdit(&square, QStringLiteral("TestSquare"), QStringLiteral("side"), 5.0, &error))
        << error.toStdString();
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::ParameterChanged);
    EXPECT_EQ(r.changes[0].object, &square);
    EXPECT_EQ(r.changes[0].objectId, square.id());
    // A rename is a parameter change too.
    ASSERT_TRUE(FWPropertiesModel::applyEdit(&square, QStringLiteral("object"), QStringLiteral("name"),
                                             QStringLiteral("renamed"), &error));
    ASSERT_EQ(r.changes.size(), 2u);
    EXPECT_EQ(r.changes[1].kind, FWChange::Kind::ParameterChanged);
    EXPECT_EQ(r.untyped, 0);
}

TEST(FWChange, ContentsChangedStaysUntypedAndPlainObserversSeeEverything) {
    TestDrawing drawing;
    Recorder r;
    PlainObserver plain;
    drawing.addObserver(&r);
    drawing.addObserver(&plain);
    drawing.contentsChanged();
    EXPECT_EQ(r.untyped, 1);
    EXPECT_TRUE(r.changes.empty());
    new TestSquare(QString(), &drawing);
    drawing.setName(QStringLiteral("n"));
    // The plain observer saw all three, typed or not, as serializableChanged.
    ASSERT_EQ(plain.seen.size(), 3u);
    for (FWSerializable* s : plain.seen) EXPECT_EQ(s, &drawing);
    EXPECT_EQ(r.changes.size(), 2u);
}

TEST(FWChange, ManyObserversAreAllNotifiedAndMayUnregisterWhileNotified) {
    TestDrawing drawing;
    std::vector<Recorder> many(20);  // more than fit on the stack copy
    for (Recorder& r : many) drawing.addObserver(&r);
    struct Leaver : FWSerializableObserver {
        FWSerializable* from = nullptr;
        FWSerializableObserver* alsoRemove = nullptr;
        void serializableChanged(FWSerializable*) override {}
        void changeReported(const FWChange&) override {
            from->removeObserver(this);
            from->removeObserver(alsoRemove);
        }
    } leaver;
    leaver.from = &drawing;
    leaver.alsoRemove = &many.back();
    drawing.addObserver(&leaver);
    drawing.addObserver(&many.back());  // already there: not added twice
    drawing.setName(QStringLiteral("x"));
    for (std::size_t i = 0; i + 1 < many.size(); ++i) EXPECT_EQ(many[i].changes.size(), 1u);
    // Registered before the leaver, so notified before it left.
    EXPECT_EQ(many.back().changes.size(), 1u);
    drawing.setName(QStringLiteral("y"));
    EXPECT_EQ(many.back().changes.size(), 1u);
    EXPECT_EQ(many.front().changes.size(), 2u);
}

TEST(FWChange, KindsHaveNames) {
    EXPECT_STREQ(FWChange::kindName(FWChange::Kind::ChildAdded), "ChildAdded");
    EXPECT_STREQ(FWChange::kindName(FWChange::Kind::DataChanged), "DataChanged");
}

}  // namespace
