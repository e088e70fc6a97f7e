#include <numeric>
#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWPropertiesModel.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>

namespace {

void makeAngle(DataVariable& v, int states, DataVariable::Encoding encoding) {
    v.setRange(0, 360);
    v.setStates(states);
    v.setCircular(true);
    v.setEncoding(encoding);
}

TEST(DataVariable, SingleStateEncodingPicksTheNearestCentre) {
    DataVariable v;
    makeAngle(v, 12, DataVariable::Encoding::SingleState);
    EXPECT_EQ(v.centre(0), 15);
    EXPECT_EQ(v.stateOf(29.9), 0);
    EXPECT_EQ(v.stateOf(30), 1);
    EXPECT_EQ(v.stateOf(-1), 11);   // wraps
    EXPECT_EQ(v.stateOf(361), 0);
    const std::vector<double> m = v.encode(100);
    EXPECT_EQ(m[3], 1.0);
    EXPECT_EQ(std::accumulate(m.begin(), m.end(), 0.0), 1.0);
    v.setCircular(false);
    EXPECT_EQ(v.stateOf(-50), 0);  // clamps
    EXPECT_EQ(v.stateOf(999), 11);
}

TEST(DataVariable, PopulationCodeDecaysExponentiallyAroundTheValue) {
    DataVariable v;
    makeAngle(v, 12, DataVariable::Encoding::PopulationCode);
    v.setDecay(2);
    const std::vector<double> m = v.encode(15);  // on centre 0
    EXPECT_DOUBLE_EQ(m[0], 1.0);
    EXPECT_DOUBLE_EQ(m[1], std::exp(-2.0));
    EXPECT_DOUBLE_EQ(m[11], std::exp(-2.0));  // around the circle
    EXPECT_DOUBLE_EQ(m[6], std::exp(-12.0));
}

TEST(DataVariable, LinearEncodingSplitsBetweenTheTwoNearestStates) {
    DataVariable v;
    makeAngle(v, 12, DataVariable::Encoding::Linear);
    std::vector<double> m = v.encode(22.5);  // a quarter of the way from centre 0 to 1
    EXPECT_NEAR(m[0], 0.75, 1e-12);
    EXPECT_NEAR(m[1], 0.25, 1e-12);
    m = v.encode(355);  // between centre 11 (345) and centre 0 (375 = 15)
    EXPECT_NEAR(m[11], 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(m[0], 1.0 / 3.0, 1e-12);
}

TEST(DataVariable, DecodersMaximumMeanAndCircularMean) {
    DataVariable v;
    makeAngle(v, 12, DataVariable::Encoding::SingleState);
    std::vector<double> m(12, 0.0);
    m[0] = 0.5;
    m[11] = 0.5;  // around 0 degrees
    v.setDecoder(DataVariable::Decoder::Mean);
    EXPECT_NEAR(v.decode(m), 180, 1e-9);  // the mean is pulled to the middle (Fig. 3.3 b)
    v.setDecoder(DataVariable::Decoder::CircularMean);
    const double c = v.decode(m);
    EXPECT_TRUE(std::abs(c) < 1e-9 || std::abs(c - 360) < 1e-9) << c;  // Fig. 3.3 d
    m[0] = 0.7;
    m[11] = 0.3;
    v.setDecoder(DataVariable::Decoder::Maximum);
    EXPECT_EQ(v.decode(m), 15);
    EXPECT_THROW(v.decode({1, 2}), FWError);
}

TEST(DataVariable, PeakMeanAveragesThePeakAndItsNeighboursOnly) {
    DataVariable v;
    v.setRange(0, 100);
    v.setStates(10);  // centres 5, 15, ..., 95
    v.setDecoder(DataVariable::Decoder::PeakMean);
    std::vector<double> m(10, 0.0);
    m[2] = 0.3;  // a mode at 25 and its neighbour at 35
    m[3] = 0.1;
    m[8] = 0.25;  // a second mode far away, which Mean would average in
    m[9] = 0.35;
    EXPECT_NEAR(v.decode(m), (0.25 * 85 + 0.35 * 95) / 0.6, 1e-9);  // the peak is 95: only 85 and 95 count
    m[9] = 0.0;
    m[2] = 0.4;
    EXPECT_NEAR(v.decode(m), (0.4 * 25 + 0.1 * 35) / 0.5, 1e-9);
    v.setDecoder(DataVariable::Decoder::Mean);
    EXPECT_GT(v.decode(m), 40);  // the mean lies between the modes, where neither puts weight
    // A circular variable's neighbours wrap: peak at 15 with weight on 375 = 15 - 30.
    DataVariable a;
    makeAngle(a, 12, DataVariable::Encoding::SingleState);  // centres 15, 45, ..., 345
    a.setDecoder(DataVariable::Decoder::PeakMean);
    std::vector<double> c(12, 0.0);
    c[0] = 0.6;
    c[11] = 0.4;
    EXPECT_NEAR(a.decode(c), 3, 1e-9);  // 15 - 0.4 * 30
    c[0] = 0.2;
    c[11] = 0.8;
    EXPECT_NEAR(a.decode(c), 351, 1e-9);  // 345 + 0.2 * 30
}

TEST(DataVariable, EmptyRangeIsAClearError) {
    DataVariable v;
    try {
        v.setRange(5, 5);
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("is empty"), std::string::npos) << e.what();
    }
}

// The message of the FWError `f` throws ("" if it throws none).
template <class F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "";
}

