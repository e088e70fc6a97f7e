#include "datasources/DataVariable.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>

namespace {

template <class Model>
Model* reloaded(FWRoot& root, std::unique_ptr<FWRoot>& holder) {
    const QByteArray xml = FWSetupFile::toXml(root);
    const QByteArray data = FWSetupFile::toData(root);
    holder = FWSetupFile::fromXml(xml, "pendulum.xml");
    FWSetupFile::dataFromBytes(*holder, data, "pendulum.data");
    EXPECT_EQ(FWSetupFile::toXml(*holder), xml);
    EXPECT_EQ(FWSetupFile::toData(*holder), data);
    return dynamic_cast<Model*>(holder->findByName("pendulum"));
}

TEST(PendulumRoundTrip, SimulatedPendulumWithParametersAndTrace) {
    FWRoot root;
    auto* p = new SimulatedPendulum("pendulum", &root);
    p->setGravity(15.7);
    p->setMotorTorque(0.2);
    p->setViscousFriction(0.01);
    p->setCoulombFriction(0.001);
    p->setInertia(0.004);
    p->setUpdatesPerStep(20);
    p->setSimulateLatency(true);
    p->setSimulateAngleResolution(true);
    p->setSimulateReadoutJitter(true);
    p->setNoiseSeed(99);
    p->setExplorationSeed(7);
    p->setExplorationMotorBins(21);
    p->setTimeStepsUsedForTraining(100);
    p->setFutureShiftSeconds(0.25);
    p->setMaximumSpeed(500);
    p->createStandardVariables(36, 11, 21);
    ASSERT_EQ(p->explore(150), 150);
    p->setRecording(true);

    std::unique_ptr<FWRoot> holder;
    auto* q = reloaded<SimulatedPendulum>(root, holder);
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->trace(), p->trace());
    EXPECT_EQ(q->gravity(), 15.7);
    EXPECT_EQ(q->updatesPerStep(), 20);
    EXPECT_TRUE(q->simulateLatency());
    EXPECT_EQ(q->noiseSeed(), 99);
    EXPECT_EQ(q->explorationSeed(), 7);
    EXPECT_EQ(q->explorationMotorBins(), 21);
    EXPECT_EQ(q->futureShiftSeconds(), 0.25);
    EXPECT_EQ(q->maximumSpeed(), 500);
    EXPECT_TRUE(q->isRecording());
    EXPECT_EQ(q->angleDegrees(), p->angleDegrees());  // the state continues
    EXPECT_EQ(q->speedDegreesPerSecond(), p->speedDegreesPerSecond());
    EXPECT_EQ(q->motorCommand(), p->motorCommand());
    ASSERT_NE(q->variable("A+1"), nullptr);
    EXPECT_EQ(q->variable("A+1")->timeShift(), 5);
}

