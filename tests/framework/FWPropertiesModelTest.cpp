#include "TestObjects.h"

#include "framework/FWPropertiesModel.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

namespace {

struct Watch : FWSerializableObserver {
    int changes = 0;
    void serializableChanged(FWSerializable*) override { ++changes; }
};

QModelIndex findParameter(FWPropertiesModel& model, const QString& section, const QString& name) {
    for (int s = 0; s < model.rowCount(); ++s) {
        const QModelIndex si = model.index(s, 0);
        if (model.data(si).toString() != section && !(s == 0 && section == QLatin1String("object"))) continue;
        for (int r = 0; r < model.rowCount(si); ++r)
            if (model.data(model.index(r, 0, si)).toString() == name) return model.index(r, 1, si);
    }
    return QModelIndex();
}

TEST(FWPropertiesModel, ShowsOneSectionPerClassInHierarchyOrder) {
    TestSquare square(QStringLiteral("sq"));
    FWPropertiesModel model;
    model.setSerializable(&square);
    ASSERT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.data(model.index(0, 0)).toString(), QStringLiteral("sq"));  // object header, as in Fig. 2.4
    EXPECT_EQ(model.data(model.index(1, 0)).toString(), QStringLiteral("TestShape"));
    EXPECT_EQ(model.data(model.index(2, 0)).toString(), QStringLiteral("TestSquare"));
    EXPECT_TRUE(model.data(model.index(1, 0), FWPropertiesModel::IsSectionRole).toBool());
    const QModelIndex header = model.index(0, 0);
    ASSERT_EQ(model.rowCount(header), 3);
    EXPECT_EQ(model.data(model.index(0, 1, header)).toString(), QStringLiteral("TestSquare"));
    EXPECT_EQ(model.data(model.index(2, 1, header)).toLongLong(), square.id());
    EXPECT_EQ(model.data(findParameter(model, "TestSquare", "side")).toDouble(), 2.0);
}

TEST(FWPropertiesModel, EditReachesTheObjectAndItsObservers) {
    TestAllTypes object(QStringLiteral("o"));
    Watch watch;
    object.addObserver(&watch);
    FWPropertiesModel model;
    model.setSerializable(&object);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);

    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "count"), 17));
    EXPECT_EQ(object.count, 17);
    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "ratio"), 0.25));
    EXPECT_EQ(object.ratio, 0.25);
    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "flag"), true));
    EXPECT_TRUE(object.flag);
    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "text"), QStringLiteral("new")));
    EXPECT_EQ(object.text, QStringLiteral("new"));
    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "mode"), QStringLiteral("beta")));
    EXPECT_EQ(object.mode, TestAllTypes::Mode::Beta);
    EXPECT_TRUE(model.setData(findParameter(model, "object", "name"), QStringLiteral("renamed")));
    EXPECT_EQ(object.name(), QStringLiteral("renamed"));
    EXPECT_EQ(watch.changes, 6);
    EXPECT_GE(changed.count(), 6);
    EXPECT_EQ(model.data(findParameter(model, "TestAllTypes", "count")).toInt(), 17);
}

TEST(FWPropertiesModel, RefusedEditLeavesObjectUnchanged) {
    TestAllTypes object;
    Watch watch;
    object.addObserver(&watch);
    FWPropertiesModel model;
    model.setSerializable(&object);
    EXPECT_FALSE(model.setData(findParameter(model, "TestAllTypes", "ratio"), 3.0));  // range [0, 1]
    EXPECT_EQ(object.ratio, 0.5);
    EXPECT_NE(model.lastError().indexOf(QStringLiteral("outside the allowed range")), -1);
    EXPECT_FALSE(model.setData(findParameter(model, "TestAllTypes", "count"), QStringLiteral("lots")));
    EXPECT_FALSE(model.setData(findParameter(model, "TestAllTypes", "mode"), QStringLiteral("delta")));
    EXPECT_EQ(watch.changes, 0);
    // Lists and links are not editable in place.
    EXPECT_FALSE(model.flags(findParameter(model, "TestAllTypes", "words")) & Qt::ItemIsEditable);
    EXPECT_TRUE(model.flags(findParameter(model, "TestAllTypes", "count")) & Qt::ItemIsEditable);
}

TEST(FWPropertiesModel, FollowsChangesMadeElsewhere) {
    TestAllTypes object;
    FWPropertiesModel model;
    model.setSerializable(&object);
    object.count = 99;
    object.contentsChanged();
    EXPECT_EQ(model.data(findParameter(model, "TestAllTypes", "count")).toInt(), 99);
}

TEST(FWPropertiesModel, EditHandlerCanRouteEditsElsewhere) {
    TestAllTypes object;
    FWPropertiesModel model;
    model.setSerializable(&object);
    QString seen;
    model.setEditHandler([&](FWSerializable* o, const QString& section, const QString& parameter, const QVariant& v,
                             QString* error) {
        seen = section + "/" + parameter + "=" + v.toString();
        return FWPropertiesModel::applyEdit(o, section, parameter, v, error);
    });
    EXPECT_TRUE(model.setData(findParameter(model, "TestAllTypes", "count"), 5));
    EXPECT_EQ(seen, QStringLiteral("TestAllTypes/count=5"));
    EXPECT_EQ(object.count, 5);
}

TEST(FWPropertiesModel, ForgetsADeletedObject) {
    auto* object = new TestSquare;
    FWPropertiesModel model;
    model.setSerializable(object);
    delete object;
    EXPECT_EQ(model.serializable(), nullptr);
    EXPECT_EQ(model.rowCount(), 0);
}

}  // namespace