// Every bad value is refused by its setter at once, with a one-line message
// naming the object and the parameter, and the variable keeps its values.
TEST(DataVariable, SettersRefuseBadValuesAtOnceNamingTheObject) {
    DataVariable v("speed");
    const std::string object = "object " + std::to_string(v.id()) + " (DataVariable)";
    struct Case {
        const char* parameter;
        std::function<void()> set;
    };
    const Case cases[] = {
        {"states", [&] { v.setStates(0); }},
        {"states", [&] { v.setStates(-3); }},
        {"states", [&] { v.setStates(DataVariable::maximumStates + 1); }},
        {"maximum", [&] { v.setRange(1, 1); }},
        {"maximum", [&] { v.setRange(2, 1); }},
        {"minimum", [&] { v.setRange(std::nan(""), 1); }},
        {"maximum", [&] { v.setRange(0, HUGE_VAL); }},
        {"maximum", [&] { v.setRange(-1e308, 1e308); }},  // the width would overflow
        {"decay", [&] { v.setDecay(0); }},
        {"decay", [&] { v.setDecay(-1); }},
        {"decay", [&] { v.setDecay(std::nan("")); }},
        {"timeShift", [&] { v.setTimeShift(-1); }},
        {"timeShift", [&] { v.setTimeShift(DataVariable::maximumTimeShift + 1); }},
    };
    for (const Case& c : cases) {
        const std::string m = errorOf(c.set);
        EXPECT_NE(m.find(object), std::string::npos) << m;
        EXPECT_NE(m.find("parameter '" + std::string(c.parameter) + "'"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    EXPECT_EQ(v.states(), 10);
    EXPECT_EQ(v.minimum(), 0);
    EXPECT_EQ(v.maximum(), 1);
    EXPECT_EQ(v.decay(), 1.0);
    EXPECT_EQ(v.timeShift(), 0);
    // The bounds themselves are fine.
    v.setStates(1);
    v.setStates(DataVariable::maximumStates);
    v.setTimeShift(DataVariable::maximumTimeShift);
    v.setDecay(DataVariable::minimumDecay);
    v.setRange(-1, -0.5);
}

// Whatever the setters allow, width() is a positive finite number, so
// nothing divides by zero (stateOf, encode, decode divide by it).
TEST(DataVariable, WidthIsAlwaysPositive) {
    DataVariable v;
    for (int states : {1, 2, 7, DataVariable::maximumStates})
        for (auto range : {std::pair<double, double>{0, 1}, {-1e-300, 1e-300}, {-1e300, 1e300}, {359.99, 360}}) {
            v.setStates(states);
            v.setRange(range.first, range.second);
            EXPECT_GT(v.width(), 0) << states << " states over [" << range.first << ", " << range.second << "]";
            EXPECT_TRUE(std::isfinite(v.width()));
            EXPECT_GE(v.stateOf(range.first), 0);
            EXPECT_LT(v.stateOf(range.second), states);
        }
    // A refused setting leaves the last good one.
    v.setStates(4);
    v.setRange(0, 8);
    EXPECT_THROW(v.setStates(0), FWError);
    EXPECT_THROW(v.setRange(8, 0), FWError);
    EXPECT_EQ(v.width(), 2);
}

// The properties window writes one parameter through serializeParameters:
// the setter refuses a bad edit with the same message, nothing changes.
TEST(DataVariable, APropertiesEditGoesThroughTheSetter) {
    DataVariable v;
    v.setRange(0, 4);
    QString error;
    EXPECT_FALSE(FWPropertiesModel::applyEdit(&v, "DataVariable", "maximum", -1.0, &error));
    EXPECT_TRUE(error.contains("parameter 'maximum'")) << error.toStdString();
    EXPECT_TRUE(error.contains("is empty")) << error.toStdString();
    EXPECT_EQ(v.maximum(), 4);
    EXPECT_TRUE(FWPropertiesModel::applyEdit(&v, "DataVariable", "maximum", 8.0, &error))
        << error.toStdString();
    EXPECT_EQ(v.maximum(), 8);
    EXPECT_EQ(v.width(), 0.8);
}

// A setup file with a bad value fails to load with one line that names the
// file, the object and the parameter.
TEST(DataVariable, ABadValueInASetupFileIsOneClearLine) {
    FWRoot root;
    auto* model = new RecordedDataModel("model", &root);
    DataVariable* dv = model->addVariable("X", "x", 4, 0, 4);
    const QString xml = QString::fromUtf8(FWSetupFile::toXml(root));
    const std::string id = std::to_string(dv->id());
    auto loadWith = [&](const QString& name, const QString& type, const QString& good, const QString& bad) {
        const QString element = QStringLiteral("<%1 name=\"%2\">%3</%1>").arg(type, name, good);
        EXPECT_TRUE(xml.contains(element)) << element.toStdString();
        QString broken = xml;
        broken.replace(element, QStringLiteral("<%1 name=\"%2\">%3</%1>").arg(type, name, bad));
        return errorOf([&] { FWSetupFile::fromXml(broken.toUtf8(), "bad.xml"); });
    };
    // Refused by the loader's range ...
    std::string m = loadWith("states", "int", "4", "0");
    EXPECT_NE(m.find("bad.xml:"), std::string::npos) << m;
    EXPECT_NE(m.find("object " + id + " (DataVariable)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'states'"), std::string::npos) << m;
    // ... and by the setter, for what depends on two values.
    m = loadWith("maximum", "double", "4", "-1");
    EXPECT_NE(m.find("bad.xml:"), std::string::npos) << m;
    EXPECT_NE(m.find("object " + id + " (DataVariable)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'maximum'"), std::string::npos) << m;
    EXPECT_NE(m.find("is empty"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    m = loadWith("decay", "double", "1", "0");
    EXPECT_NE(m.find("parameter 'decay'"), std::string::npos) << m;
    EXPECT_NE(m.find("value 0 is outside the allowed range [1e-09, 1000000000]"), std::string::npos) << m;
    EXPECT_NE(m.find("object " + id + " (DataVariable)"), std::string::npos) << m;
}

TEST(DataModel, TracesServeTimeShiftedDataPoints) {
    RecordedDataModel model;
    model.setQuantities({"angle", "motor"});
    DataVariable* a = model.addVariable("A", "angle", 12, 0, 360, true);
    DataVariable* a1 = model.addVariable("A+1", "angle", 12, 0, 360, true, 4);
    for (int t = 0; t < 10; ++t) model.appendDataPoint({10.0 * t, 1.0});
    EXPECT_EQ(model.recordedSteps(), 10);
    EXPECT_EQ(model.dataPointCount(), 6);
    model.selectDataPoint(2);
    EXPECT_EQ(a->value(), 20);
    EXPECT_EQ(a1->value(), 60);
    EXPECT_THROW(model.selectDataPoint(6), FWError);
    EXPECT_THROW(model.appendDataPoint({std::nan(""), 1.0}), FWError);
    EXPECT_THROW(model.appendDataPoint({1.0}), FWError);
    EXPECT_EQ(model.recordedSteps(), 10);
    EXPECT_THROW(model.addVariable("bad", "nonsense", 2, 0, 1), FWError);
    EXPECT_THROW(model.addVariable("empty", "motor", 2, 1, 1), FWError);
    EXPECT_THROW(model.setQuantities({"x"}), FWError);  // a trace is recorded
}

TEST(DataModel, ObservedVariableNodeTakesItsEvidenceFromTheLinkedDataVariable) {
    FWRoot root;
    auto* model = new RecordedDataModel("model", &root);
    model->setQuantities({"x"});
    DataVariable* dv = model->addVariable("X", "x", 4, 0, 4);
    auto* g = new FactorGraph("g", &root);
    VariableNode* node = g->addVariable("x", 4);
    node->setObserved(true);
    node->setEvidenceSource(dv);
    model->appendDataPoint({2.5});
    model->selectDataPoint(0);
    EXPECT_EQ(node->evidence(), std::vector<double>({0, 0, 1, 0}));
    node->setStates(3);
    EXPECT_THROW(node->evidence(), FWError);  // 4 encoded states vs 3
    EXPECT_THROW(node->setEvidenceSource(g), FWError);
}

TEST(DataModel, TraceAndLinksRoundTripThroughSetupFiles) {
    FWRoot root;
    auto* model = new RecordedDataModel("model", &root);
    model->setQuantities({"x", "y"});
    DataVariable* dv = model->addVariable("X", "x", 4, 0, 4);
    dv->setEncoding(DataVariable::Encoding::PopulationCode);
    dv->setDecay(0.7);
    auto* g = new FactorGraph("g", &root);
    VariableNode* node = g->addVariable("x", 4);
    node->setEvidenceSource(dv);
    for (int t = 0; t < 5; ++t) model->appendDataPoint({0.5 * t, -1.0 * t});
    auto loaded = FWSetupFile::fromXml(FWSetupFile::toXml(root), "m.xml");
    FWSetupFile::dataFromBytes(*loaded, FWSetupFile::toData(root), "m.data");
    EXPECT_EQ(FWSetupFile::toXml(*loaded), FWSetupFile::toXml(root));
    EXPECT_EQ(FWSetupFile::toData(*loaded), FWSetupFile::toData(root));
    auto* lm = dynamic_cast<RecordedDataModel*>(loaded->findByName("model"));
    ASSERT_NE(lm, nullptr);
    EXPECT_EQ(lm->trace(), model->trace());
    EXPECT_EQ(lm->quantities(), QStringList({"x", "y"}));
    auto* lnode = dynamic_cast<FactorGraph*>(loaded->findByName("g"))->variables()[0];
    EXPECT_EQ(lnode->evidenceSourceObject(), lm->variable("X"));
    EXPECT_EQ(lm->variable("X")->encoding(), DataVariable::Encoding::PopulationCode);
}

TEST(DataModel, NanInALoadedTraceIsRefusedAndTheRecordingKept) {
    FWRoot root;
    auto* model = new RecordedDataModel("model", &root);
    model->appendDataPoint({1.0});
    model->appendDataPoint({2.0});
    QByteArray data = FWSetupFile::toData(root);
    // Overwrite the second recorded value (the last 8 bytes) with a NaN; the
    // checksum would catch it, so rebuild through a copy instead.
    auto copy = FWSetupFile::fromXml(FWSetupFile::toXml(root), "c.xml");
    FWSetupFile::dataFromBytes(*copy, data, "c.data");
    auto* cm = dynamic_cast<RecordedDataModel*>(copy->findByName("model"));
    const_cast<std::vector<double>&>(cm->trace())[1] = std::nan("");
    try {
        FWSetupFile::dataFromBytes(root, FWSetupFile::toData(*copy), "nan.data");
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
    }
    EXPECT_EQ(model->trace(), std::vector<double>({1.0, 2.0}));
}

// A later block that fails undoes the earlier ones, and the error reported
// is that block's, not one from the undo (which used to complain that the
// first model's restored, empty trace did not fit its declared length).
TEST(DataModel, AFailingLaterBlockIsTheErrorReportedAndEveryModelIsRestored) {
    FWRoot root;
    auto* first = new RecordedDataModel("first", &root);
    auto* second = new RecordedDataModel("second", &root);
    for (double v : {1.0, 2.0}) {
        first->appendDataPoint({v});
        second->appendDataPoint({v});
    }
    const QByteArray xml = FWSetupFile::toXml(root), good = FWSetupFile::toData(root);
    const_cast<std::vector<double>&>(second->trace())[1] = std::nan("");
    const QByteArray bad = FWSetupFile::toData(root);

    // Fresh from the XML: both traces are declared (2 steps) but empty.
    auto loaded = FWSetupFile::fromXml(xml, "two.xml");
    try {
        FWSetupFile::dataFromBytes(*loaded, bad, "two.data");
        FAIL() << "a NaN was accepted";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
    }
    for (const char* name : {"first", "second"})
        EXPECT_TRUE(dynamic_cast<RecordedDataModel*>(loaded->findByName(name))->trace().empty()) << name;
    // The declared lengths survived the undo: the right data still loads.
    FWSetupFile::dataFromBytes(*loaded, good, "two.data");
    EXPECT_EQ(dynamic_cast<RecordedDataModel*>(loaded->findByName("first"))->trace(), std::vector<double>({1.0, 2.0}));
}

}  // namespace
