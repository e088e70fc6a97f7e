// fgcontrol-pendulum-emulator itself: its command line, what it puts on the
// pseudo-terminal (read raw here, without SerialPendulum), its faults and how
// it ends. The serial pendulum's own tests against it are in
// tests/datasources/pendulum and tests/control.
#include "datasources/pendulum/PendulumFrameDecoder.h"
#include "datasources/pendulum/PendulumProtocol.h"
#include "datasources/pendulum/PotentiometerAngleDecoder.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "emulator/PendulumEmulator.h"
#include "support/EmulatorLine.h"
#include "support/EmulatorProcess.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string emulatorProgram = FGC_PENDULUM_EMULATOR;

double circularDistance(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360 - d);
}

std::vector<PendulumProtocol::SensorReading> sensorFrames(const std::vector<std::uint8_t>& bytes) {
    PendulumFrameDecoder decoder(PendulumProtocol::FrameKind::Sensor);
    decoder.feed(bytes);
    std::vector<PendulumProtocol::SensorReading> frames;
    PendulumProtocol::SensorReading reading;
    while (decoder.nextSensorReading(reading)) frames.push_back(reading);
    return frames;
}

// parseArguments over a command line given as words (the program first).
bool parse(std::vector<std::string> words, PendulumEmulator::Options& options, std::string& message, bool& help) {
    return parseEmulatorArguments<PendulumEmulator>(std::move(words), options, message, help);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PendulumEmulator, EveryOptionReachesItsField) {
    PendulumEmulator::Options o;
    std::string message;
    bool help = true;
    ASSERT_TRUE(parse({"emulator", "--link", "/tmp/ttyX", "--garbage-every", "3", "--garbage-after-ms", "100",
                       "--stall-after-ms", "400", "--stall-ms", "1200", "--exit-after-ms", "900", "--initial-angle",
                       "-12.5", "--seed", "11"},
                      o, message, help))
        << message;
    EXPECT_FALSE(help);
    EXPECT_EQ(o.linkPath, "/tmp/ttyX");
    EXPECT_EQ(o.garbageEvery, 3);
    EXPECT_EQ(o.garbageOnlyAfterMilliseconds, 100);
    EXPECT_EQ(o.stallAfterMilliseconds, 400);
    EXPECT_EQ(o.stallMilliseconds, 1200);
    EXPECT_EQ(o.exitAfterMilliseconds, 900);
    EXPECT_EQ(o.initialAngleDegrees, -12.5);
    EXPECT_EQ(o.seed, 11u);

    // Nothing given: the defaults (no faults, run until a signal).
    PendulumEmulator::Options defaults;
    ASSERT_TRUE(parse({"emulator"}, defaults, message, help));
    EXPECT_TRUE(defaults.linkPath.empty());
    EXPECT_EQ(defaults.garbageEvery, 0);
    EXPECT_EQ(defaults.garbageOnlyAfterMilliseconds, -1);
    EXPECT_EQ(defaults.stallAfterMilliseconds, -1);
    EXPECT_EQ(defaults.exitAfterMilliseconds, -1);
}

TEST(PendulumEmulator, BadArgumentsAreRefusedWithTheReason) {
    PendulumEmulator::Options o;
    std::string message;
    bool help = false;
    EXPECT_FALSE(parse({"emulator", "--bogus", "1"}, o, message, help));
    EXPECT_TRUE(contains(message, "unknown option --bogus")) << message;
    EXPECT_TRUE(contains(message, "usage:")) << message;
    EXPECT_FALSE(help);

    EXPECT_FALSE(parse({"emulator", "--seed"}, o, message, help));
    EXPECT_TRUE(contains(message, "--seed needs a value")) << message;

    for (const char* bad : {"abc", "-5", "12ms", ""}) {
        EXPECT_FALSE(parse({"emulator", "--stall-ms", bad}, o, message, help)) << bad;
        EXPECT_TRUE(contains(message, "is not a valid number")) << message;
    }
    EXPECT_FALSE(parse({"emulator", "--initial-angle", "north"}, o, message, help));
    EXPECT_TRUE(contains(message, "--initial-angle")) << message;

    EXPECT_FALSE(parse({"emulator", "--help"}, o, message, help));
    EXPECT_TRUE(help);
    EXPECT_EQ(message, PendulumEmulator::usage());
}

