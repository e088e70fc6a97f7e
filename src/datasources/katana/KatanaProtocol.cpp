#include "datasources/katana/KatanaProtocol.h"

#include "datasources/katana/KatanaWireAssumptions.h"

#include <algorithm>
#include <cstdio>

namespace KatanaProtocol {

namespace wire = KatanaWireAssumptions;

std::uint16_t crc16(const std::uint8_t* data, std::size_t size) {
    std::uint16_t crc = wire::crcInitialValue;
    for (std::size_t i = 0; i < size; ++i) {
        crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
        for (int bit = 0; bit < 8; ++bit)
            crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ wire::crcPolynomial : crc << 1);
    }
    return crc;
}

namespace {
std::string hexByte(std::uint8_t value) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", value);
    return text;
}

void appendWord(Bytes& out, std::uint16_t value) {
    const auto high = static_cast<std::uint8_t>(value >> 8), low = static_cast<std::uint8_t>(value & 0xFF);
    if (wire::encodersBigEndian) {
        out.push_back(high);
        out.push_back(low);
    } else {
        out.push_back(low);
        out.push_back(high);
    }
}

std::int16_t wordAt(const std::uint8_t* in) {
    const int first = in[0], second = in[1];
    const int word = wire::encodersBigEndian ? (first << 8) | second : (second << 8) | first;
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(word));
}

std::int16_t toInt16(int value) {
    return static_cast<std::int16_t>(std::clamp(value, -32768, 32767));
}

// The CRC goes out high byte first: a fact of the framing, independent of
// how the encoders are ordered.
void appendCrc(Bytes& out, const std::uint8_t* data, std::size_t size) {
    const std::uint16_t crc = crc16(data, size);
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
}

bool crcMatches(const std::uint8_t* payload, std::size_t size) {
    const std::uint16_t crc = crc16(payload, size);
    return payload[size] == (crc >> 8) && payload[size + 1] == (crc & 0xFF);
}
}  // namespace

std::string commandName(std::uint8_t command) {
    switch (command) {
    case readPositionsCommand: return "N (read positions)";
    case moveMotorCommand: return "C (move a motor)";
    case wire::handshakeCommand: return "B (version)";
    default: return hexByte(command);
    }
}

std::size_t replyPayloadSize(std::uint8_t command) {
    switch (command) {
    case readPositionsCommand: return readPositionsReplyPayloadSize;
    case moveMotorCommand: return moveMotorReplyPayloadSize;
    case wire::handshakeCommand: return wire::handshakeReplyPayloadSize;
    default: return 0;
    }
}

Bytes encodeRequest(const Bytes& payload) {
    Bytes frame;
    frame.reserve(requestHeaderSize + payload.size() + crcSize);
    frame.push_back(requestStart);
    frame.push_back(address);
    frame.push_back(static_cast<std::uint8_t>(payload.size()));
    for (std::uint8_t byte : payload) frame.push_back(byte);
    appendCrc(frame, payload.data(), payload.size());
    return frame;
}

Bytes handshakeRequest() { return encodeRequest({wire::handshakeCommand}); }

Bytes readPositionsRequest() {
    return encodeRequest({readPositionsCommand, wire::readPositionsSelector, wire::readPositionsReserved});
}

Bytes moveMotorRequest(int slaveId, int encoder) {
    Bytes payload{moveMotorCommand, static_cast<std::uint8_t>(slaveId)};
    appendWord(payload, static_cast<std::uint16_t>(toInt16(encoder)));
    payload.push_back(wire::moveFlag);
    return encodeRequest(payload);
}

Bytes encodeReply(const Bytes& payload) {
    Bytes frame = payload;
    appendCrc(frame, payload.data(), payload.size());
    return frame;
}

Bytes handshakeReply(std::uint8_t major, std::uint8_t minor) {
    return encodeReply({wire::handshakeCommand, major, minor});
}

