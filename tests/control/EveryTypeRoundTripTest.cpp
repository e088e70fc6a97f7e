// Every class a setup may hold — in this executable every model library is
// linked, so every registered class is there — created through the factory,
// saved, loaded and saved again: identical files, and every object back.
#include "examplemodule/Foo.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterTree.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A value different from `item`'s, within its range, or an invalid QVariant
// when there is none.
QVariant otherValue(const FWParameterTreeItem& item) {
    const FWParameterOptions& o = item.options;
    const QString& t = item.typeName;
    if (t == QLatin1String("bool")) return !item.value.toBool();
    if (t == QLatin1String("string")) return item.value.toString() + QStringLiteral(" changed");
    if (t == QLatin1String("enum")) {
        if (item.enumNames.size() < 2) return QVariant();
        const int i = item.enumNames.indexOf(item.value.toString());
        return item.enumNames.value((i + 1) % item.enumNames.size());
    }
    if (t == QLatin1String("int") || t == QLatin1String("int64") || t == QLatin1String("double")) {
        const double v = item.value.toDouble();
        double next = t == QLatin1String("double") ? (v == 0 ? 0.5 : v * 1.25) : v + 1;
        if (next > o.maximum || next < o.minimum) next = t == QLatin1String("double") ? (v + o.minimum) / 2 : v - 1;
        if (next > o.maximum || next < o.minimum || next == v || !std::isfinite(next)) return QVariant();
        if (t == QLatin1String("int")) return static_cast<int>(next);
        if (t == QLatin1String("int64")) return static_cast<qint64>(next);
        return next;
    }
    return QVariant();
}

// Gives every editable parameter of `object` a non-default value where the
// object accepts one; returns how many it took.
int changeEveryParameter(FWSerializable& object) {
    FWTreeSavingArchive before;
    object.serializeParameters(before);
    int changed = 0;
    for (const FWParameterTreeItem& section : before.tree().children)
        for (const FWParameterTreeItem& item : section.children) {
            if (!item.editable || item.name == QLatin1String("name")) continue;
            const QVariant value = otherValue(item);
            if (!value.isValid()) continue;
            try {
                FWTreeLoadingArchive edit(section.name, item.name, value);
                object.serializeParameters(edit);
                ++changed;
            } catch (const FWError&) {
                // Refused by the object (a value that contradicts another
                // parameter): the object keeps its old value.
            }
        }
    return changed;
}

}  // namespace

TEST(RegisteredTypes, EveryInstantiableTypeOfEveryLibraryRoundTrips) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    VariableNode* a = g->addVariable(QStringLiteral("a"), 3);
    VariableNode* b = g->addVariable(QStringLiteral("b"), 2);
    g->addFactor(QStringLiteral("f"), {a, b})->fillRandom(5);
    auto* foo = new Foo(QStringLiteral("foo"), &root);
    foo->content = QStringLiteral("non-default");
    foo->factorGraph = g;
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    const QStringList types = factory.subclassesOf(QStringLiteral("FWConnectorClass"), true);
    // The model libraries are linked: their classes must be registered.
    for (const char* expected : {"RecordedDataModel", "SimulatedPendulum", "SerialPendulum", "GraphTrainer",
                                 "PendulumController", "PendulumExperiment", "GraphWorld", "MazeWorld", "HnnExperiment", "HnnTrainer", "HnnMapTrainer"})
        EXPECT_TRUE(types.contains(QLatin1String(expected))) << expected;
    for (const QString& type : types) {
        if (!root.findByType(type).empty()) continue;
        // A node lives inside a graph; everything else at the top.
        FWSerializable* parent = factory.isA(type, QStringLiteral("Node")) ? static_cast<FWSerializable*>(g) : &root;
        ASSERT_NE(factory.create(type, "made " + type, parent), nullptr) << type.toStdString();
    }
    int changed = 0;
    root.forEachDescendant([&](FWSerializable* object) {
        if (object != &root) changed += changeEveryParameter(*object);
    });
    // Dozens of classes with several parameters each.
    EXPECT_GT(changed, 2 * types.size()) << changed << " parameters changed";
    auto loaded = roundTrip(root);
    EXPECT_EQ(FWSetupFile::toXml(*loaded), FWSetupFile::toXml(root));
    EXPECT_EQ(FWSetupFile::toData(*loaded), FWSetupFile::toData(root));
    for (const QString& type : types) EXPECT_FALSE(loaded->findByType(type).empty()) << type.toStdString();
}