TEST(PendulumEmulator, SendsAFrameEveryMillisecondWithTheSimulatedAngle) {
    EmulatorProcess emulator(emulatorProgram, {"--initial-angle", "0"});
    ASSERT_FALSE(emulator.device().empty()) << "the emulator printed no device path";
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const std::vector<PendulumProtocol::SensorReading> frames = sensorFrames(line.readFor(500));
    // 500 at full speed; a busy machine delays the emulator, never floods.
    ASSERT_GE(frames.size(), 100u);
    EXPECT_LE(frames.size(), 700u);
    std::size_t gaps = 0;
    PotentiometerAngleDecoder angles;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (i > 0 && static_cast<std::uint8_t>(frames[i - 1].sequence + 1) != frames[i].sequence) ++gaps;
        // At rest at the bottom: the readings decode to 0 degrees.
        EXPECT_LT(circularDistance(angles.decode(frames[i].potentiometerA, frames[i].potentiometerB), 0), 0.5) << i;
    }
    // The sequence counts frames; a reader that keeps up sees (almost) no gaps.
    EXPECT_LE(gaps, frames.size() / 10);
}

TEST(PendulumEmulator, AppliesTheMotorCommandsItReceives) {
    EmulatorProcess emulator(emulatorProgram, {});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const PendulumProtocol::MotorCommandFrame half = PendulumProtocol::encodeMotorCommand(0.5);
    ASSERT_TRUE(line.write(half.data(), half.size()));
    // Half torque holds the blade near asin(0.075 / 0.098) = 50 degrees.
    const std::vector<PendulumProtocol::SensorReading> frames = sensorFrames(line.readFor(1500));
    ASSERT_FALSE(frames.empty());
    PotentiometerAngleDecoder angles;
    double angle = 0;
    for (const PendulumProtocol::SensorReading& r : frames) angle = angles.decode(r.potentiometerA, r.potentiometerB);
    EXPECT_GT(angle, 25.0);
    EXPECT_LT(angle, 75.0);
}

TEST(PendulumEmulator, AGarbledLineCarriesBytesButNoFrame) {
    EmulatorProcess emulator(emulatorProgram, {"--garbage-after-ms", "0", "--seed", "5"});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const std::vector<std::uint8_t> bytes = line.readFor(300);
    EXPECT_GT(bytes.size(), 200u);
    // A false frame in random bytes is rare (docs/serial-protocol.md).
    EXPECT_LE(sensorFrames(bytes).size(), 1u);
}

TEST(PendulumEmulator, ExitAfterEndsTheDeviceByItself) {
    EmulatorProcess emulator(emulatorProgram, {"--exit-after-ms", "300"});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    EXPECT_FALSE(sensorFrames(line.readFor(10000)).empty());
    EXPECT_TRUE(line.hungUp());
    ASSERT_TRUE(emulator.waitForExit(5000));
    EXPECT_TRUE(emulator.exitedNormally());
    EXPECT_EQ(emulator.exitCode(), 0);
}

TEST(PendulumEmulator, EndsCleanlyOnSigtermAndRemovesItsLink) {
    QTemporaryDir dir;
    const QString link = dir.filePath("ttyPendulum");
    EmulatorProcess emulator(emulatorProgram, {"--link", link.toStdString()});
    ASSERT_FALSE(emulator.device().empty());
    EXPECT_EQ(QFileInfo(link).symLinkTarget(), QString::fromStdString(emulator.device()));
    SerialPendulum pendulum;
    pendulum.setDevicePath(link);
    pendulum.open();
    ASSERT_TRUE(pendulum.waitForObservation(2000)) << pendulum.status().toStdString();
    ASSERT_TRUE(emulator.end());
    EXPECT_TRUE(emulator.exitedNormally());
    EXPECT_EQ(emulator.exitCode(), 0);
    EXPECT_FALSE(QFileInfo::exists(link));
    pendulum.step();
    EXPECT_FALSE(pendulum.isOpen());
    EXPECT_TRUE(pendulum.status().startsWith("disconnected")) << pendulum.status().toStdString();
}

}  // namespace
