// The typed changes of factor-graph edits: connections, tables, parameters.
#include "FactorGraphTestUtil.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

struct Recorder : FWSerializableObserver {
    std::vector<FWChange> changes;
    int untyped = 0;
    void serializableChanged(FWSerializable*) override { ++untyped; }
    void changeReported(const FWChange& change) override { changes.push_back(change); }
    int count(FWChange::Kind kind) const {
        int n = 0;
        for (const FWChange& c : changes) n += c.kind == kind;
        return n;
    }
};

TEST(FactorGraphChanges, ConnectAndDisconnectAreLinkChangesNamingTheVariable) {
    FactorGraph g;
    VariableNode* a = g.addVariable(QStringLiteral("a"), 2);
    VariableNode* b = g.addVariable(QStringLiteral("b"), 3);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    Recorder r;
    f->addObserver(&r);
    f->connect(b);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].kind, FWChange::Kind::LinkChanged);
    EXPECT_EQ(r.changes[0].object, f);
    EXPECT_EQ(r.changes[0].objectId, f->id());
    EXPECT_EQ(r.changes[0].other, b);
    EXPECT_EQ(r.changes[0].otherId, b->id());
    f->disconnect(a);
    ASSERT_EQ(r.changes.size(), 2u);
    EXPECT_EQ(r.changes[1].kind, FWChange::Kind::LinkChanged);
    EXPECT_EQ(r.changes[1].otherId, a->id());
    // Deleting a connected variable disconnects it: the factor says so.
    const qint64 bId = b->id();
    delete b;
    ASSERT_EQ(r.changes.size(), 3u);
    EXPECT_EQ(r.changes[2].kind, FWChange::Kind::LinkChanged);
    EXPECT_EQ(r.changes[2].otherId, bId);
    EXPECT_EQ(r.untyped, 0);
}

TEST(FactorGraphChanges, TableEditsAreDataChanges) {
    FactorGraph g;
    VariableNode* a = g.addVariable(QStringLiteral("a"), 2);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    Recorder r;
    f->addObserver(&r);
    f->setTable({0.25, 0.75});
    f->setEntry({0}, 0.5);
    f->fillUniform();
    f->normalize();
    a->setStates(3);  // resamples the factor along a's axis
    EXPECT_EQ(r.count(FWChange::Kind::DataChanged), 5);
    EXPECT_EQ(static_cast<int>(r.changes.size()), 5);
    for (const FWChange& c : r.changes) EXPECT_EQ(c.object, f);
}

TEST(FactorGraphChanges, NodesAddedAndRemovedAreReportedByTheGraph) {
    FactorGraph g;
    Recorder r;
    g.addObserver(&r);
    VariableNode* a = g.addVariable(QStringLiteral("a"), 2);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    ASSERT_EQ(r.count(FWChange::Kind::ChildAdded), 2);
    EXPECT_EQ(r.changes[0].otherId, a->id());
    const qint64 fId = f->id();
    delete f;
    ASSERT_EQ(r.count(FWChange::Kind::ChildRemoved), 1);
    EXPECT_EQ(r.changes.back().kind, FWChange::Kind::ChildRemoved);
    EXPECT_EQ(r.changes.back().otherId, fId);
}

TEST(FactorGraphChanges, PositionEvidenceAndCpdModeAreParameterChanges) {
    FactorGraph g;
    VariableNode* a = g.addVariable(QStringLiteral("a"), 2);
    FactorNode* f = g.addFactor(QStringLiteral("f"), {a});
    Recorder ra, rf;
    a->addObserver(&ra);
    f->addObserver(&rf);
    a->setPosition(QPointF(10, 20));
    a->clamp(1);
    a->clearEvidence();
    f->setCpdMode(true);
    EXPECT_EQ(ra.count(FWChange::Kind::ParameterChanged), 3);
    EXPECT_EQ(rf.count(FWChange::Kind::ParameterChanged), 1);
    EXPECT_EQ(ra.untyped + rf.untyped, 0);
}

}  // namespace
