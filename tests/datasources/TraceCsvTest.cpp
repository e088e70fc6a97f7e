// The trace CSV reader and writer (datasources/TraceCsv.h): every kind of
// bad file with its exact line and column, nothing applied on refusal,
// clamping, a RecordedDataModel taking the header's names, the round trip.
#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "datasources/TraceCsv.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A model like a pendulum's: angle (circular), speed (+-100), motor (+-1).
struct Fixture {
    Fixture() {
        model.setQuantities({QStringLiteral("angle"), QStringLiteral("speed"), QStringLiteral("motor")});
        model.addVariable(QStringLiteral("A"), QStringLiteral("angle"), 12, 0, 360, true);
        model.addVariable(QStringLiteral("S"), QStringLiteral("speed"), 10, -100, 100);
        model.addVariable(QStringLiteral("M"), QStringLiteral("motor"), 5, -1, 1);
    }
    RecordedDataModel model{QStringLiteral("pendulum")};
};

// The message parse() refuses `text` with ("" if it accepts it).
std::string refusal(const std::string& text, const DataModel& model, bool clamp = false) {
    try {
        TraceCsv::parse(QByteArray::fromStdString(text), "t.csv", model, clamp);
    } catch (const FWError& e) {
        return e.what();
    }
    return std::string();
}

class ModelWithFixedQuantities : public DataModel {
public:
    ModelWithFixedQuantities() : DataModel(QStringLiteral("fixed")) {
        addVariable(QStringLiteral("X"), QStringLiteral("x"), 4, 0, 10);
    }
    QString getType() const override { return QStringLiteral("RecordedDataModel"); }
    QStringList quantities() const override { return {QStringLiteral("x"), QStringLiteral("y")}; }
};

TEST(TraceCsv, EveryBadFileNamesTheLineAndColumn) {
    Fixture f;
    const ModelWithFixedQuantities fixed;
    EXPECT_EQ(refusal("", fixed), "t.csv:1: no header line (expected the quantities of 'fixed': x, y)");
    EXPECT_EQ(refusal("x,y,z\n", fixed), "t.csv:1:5: unknown column 'z' (the model 'fixed' has: x, y)");
    EXPECT_EQ(refusal("y\n1\n", fixed), "t.csv:1: no column 'x' (the model 'fixed' needs: x, y)");
    EXPECT_EQ(refusal("x,y,x\n", fixed), "t.csv:1:5: column 'x' appears twice");
    EXPECT_EQ(refusal("x,,y\n", fixed), "t.csv:1:3: empty column name");
    const std::string header = "angle,speed,motor\n";
    EXPECT_EQ(refusal(header + "1,2,0\n1,2,0,7\n", f.model),
              "t.csv:3:7: 4 field(s), expected 3 (one per column of the header)");
    EXPECT_EQ(refusal(header + "1,2\n", f.model), "t.csv:2:4: 2 field(s), expected 3 (one per column of the header)");
    EXPECT_EQ(refusal(header + "1,2,0\n\n", f.model),
              "t.csv:3:1: 1 field(s), expected 3 (one per column of the header)");
    EXPECT_EQ(refusal(header + "1, 2x ,0\n", f.model), "t.csv:2:4: '2x' is not a number (column 'speed')");
    EXPECT_EQ(refusal(header + "1,2,nan\n", f.model), "t.csv:2:5: 'nan' is not a finite number (column 'motor')");
    EXPECT_EQ(refusal(header + "inf,2,0\n", f.model), "t.csv:2:1: 'inf' is not a finite number (column 'angle')");
    EXPECT_EQ(refusal(header + "1,-1e999,0\n", f.model), "t.csv:2:3: '-1e999' is not a finite number (column 'speed')");
    EXPECT_EQ(refusal(header + "1,,0\n", f.model), "t.csv:2:3: empty field (column 'speed')");
    EXPECT_EQ(
        refusal(header + "1,2,0\n1,2,1.5\n", f.model),
        "t.csv:3:5: motor = 1.5 lies outside the range [-1, 1] of data variable 'M' (clamping was not asked for)");
    // A RecordedDataModel takes the header's names, but its variables' quantities must be there.
    EXPECT_EQ(refusal("angle,motor\n", f.model),
              "t.csv:1: no column 'speed', which data variable 'S' of 'pendulum' observes");
}

