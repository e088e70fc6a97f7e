// The Katana's serial framing (KatanaProtocol, docs/serial-protocol.md
// "Katana"): requests and replies byte for byte, the CRC, and every way a
// reply can be wrong.
#include "datasources/katana/KatanaKinematics.h"
#include "datasources/katana/KatanaProtocol.h"
#include "datasources/katana/KatanaWireAssumptions.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

namespace {

using KatanaProtocol::Bytes;
using KatanaProtocol::ReplyStatus;

TEST(KatanaProtocol, Crc16IsCcittFalse) {
    // The check value of CRC-16/CCITT-FALSE: "123456789" -> 0x29B1.
    const std::string check = "123456789";
    EXPECT_EQ(KatanaProtocol::crc16(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x29B1);
    EXPECT_EQ(KatanaProtocol::crc16(nullptr, 0), 0xFFFF);
}

TEST(KatanaProtocol, ARequestIsStartAddressLengthPayloadAndCrcOfThePayload) {
    const Bytes frame = KatanaProtocol::readPositionsRequest();
    ASSERT_EQ(frame.size(), 3u + 3u + 2u);
    EXPECT_EQ(frame[0], 0x01);
    EXPECT_EQ(frame[1], 24);
    EXPECT_EQ(frame[2], 3);
    EXPECT_EQ(frame[3], 'N');
    EXPECT_EQ(frame[4], KatanaWireAssumptions::readPositionsSelector);
    EXPECT_EQ(frame[5], KatanaWireAssumptions::readPositionsReserved);
    const std::uint16_t crc = KatanaProtocol::crc16(&frame[3], 3);
    EXPECT_EQ(frame[6], crc >> 8);
    EXPECT_EQ(frame[7], crc & 0xFF);
}

TEST(KatanaProtocol, AMoveRequestCarriesTheSlaveIdAndTheSignedEncoderHighByteFirst) {
    const Bytes frame = KatanaProtocol::moveMotorRequest(3, -31000);  // -31000 = 0x86E8
    ASSERT_EQ(frame.size(), 3u + 5u + 2u);
    EXPECT_EQ(frame[2], 5);
    EXPECT_EQ(frame[3], 'C');
    EXPECT_EQ(frame[4], 3);
    EXPECT_EQ(frame[5], 0x86);
    EXPECT_EQ(frame[6], 0xE8);
    EXPECT_EQ(frame[7], KatanaWireAssumptions::moveFlag);

    // What the arm's side decodes is what was sent.
    KatanaProtocol::RequestDecoder decoder;
    decoder.feed(frame.data(), frame.size());
    KatanaProtocol::Request request;
    ASSERT_TRUE(decoder.next(request));
    EXPECT_EQ(request.command, 'C');
    int slave = 0, encoder = 0;
    ASSERT_TRUE(KatanaProtocol::decodeMoveMotor(request.payload, slave, encoder));
    EXPECT_EQ(slave, 3);
    EXPECT_EQ(encoder, -31000);
    // Beyond int16 the encoder is clamped, never wrapped to the other end.
    decoder.feed(KatanaProtocol::moveMotorRequest(1, 40000).data(), 10);
    ASSERT_TRUE(decoder.next(request));
    ASSERT_TRUE(KatanaProtocol::decodeMoveMotor(request.payload, slave, encoder));
    EXPECT_EQ(encoder, 32767);
}

TEST(KatanaProtocol, PositionsRoundTripThroughTheReply) {
    const std::array<std::int16_t, 6> encoders{31000, -31000, -12345, 0, 32767, -32768};
    const Bytes reply = KatanaProtocol::readPositionsReply(encoders);
    ASSERT_EQ(reply.size(), 13u + 2u);
    EXPECT_EQ(reply[0], 'N');
    const KatanaProtocol::Reply checked = KatanaProtocol::checkReply('N', reply);
    ASSERT_EQ(checked.status, ReplyStatus::Complete);
    EXPECT_EQ(KatanaProtocol::decodePositions(checked.payload), encoders);
    // Each joint's encoder converts back to its angle (encoder resolution).
    for (int j = 0; j < katana::jointCount; ++j) {
        const double angle = katana::homePose()[j];
        const int encoder = katana::encoderOf(j, angle);
        EXPECT_GE(encoder, -32768);
        EXPECT_LE(encoder, 32767);
        EXPECT_NEAR(katana::angleOfEncoder(j, encoder), angle, 1e-3);
    }
}

TEST(KatanaProtocol, AReplyIsIncompleteUntilItsLastByte) {
    const Bytes reply = KatanaProtocol::readPositionsReply({1, 2, 3, 4, 5, 6});
    for (std::size_t size = 0; size < reply.size(); ++size) {
        const KatanaProtocol::Reply checked = KatanaProtocol::checkReply('N', reply.data(), size);
        EXPECT_EQ(checked.status, ReplyStatus::Incomplete) << size;
        EXPECT_EQ(checked.expectedSize, 15u);
    }
    EXPECT_EQ(KatanaProtocol::checkReply('N', reply).status, ReplyStatus::Complete);
    // A C reply is shorter: 3 bytes and the CRC.
    const Bytes moved = KatanaProtocol::moveMotorReply(2);
    EXPECT_EQ(moved.size(), 5u);
    EXPECT_EQ(KatanaProtocol::checkReply('C', moved).status, ReplyStatus::Complete);
    EXPECT_EQ(KatanaProtocol::checkReply('C', moved.data(), 4).status, ReplyStatus::Incomplete);
}

TEST(KatanaProtocol, EveryCorruptedByteFailsTheChecksum) {
    const Bytes reply = KatanaProtocol::readPositionsReply({100, -200, 300, -400, 500, -600});
    for (std::size_t i = 1; i < reply.size(); ++i) {
        for (std::uint8_t flip : {0x01, 0x80, 0xFF}) {
            Bytes bad = reply;
            bad[i] ^= flip;
            EXPECT_EQ(KatanaProtocol::checkReply('N', bad).status, ReplyStatus::BadChecksum) << i << " " << int(flip);
        }
    }
}

TEST(KatanaProtocol, AReplyStartingWithAnotherByteIsGarbage) {
    Bytes reply = KatanaProtocol::moveMotorReply(1);
    const KatanaProtocol::Reply wrongEcho = KatanaProtocol::checkReply('N', reply);
    EXPECT_EQ(wrongEcho.status, ReplyStatus::Garbage);
    const std::string message = KatanaProtocol::describeProblem('N', wrongEcho);
    EXPECT_NE(message.find("garbage"), std::string::npos) << message;
    EXPECT_NE(message.find("'N'"), std::string::npos) << message;
    EXPECT_EQ(KatanaProtocol::checkReply('N', Bytes{0x7A}).status, ReplyStatus::Garbage);
}

TEST(KatanaProtocol, AnErrorReplyCarriesTheRefusedCommandAndItsCode) {
    const Bytes reply = KatanaProtocol::errorReply('C', 0x02);
    EXPECT_EQ(reply[0], KatanaWireAssumptions::errorFlag);
    EXPECT_EQ(reply.size(), KatanaWireAssumptions::errorPayloadSize + 2);
    const KatanaProtocol::Reply checked = KatanaProtocol::checkReply('C', reply);
    ASSERT_EQ(checked.status, ReplyStatus::ErrorReply);
    EXPECT_EQ(checked.errorCode, 0x02);
    EXPECT_EQ(checked.payload[1], 'C');
    EXPECT_NE(KatanaProtocol::describeProblem('C', checked).find("code 0x02"), std::string::npos);
    // An error reply has its own (shorter) length, also after an N request.
    EXPECT_EQ(KatanaProtocol::checkReply('N', reply).status, ReplyStatus::ErrorReply);
    EXPECT_EQ(KatanaProtocol::checkReply('N', reply.data(), reply.size() - 1).status, ReplyStatus::Incomplete);
    Bytes bad = reply;
    bad[2] ^= 0x10;
    EXPECT_EQ(KatanaProtocol::checkReply('N', bad).status, ReplyStatus::BadChecksum);
}

TEST(KatanaProtocol, ALongerReplyIsCheckedOnItsOwnLength) {
    Bytes reply = KatanaProtocol::moveMotorReply(4);
    reply.push_back(0x55);  // a surplus byte: the reply itself stands
    const KatanaProtocol::Reply checked = KatanaProtocol::checkReply('C', reply);
    EXPECT_EQ(checked.status, ReplyStatus::Complete);
    EXPECT_EQ(checked.payload.size(), 3u);
}

TEST(KatanaProtocol, TheRequestDecoderSkipsGarbageAndWaitsForPartialRequests) {
    KatanaProtocol::RequestDecoder decoder;
    const Bytes n = KatanaProtocol::readPositionsRequest();
    const Bytes b = KatanaProtocol::handshakeRequest();
    Bytes stream{0x00, 0x01, 0x7F, 0x01, 24};  // a false start and a broken header
    stream.insert(stream.end(), n.begin(), n.end());
    Bytes corrupted = b;
    corrupted.back() ^= 0x01;  // a bad CRC: dropped
    stream.insert(stream.end(), corrupted.begin(), corrupted.end());
    stream.insert(stream.end(), b.begin(), b.end());
    KatanaProtocol::Request request;
    decoder.feed(stream.data(), stream.size() - 2);
    ASSERT_TRUE(decoder.next(request));
    EXPECT_EQ(request.command, 'N');
    EXPECT_EQ(request.payload.size(), 3u);
    EXPECT_FALSE(decoder.next(request));  // the last request is not complete yet
    decoder.feed(stream.data() + stream.size() - 2, 2);
    ASSERT_TRUE(decoder.next(request));
    EXPECT_EQ(request.command, KatanaWireAssumptions::handshakeCommand);
    EXPECT_FALSE(decoder.next(request));
    EXPECT_GE(decoder.bytesDiscarded(), 5u + corrupted.size());
}

TEST(KatanaProtocol, CommandsAreNamedInMessages) {
    EXPECT_EQ(KatanaProtocol::commandName('N'), "N (read positions)");
    EXPECT_EQ(KatanaProtocol::commandName('C'), "C (move a motor)");
    EXPECT_EQ(KatanaProtocol::commandName(0x7A), "0x7A");
    EXPECT_EQ(KatanaProtocol::replyPayloadSize('N'), 13u);
    EXPECT_EQ(KatanaProtocol::replyPayloadSize('C'), 3u);
}

TEST(KatanaProtocol, RandomBytesAreNeitherRepliesNorRequests) {
    std::mt19937_64 random(3);
    KatanaProtocol::RequestDecoder decoder;
    int replies = 0, requests = 0;
    for (int round = 0; round < 20000; ++round) {
        Bytes bytes(1 + random() % 20);
        for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
        if (KatanaProtocol::checkReply('N', bytes).status == ReplyStatus::Complete) ++replies;
        decoder.feed(bytes.data(), bytes.size());
        KatanaProtocol::Request request;
        while (decoder.next(request)) ++requests;
    }
    // A false reply needs the echo (1/256) and the CRC (1/65536): none in
    // 20000 tries; a false request needs start, address and CRC.
    EXPECT_EQ(replies, 0);
    EXPECT_EQ(requests, 0);
    EXPECT_GT(decoder.bytesDiscarded(), 100000u);
}

}  // namespace