Bytes readPositionsReply(const std::array<std::int16_t, motorCount>& encoders) {
    Bytes payload{readPositionsCommand};
    for (std::int16_t e : encoders) appendWord(payload, static_cast<std::uint16_t>(e));
    return encodeReply(payload);
}

Bytes moveMotorReply(int slaveId) {
    return encodeReply({moveMotorCommand, static_cast<std::uint8_t>(slaveId), 0});
}

Bytes errorReply(std::uint8_t refusedCommand, std::uint8_t code) {
    return encodeReply({wire::errorFlag, refusedCommand, code});
}

Reply checkReply(std::uint8_t command, const std::uint8_t* data, std::size_t size) {
    Reply reply;
    reply.expectedSize = replyPayloadSize(command) + crcSize;
    if (size == 0) return reply;
    const bool isError = data[0] == wire::errorFlag;
    if (!isError && data[0] != command) {
        reply.status = ReplyStatus::Garbage;
        return reply;
    }
    const std::size_t payloadSize = isError ? wire::errorPayloadSize : replyPayloadSize(command);
    reply.expectedSize = payloadSize + crcSize;
    if (size < reply.expectedSize) return reply;
    if (!crcMatches(data, payloadSize)) {
        reply.status = ReplyStatus::BadChecksum;
        return reply;
    }
    reply.payload.assign(data, data + payloadSize);
    if (isError) {
        reply.status = ReplyStatus::ErrorReply;
        reply.errorCode = data[2];
    } else {
        reply.status = ReplyStatus::Complete;
    }
    return reply;
}

std::string describeProblem(std::uint8_t command, const Reply& reply) {
    switch (reply.status) {
    case ReplyStatus::Complete: return "a valid reply";
    case ReplyStatus::Incomplete: return "an incomplete reply";
    case ReplyStatus::ErrorReply: return "an error reply (code " + hexByte(reply.errorCode) + ")";
    case ReplyStatus::BadChecksum: return "a bad checksum";
    case ReplyStatus::Garbage: return "garbage (no reply starting with '" + std::string(1, char(command)) + "')";
    }
    return "an unknown problem";
}

std::array<std::int16_t, motorCount> decodePositions(const Bytes& payload) {
    std::array<std::int16_t, motorCount> encoders{};
    if (payload.size() < readPositionsReplyPayloadSize) return encoders;
    for (int m = 0; m < motorCount; ++m) encoders[m] = wordAt(&payload[1 + 2 * m]);
    return encoders;
}

void RequestDecoder::feed(const std::uint8_t* data, std::size_t size) { buffer_.insert(buffer_.end(), data, data + size); }

bool RequestDecoder::next(Request& request) {
    std::size_t start = 0;
    while (start < buffer_.size()) {
        const std::uint8_t* p = buffer_.data() + start;
        const std::size_t available = buffer_.size() - start;
        if (p[0] != requestStart) {
            ++start;
            continue;
        }
        if (available < requestHeaderSize) break;  // wait for the header
        const std::size_t n = p[2];
        if (p[1] != address || n == 0 || n > maximumRequestPayloadSize) {
            ++start;
            continue;
        }
        if (available < requestHeaderSize + n + crcSize) break;  // wait for the rest
        if (!crcMatches(p + requestHeaderSize, n)) {
            ++start;
            continue;
        }
        request.payload.assign(p + requestHeaderSize, p + requestHeaderSize + n);
        request.command = request.payload[0];
        bytesDiscarded_ += start;
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start + requestHeaderSize + n + crcSize));
        return true;
    }
    bytesDiscarded_ += start;
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
    return false;
}

bool decodeMoveMotor(const Bytes& payload, int& slaveId, int& encoder) {
    if (payload.size() != moveMotorPayloadSize || payload[0] != moveMotorCommand) return false;
    slaveId = payload[1];
    encoder = wordAt(&payload[2]);
    return true;
}

}  // namespace KatanaProtocol