TEST(PendulumRoundTrip, SerialPendulumWithParametersAndTrace) {
    FWRoot root;
    auto* p = new SerialPendulum("pendulum", &root);
    p->setDevicePath("/dev/ttyUSB3");
    p->setBaudRate(230400);
    PotentiometerAngleDecoder::Calibration calibration;
    calibration.offsetADegrees = 3.5;
    calibration.offsetBDegrees = 183.5;
    calibration.electricalRangeDegrees = 345;
    calibration.fullScaleReading = 4000;
    calibration.switchMarginDegrees = 35;
    calibration.hysteresisDegrees = 5;
    p->setCalibration(calibration);
    p->setSpeedFilterSeconds(0.03);
    p->setStallTimeoutMilliseconds(150);
    p->createStandardVariables(12, 9, 13);
    for (int i = 0; i < 40; ++i) p->appendDataPoint({3.0 * i, 12.5, i % 2 ? 0.5 : -1.0});

    std::unique_ptr<FWRoot> holder;
    auto* q = reloaded<SerialPendulum>(root, holder);
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->trace(), p->trace());
    EXPECT_EQ(q->devicePath(), "/dev/ttyUSB3");
    EXPECT_EQ(q->baudRate(), 230400);
    EXPECT_EQ(q->calibration().offsetBDegrees, 183.5);
    EXPECT_EQ(q->calibration().fullScaleReading, 4000);
    EXPECT_EQ(q->calibration().hysteresisDegrees, 5);
    EXPECT_EQ(q->speedFilterSeconds(), 0.03);
    EXPECT_EQ(q->stallTimeoutMilliseconds(), 150);
    EXPECT_FALSE(q->isOpen());  // loading never opens a device
    EXPECT_EQ(q->variables().size(), 4u);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(PendulumRoundTrip, SerialSettersRefuseBadValuesAtOnceNamingTheObject) {
    SerialPendulum p("serial");
    const std::string object = "object " + std::to_string(p.id()) + " (SerialPendulum)";
    PotentiometerAngleDecoder::Calibration tooWide;
    tooWide.switchMarginDegrees = 90;  // inside its range, but the two margins overlap
    PotentiometerAngleDecoder::Calibration offRange;
    offRange.electricalRangeDegrees = 100;
    const std::pair<const char*, std::function<void()>> cases[] = {
        {"devicePath", [&] { p.setDevicePath(QString()); }},
        {"baudRate", [&] { p.setBaudRate(12345); }},
        {"baudRate", [&] { p.setBaudRate(0); }},
        {"calibration", [&] { p.setCalibration(tooWide); }},
        {"electricalRangeDegrees", [&] { p.setCalibration(offRange); }},
        {"speedFilterSeconds", [&] { p.setSpeedFilterSeconds(-0.01); }},
        {"stallTimeoutMilliseconds", [&] { p.setStallTimeoutMilliseconds(0); }},
    };
    for (const auto& [parameter, set] : cases) {
        const std::string m = errorOf(set);
        EXPECT_NE(m.find(object), std::string::npos) << m;
        EXPECT_NE(m.find("parameter '" + std::string(parameter) + "'"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    const SerialPendulum untouched;
    EXPECT_EQ(p.devicePath(), untouched.devicePath());
    EXPECT_EQ(p.baudRate(), untouched.baudRate());
    EXPECT_EQ(p.calibration().switchMarginDegrees, untouched.calibration().switchMarginDegrees);
    EXPECT_EQ(p.stallTimeoutMilliseconds(), untouched.stallTimeoutMilliseconds());
}

// A setup file with a value a setter refuses does not load: one line with
// the file, the object and the parameter.
TEST(PendulumRoundTrip, ABadValueInASetupFileIsOneClearLine) {
    FWRoot root;
    auto* serial = new SerialPendulum("serial", &root);
    auto* sim = new SimulatedPendulum("sim", &root);
    const QString xml = QString::fromUtf8(FWSetupFile::toXml(root));
    auto loadWith = [&](const QString& from, const QString& to) {
        EXPECT_TRUE(xml.contains(from)) << from.toStdString();
        QString broken = xml;
        broken.replace(from, to);
        return errorOf([&] { FWSetupFile::fromXml(broken.toUtf8(), "bad.xml"); });
    };
    std::string m = loadWith(QStringLiteral("<int name=\"baudRate\">115200</int>"),
                             QStringLiteral("<int name=\"baudRate\">12345</int>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("object " + std::to_string(serial->id()) + " (SerialPendulum)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'baudRate'"), std::string::npos) << m;
    EXPECT_NE(m.find("unsupported baud rate 12345"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;

    m = loadWith(QStringLiteral("<double name=\"latencyMinimumSeconds\">0.02</double>"),
                 QStringLiteral("<double name=\"latencyMinimumSeconds\">0.5</double>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("object " + std::to_string(sim->id()) + " (SimulatedPendulum)"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'latencyMaximumSeconds'"), std::string::npos) << m;

    m = loadWith(QStringLiteral("<int name=\"explorationMotorBins\">13</int>"),
                 QStringLiteral("<int name=\"explorationMotorBins\">1</int>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    EXPECT_NE(m.find("parameter 'explorationMotorBins'"), std::string::npos) << m;
}

}  // namespace
