// fgcontrol-katana-emulator itself: its command line, what it answers on the
// pseudo-terminal (read raw here, without SerialKatana), its faults and how
// it ends. SerialKatana's own tests against it are in
// tests/datasources/katana (test_katana_serial).
#include "datasources/katana/KatanaKinematics.h"
#include "datasources/katana/KatanaProtocol.h"
#include "datasources/katana/KatanaWireAssumptions.h"
#include "emulator/KatanaEmulator.h"
#include "support/EmulatorLine.h"
#include "support/EmulatorProcess.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace {

const std::string emulatorProgram = FGC_KATANA_EMULATOR;
using KatanaProtocol::Bytes;
using KatanaProtocol::ReplyStatus;

bool parse(std::vector<std::string> words, KatanaEmulator::Options& options, std::string& message, bool& help) {
    return parseEmulatorArguments<KatanaEmulator>(std::move(words), options, message, help);
}

// One request and what comes back for it (up to the reply's size or 2 s).
KatanaProtocol::Reply ask(RawLine& line, const Bytes& request, std::uint8_t command, std::size_t expected) {
    EXPECT_TRUE(line.write(request.data(), request.size()));
    return KatanaProtocol::checkReply(command, line.readFor(2000, expected));
}

std::array<std::int16_t, KatanaProtocol::motorCount> positions(RawLine& line) {
    const KatanaProtocol::Reply reply =
        ask(line, KatanaProtocol::readPositionsRequest(), KatanaProtocol::readPositionsCommand, 15);
    EXPECT_EQ(reply.status, ReplyStatus::Complete);
    return KatanaProtocol::decodePositions(reply.payload);
}

TEST(KatanaEmulator, EveryOptionReachesItsField) {
    KatanaEmulator::Options o;
    std::string message;
    bool help = true;
    ASSERT_TRUE(parse({"emulator", "--link", "/tmp/ttyK", "--reply-delay-ms", "5", "--garbage-every", "3",
                       "--bad-crc-every", "4", "--short-reply-every", "5", "--error-every", "6",
                       "--faults-from-request", "7", "--garbage-after-ms", "100", "--stall-after-ms", "400",
                       "--stall-ms", "1200", "--exit-after-ms", "900", "--seed", "11"},
                      o, message, help))
        << message;
    EXPECT_FALSE(help);
    EXPECT_EQ(o.linkPath, "/tmp/ttyK");
    EXPECT_EQ(o.replyDelayMilliseconds, 5);
    EXPECT_EQ(o.garbageEvery, 3);
    EXPECT_EQ(o.badChecksumEvery, 4);
    EXPECT_EQ(o.shortReplyEvery, 5);
    EXPECT_EQ(o.errorReplyEvery, 6);
    EXPECT_EQ(o.faultsFromRequest, 7);
    EXPECT_EQ(o.garbageOnlyAfterMilliseconds, 100);
    EXPECT_EQ(o.stallAfterMilliseconds, 400);
    EXPECT_EQ(o.stallMilliseconds, 1200);
    EXPECT_EQ(o.exitAfterMilliseconds, 900);
    EXPECT_EQ(o.seed, 11u);

    KatanaEmulator::Options defaults;
    ASSERT_TRUE(parse({"emulator"}, defaults, message, help));
    EXPECT_EQ(defaults.replyDelayMilliseconds, 40);  // as a real call
    EXPECT_EQ(defaults.faultsFromRequest, 1);
    EXPECT_EQ(defaults.badChecksumEvery, 0);
    EXPECT_EQ(defaults.exitAfterMilliseconds, -1);
}

TEST(KatanaEmulator, BadArgumentsAreRefusedWithTheReason) {
    KatanaEmulator::Options o;
    std::string message;
    bool help = false;
    EXPECT_FALSE(parse({"emulator", "--bogus", "1"}, o, message, help));
    EXPECT_NE(message.find("unknown option --bogus"), std::string::npos) << message;
    EXPECT_FALSE(parse({"emulator", "--faults-from-request", "0"}, o, message, help));
    EXPECT_NE(message.find("--faults-from-request: '0' is not a valid number"), std::string::npos) << message;
    EXPECT_FALSE(parse({"emulator", "--bad-crc-every"}, o, message, help));
    EXPECT_NE(message.find("needs a value"), std::string::npos) << message;
    EXPECT_FALSE(parse({"emulator", "--help"}, o, message, help));
    EXPECT_TRUE(help);
    EXPECT_EQ(message, KatanaEmulator::usage());
}

