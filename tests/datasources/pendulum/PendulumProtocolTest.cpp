#include "datasources/pendulum/PendulumFrameDecoder.h"
#include "datasources/pendulum/PendulumProtocol.h"
#include "datasources/pendulum/PotentiometerAngleDecoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace PendulumProtocol;

namespace {

TEST(PendulumProtocol, SensorFrameRoundTrip) {
    SensorReading in;
    in.sequence = 201;
    in.potentiometerA = 4095;
    in.potentiometerB = 1234;
    const SensorFrame frame = encodeSensorFrame(in);
    EXPECT_EQ(frame[0], sensorSync);
    SensorReading out;
    ASSERT_TRUE(decodeSensorFrame(frame.data(), out));
    EXPECT_EQ(out.sequence, 201);
    EXPECT_EQ(out.potentiometerA, 4095);
    EXPECT_EQ(out.potentiometerB, 1234);
    for (std::size_t i = 0; i < frame.size(); ++i) {
        SensorFrame corrupted = frame;
        corrupted[i] ^= 0x10;  // any single flipped bit is caught
        EXPECT_FALSE(decodeSensorFrame(corrupted.data(), out)) << "byte " << i;
    }
}

TEST(PendulumProtocol, MotorCommandRoundTripClampsAndRounds) {
    double command = 0;
    ASSERT_TRUE(decodeMotorCommand(encodeMotorCommand(0.25).data(), command));
    EXPECT_DOUBLE_EQ(command, 0.25);
    ASSERT_TRUE(decodeMotorCommand(encodeMotorCommand(-0.12345).data(), command));
    EXPECT_DOUBLE_EQ(command, -0.123);
    ASSERT_TRUE(decodeMotorCommand(encodeMotorCommand(7).data(), command));
    EXPECT_DOUBLE_EQ(command, 1.0);
    ASSERT_TRUE(decodeMotorCommand(encodeMotorCommand(-7).data(), command));
    EXPECT_DOUBLE_EQ(command, -1.0);
    ASSERT_TRUE(decodeMotorCommand(encodeMotorCommand(std::nan("")).data(), command));
    EXPECT_DOUBLE_EQ(command, 0.0);
    MotorCommandFrame bad = encodeMotorCommand(0.5);
    bad[3] ^= 1;
    EXPECT_FALSE(decodeMotorCommand(bad.data(), command));
}

TEST(PendulumFrameDecoder, ResynchronisesAfterGarbageInAnyChunking) {
    std::mt19937 random(7);
    std::vector<std::uint8_t> stream;
    std::vector<SensorReading> sent;
    for (int i = 0; i < 300; ++i) {
        SensorReading r;
        r.sequence = static_cast<std::uint8_t>(i);
        r.potentiometerA = static_cast<std::uint16_t>(random() % 4096);
        r.potentiometerB = static_cast<std::uint16_t>(random() % 4096);
        sent.push_back(r);
        const SensorFrame f = encodeSensorFrame(r);
        stream.insert(stream.end(), f.begin(), f.end());
        if (i % 5 == 0) {
            // Garbage, including sync bytes that start false candidates.
            stream.push_back(sensorSync);
            for (int g = 0; g < 1 + static_cast<int>(random() % 6); ++g)
                stream.push_back(static_cast<std::uint8_t>(random()));
            stream.push_back(sensorSync);
        }
    }
    // A truncated frame at the very start, as after opening mid-stream.
    stream.insert(stream.begin(), {0x12, 0x03, 0x55});

    PendulumFrameDecoder decoder(FrameKind::Sensor);
    std::vector<SensorReading> received;
    std::size_t position = 0;
    while (position < stream.size()) {
        const std::size_t chunk = std::min<std::size_t>(1 + random() % 40, stream.size() - position);
        decoder.feed(&stream[position], chunk);
        position += chunk;
        SensorReading r;
        while (decoder.nextSensorReading(r)) received.push_back(r);
    }
    ASSERT_EQ(received.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        EXPECT_EQ(received[i].sequence, sent[i].sequence);
        EXPECT_EQ(received[i].potentiometerA, sent[i].potentiometerA);
        EXPECT_EQ(received[i].potentiometerB, sent[i].potentiometerB);
    }
    EXPECT_GT(decoder.bytesDiscarded(), 100u);
    double command = 0;
    EXPECT_FALSE(decoder.nextMotorCommand(command));  // the wrong direction never decodes
}

TEST(PendulumFrameDecoder, DecodesMotorCommandsAfterGarbage) {
    PendulumFrameDecoder decoder(FrameKind::MotorCommand);
    const std::vector<std::uint8_t> garbage = {0x5A, 0x00, 0xFF, 0x13, 0x5A};
    decoder.feed(garbage);
    const MotorCommandFrame f = encodeMotorCommand(-0.5);
    decoder.feed(f.data(), f.size());
    double command = 0;
    ASSERT_TRUE(decoder.nextMotorCommand(command));
    EXPECT_DOUBLE_EQ(command, -0.5);
    EXPECT_FALSE(decoder.nextMotorCommand(command));
}

TEST(PotentiometerAngleDecoder, DecodesTheFullCircleAcrossBothDeadZones) {
    PotentiometerAngleDecoder decoder;
    ASSERT_STREQ(PotentiometerAngleDecoder::problemWith(decoder.calibration()), "");
    const double resolution = 340.0 / 4095;
    std::vector<int> used;
    // Two turns forward and one back, in 0.1 degree steps.
    for (double angle = 0; angle < 1080; angle += 0.1) {
        const double blade = angle < 720 ? angle : 1440 - angle;
        const double expected = std::fmod(blade, 360.0);
        const auto r = decoder.readingsFor(expected);
        const double decoded = decoder.decode(r[0], r[1]);
        double error = std::abs(decoded - expected);
        error = std::min(error, 360 - error);
        ASSERT_LE(error, resolution) << "at " << expected;
        if (used.empty() || used.back() != decoder.activePotentiometer()) used.push_back(decoder.activePotentiometer());
    }
    EXPECT_GE(used.size(), 4u);  // it switched back and forth
}

TEST(PotentiometerAngleDecoder, StartsOnTheRightPotentiometerInEitherDeadZone) {
    for (double angle : {350.0, 345.0, 170.0, 175.0}) {
        PotentiometerAngleDecoder decoder;
        const auto r = decoder.readingsFor(angle);
        EXPECT_NEAR(decoder.decode(r[0], r[1]), angle, 0.1) << angle;
    }
    PotentiometerAngleDecoder::Calibration bad;
    bad.offsetBDegrees = 90;
    EXPECT_STRNE(PotentiometerAngleDecoder::problemWith(bad), "");
}

}  // namespace
