#include <numeric>
#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

void makeAngle(DataVariable& v, int states, DataVariable::Encoding encoding) {
    v.minimum = 0;
    v.maximum = 360;
    v.states = states;
    v.circular = true;
    v.encoding = encoding;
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
    v.circular = false;
    EXPECT_EQ(v.stateOf(-50), 0);  // clamps
    EXPECT_EQ(v.stateOf(999), 11);
}

TEST(DataVariable, PopulationCodeDecaysExponentiallyAroundTheValue) {
    DataVariable v;
    makeAngle(v, 12, DataVariable::Encoding::PopulationCode);
    v.decay = 2;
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
    v.decoder = DataVariable::Decoder::Mean;
    EXPECT_NEAR(v.decode(m), 180, 1e-9);  // the mean is pulled to the middle (Fig. 3.3 b)
    v.decoder = DataVariable::Decoder::CircularMean;
    const double c = v.decode(m);
    EXPECT_TRUE(std::abs(c) < 1e-9 || std::abs(c - 360) < 1e-9) << c;  // Fig. 3.3 d
    m[0] = 0.7;
    m[11] = 0.3;
    v.decoder = DataVariable::Decoder::Maximum;
    EXPECT_EQ(v.decode(m), 15);
    EXPECT_THROW(v.decode({1, 2}), FWError);
}

TEST(DataVariable, EmptyRangeIsAClearError) {
    DataVariable v;
    v.minimum = 5;
    v.maximum = 5;
    try {
        v.encode(1);
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("is empty"), std::string::npos) << e.what();
    }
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
    dv->encoding = DataVariable::Encoding::PopulationCode;
    dv->decay = 0.7;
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
    EXPECT_EQ(lm->variable("X")->encoding, DataVariable::Encoding::PopulationCode);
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