TEST(TraceCsv, ARefusedImportLeavesTheModelAsItWas) {
    Fixture f;
    f.model.appendDataPoint({5, 6, 0});
    const std::vector<double> before = f.model.trace();
    EXPECT_THROW(TraceCsv::parse("angle,speed,motor\n1,2,0\n1,2,x\n", "t.csv", f.model, false), FWError);
    EXPECT_EQ(f.model.trace(), before);
    EXPECT_EQ(f.model.quantities(), (QStringList{"angle", "speed", "motor"}));
}

TEST(TraceCsv, ColumnsInAnyOrderBlanksCrlfAndBom) {
    Fixture f;
    const TraceCsv::Imported i =
        TraceCsv::parse("\xEF\xBB\xBFmotor , angle,speed\r\n0.5, 370 ,-2.5e1\r\n-1,0,0\r\n", "t.csv", f.model, false);
    // A circular variable's range does not bound its values (they wrap).
    EXPECT_EQ(i.trace.quantities, (QStringList{"motor", "angle", "speed"}));
    EXPECT_EQ(i.trace.values, (std::vector<double>{0.5, 370, -25, -1, 0, 0}));
    const ModelWithFixedQuantities fixed;
    const TraceCsv::Imported reordered = TraceCsv::parse("y,x\n1,2\n", "t.csv", fixed, false);
    EXPECT_EQ(reordered.trace.quantities, (QStringList{"x", "y"}));
    EXPECT_EQ(reordered.trace.values, (std::vector<double>{2, 1}));
}

TEST(TraceCsv, ClampingCountsAndNamesTheFirst) {
    Fixture f;
    const TraceCsv::Imported i =
        TraceCsv::parse("angle,speed,motor\n1,2,0\n1,-250,3\n1,101,0\n", "t.csv", f.model, true);
    EXPECT_EQ(i.trace.values, (std::vector<double>{1, 2, 0, 1, -100, 1, 1, 100, 0}));
    EXPECT_EQ(i.clamped, 3);
    EXPECT_EQ(i.clampWarning(),
              "clamped 3 value(s) into their variables' ranges (the first: line 3, column 3, speed = -250 -> -100)");
    // Two variables on one quantity: the narrower range holds.
    f.model.addVariable(QStringLiteral("S narrow"), QStringLiteral("speed"), 4, -50, 50, false, 1);
    const TraceCsv::Imported narrow = TraceCsv::parse("angle,speed,motor\n1,-70,0\n", "t.csv", f.model, true);
    EXPECT_EQ(narrow.trace.values, (std::vector<double>{1, -50, 0}));
}

TEST(TraceCsv, WriteThenReadGivesTheSameDoubles) {
    Fixture f;
    f.model.appendDataPoint({0.1, -1.0 / 3.0, 0.7});
    f.model.appendDataPoint({359.99999999999994, 99.5, -1});
    const QByteArray text = TraceCsv::format(f.model);
    EXPECT_TRUE(text.startsWith("angle,speed,motor\n0.10000000000000001,"));
    RecordedDataModel other(QStringLiteral("other"));
    const TraceCsv::Imported i = TraceCsv::parse(text, "t.csv", other, false);
    TraceCsv::install(other, i.trace);
    EXPECT_EQ(other.quantities(), f.model.quantities());
    EXPECT_EQ(other.trace(), f.model.trace());
}

TEST(TraceCsv, InstallReplacesTheTraceAndCanBeUndone) {
    Fixture f;
    f.model.appendDataPoint({1, 2, 0});
    const TraceCsv::Trace before = TraceCsv::current(f.model);
    TraceCsv::install(f.model, TraceCsv::parse("speed,angle,motor,extra\n3,4,0,9\n", "t.csv", f.model, false).trace);
    EXPECT_EQ(f.model.quantities(), (QStringList{"speed", "angle", "motor", "extra"}));
    EXPECT_EQ(f.model.trace(), (std::vector<double>{3, 4, 0, 9}));
    f.model.selectDataPoint(0);
    EXPECT_EQ(f.model.variable(QStringLiteral("S"))->value(), 3);
    TraceCsv::install(f.model, before);
    EXPECT_EQ(f.model.quantities(), before.quantities);
    EXPECT_EQ(f.model.trace(), before.values);
    // A model with fixed quantities refuses another set of columns, unchanged.
    ModelWithFixedQuantities fixed;
    fixed.appendDataPoint({1, 2});
    TraceCsv::Trace wrong;
    wrong.quantities = QStringList{"y", "x"};
    wrong.values = {1, 2};
    EXPECT_THROW(TraceCsv::install(fixed, wrong), FWError);
    EXPECT_EQ(fixed.trace(), (std::vector<double>{1, 2}));
}

}  // namespace
