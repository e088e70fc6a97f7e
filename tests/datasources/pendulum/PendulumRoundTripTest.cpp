#include "datasources/DataVariable.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <gtest/gtest.h>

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
    p->gravity = 15.7;
    p->motorTorque = 0.2;
    p->viscousFriction = 0.01;
    p->coulombFriction = 0.001;
    p->inertia = 0.004;
    p->updatesPerStep = 20;
    p->simulateLatency = true;
    p->simulateAngleResolution = true;
    p->simulateReadoutJitter = true;
    p->setNoiseSeed(99);
    p->setExplorationSeed(7);
    p->explorationMotorBins = 21;
    p->timeStepsUsedForTraining = 100;
    p->setFutureShiftSeconds(0.25);
    p->setMaximumSpeed(500);
    p->createStandardVariables(36, 11, 21);
    ASSERT_EQ(p->explore(150), 150);
    p->setRecording(true);

    std::unique_ptr<FWRoot> holder;
    auto* q = reloaded<SimulatedPendulum>(root, holder);
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->trace(), p->trace());
    EXPECT_EQ(q->gravity, 15.7);
    EXPECT_EQ(q->updatesPerStep, 20);
    EXPECT_TRUE(q->simulateLatency);
    EXPECT_EQ(q->noiseSeed(), 99);
    EXPECT_EQ(q->explorationSeed(), 7);
    EXPECT_EQ(q->explorationMotorBins, 21);
    EXPECT_EQ(q->futureShiftSeconds(), 0.25);
    EXPECT_EQ(q->maximumSpeed(), 500);
    EXPECT_TRUE(q->isRecording());
    EXPECT_EQ(q->angleDegrees(), p->angleDegrees());  // the state continues
    EXPECT_EQ(q->speedDegreesPerSecond(), p->speedDegreesPerSecond());
    EXPECT_EQ(q->motorCommand(), p->motorCommand());
    ASSERT_NE(q->variable("A+1"), nullptr);
    EXPECT_EQ(q->variable("A+1")->timeShift, 5);
}

TEST(PendulumRoundTrip, SerialPendulumWithParametersAndTrace) {
    FWRoot root;
    auto* p = new SerialPendulum("pendulum", &root);
    p->devicePath = "/dev/ttyUSB3";
    p->baudRate = 230400;
    p->calibration.offsetADegrees = 3.5;
    p->calibration.offsetBDegrees = 183.5;
    p->calibration.electricalRangeDegrees = 345;
    p->calibration.fullScaleReading = 4000;
    p->calibration.switchMarginDegrees = 35;
    p->calibration.hysteresisDegrees = 5;
    p->speedFilterSeconds = 0.03;
    p->stallTimeoutMilliseconds = 150;
    p->createStandardVariables(12, 9, 13);
    for (int i = 0; i < 40; ++i) p->appendDataPoint({3.0 * i, 12.5, i % 2 ? 0.5 : -1.0});

    std::unique_ptr<FWRoot> holder;
    auto* q = reloaded<SerialPendulum>(root, holder);
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->trace(), p->trace());
    EXPECT_EQ(q->devicePath, "/dev/ttyUSB3");
    EXPECT_EQ(q->baudRate, 230400);
    EXPECT_EQ(q->calibration.offsetBDegrees, 183.5);
    EXPECT_EQ(q->calibration.fullScaleReading, 4000);
    EXPECT_EQ(q->calibration.hysteresisDegrees, 5);
    EXPECT_EQ(q->speedFilterSeconds, 0.03);
    EXPECT_EQ(q->stallTimeoutMilliseconds, 150);
    EXPECT_FALSE(q->isOpen());  // loading never opens a device
    EXPECT_EQ(q->variables().size(), 4u);
}

}  // namespace