TEST(KatanaEmulator, AnswersTheHandshakeAndReportsTheHomePose) {
    EmulatorProcess emulator(emulatorProgram, {"--reply-delay-ms", "1"});
    ASSERT_FALSE(emulator.device().empty()) << "the emulator printed no device path";
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const KatanaProtocol::Reply version =
        ask(line, KatanaProtocol::handshakeRequest(), KatanaWireAssumptions::handshakeCommand, 5);
    ASSERT_EQ(version.status, ReplyStatus::Complete);
    EXPECT_EQ(version.payload[1], KatanaEmulator::firmwareMajor);
    const auto encoders = positions(line);
    for (int j = 0; j < katana::jointCount; ++j)
        EXPECT_EQ(encoders[KatanaWireAssumptions::slaveIdOfJoint(j) - 1], katana::encoderOf(j, katana::homePose()[j]))
            << j;
}

TEST(KatanaEmulator, AMoveCommandDrivesTheSimulatedArmToTheTarget) {
    EmulatorProcess emulator(emulatorProgram, {"--reply-delay-ms", "1"});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const int target = katana::encoderOf(0, katana::homePose()[0] + 0.3);
    const KatanaProtocol::Reply taken =
        ask(line, KatanaProtocol::moveMotorRequest(1, target), KatanaProtocol::moveMotorCommand, 5);
    ASSERT_EQ(taken.status, ReplyStatus::Complete);
    EXPECT_EQ(taken.payload[1], 1);
    // Motor 6 is not simulated: it reports the target it was given.
    ASSERT_EQ(ask(line, KatanaProtocol::moveMotorRequest(6, -1234), KatanaProtocol::moveMotorCommand, 5).status,
              ReplyStatus::Complete);
    // 0.3 rad at A1's speed limit take about 0.14 s of real time.
    bool arrived = false;
    for (int i = 0; i < 300 && !arrived; ++i) arrived = positions(line)[0] == target;
    EXPECT_TRUE(arrived);
    const auto encoders = positions(line);
    EXPECT_EQ(encoders[1], katana::encoderOf(1, katana::homePose()[1]));  // A2 stayed
    EXPECT_EQ(encoders[5], -1234);
}

TEST(KatanaEmulator, AnUnknownCommandGetsAnErrorReply) {
    EmulatorProcess emulator(emulatorProgram, {"--reply-delay-ms", "1"});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const KatanaProtocol::Reply reply = ask(line, KatanaProtocol::encodeRequest({'Z'}), 'Z', 5);
    ASSERT_EQ(reply.status, ReplyStatus::ErrorReply);
    EXPECT_EQ(reply.errorCode, KatanaEmulator::unknownCommandErrorCode);
}

TEST(KatanaEmulator, CountedFaultsSpareTheHandshake) {
    EmulatorProcess emulator(emulatorProgram, {"--reply-delay-ms", "1", "--bad-crc-every", "2"});
    ASSERT_FALSE(emulator.device().empty());
    RawLine line(emulator.device());
    ASSERT_TRUE(line.isOpen());
    const auto handshake = [&] {
        return ask(line, KatanaProtocol::handshakeRequest(), KatanaWireAssumptions::handshakeCommand, 5).status;
    };
    const auto readPositions = [&] {
        return ask(line, KatanaProtocol::readPositionsRequest(), KatanaProtocol::readPositionsCommand, 15).status;
    };
    EXPECT_EQ(handshake(), ReplyStatus::Complete);
    EXPECT_EQ(readPositions(), ReplyStatus::Complete);
    EXPECT_EQ(handshake(), ReplyStatus::Complete);
    EXPECT_EQ(readPositions(), ReplyStatus::BadChecksum);  // the 2nd counted reply
    EXPECT_EQ(readPositions(), ReplyStatus::Complete);
}

TEST(KatanaEmulator, ExitAfterHangsUpAndSigtermRemovesTheLink) {
    QTemporaryDir dir;
    const QString link = dir.filePath("ttyKatana");
    {
        EmulatorProcess emulator(emulatorProgram, {"--exit-after-ms", "300", "--link", link.toStdString()});
        ASSERT_FALSE(emulator.device().empty());
        EXPECT_EQ(QFileInfo(link).symLinkTarget(), QString::fromStdString(emulator.device()));
        RawLine line(emulator.device());
        ASSERT_TRUE(line.isOpen());
        line.readFor(10000);
        EXPECT_TRUE(line.hungUp());
        ASSERT_TRUE(emulator.waitForExit(5000));
        EXPECT_EQ(emulator.exitCode(), 0);
        EXPECT_FALSE(QFileInfo::exists(link));
    }
    EmulatorProcess emulator(emulatorProgram, {"--link", link.toStdString()});
    ASSERT_FALSE(emulator.device().empty());
    EXPECT_TRUE(QFileInfo::exists(link));
    ASSERT_TRUE(emulator.end());
    EXPECT_EQ(emulator.exitCode(), 0);
    EXPECT_FALSE(QFileInfo::exists(link));
}

}  // namespace
