#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

// The serial framing of the Katana 300 controller box as KNI speaks it
// (57600 baud 8N1; docs/serial-protocol.md, "Katana"), for SerialKatana and
// fgcontrol-katana-emulator. Request and reply alternate strictly: the PC
// sends one request and the arm answers it.
//
//   request: 0x01 | address 24 | n | payload[n] | CRC16 hi | CRC16 lo
//   reply:   payload (a fixed length per command) | CRC16 hi | CRC16 lo
//            an error reply starts with KatanaWireAssumptions::errorFlag
//   the CRC covers the payload only.
//
// Commands used:
//   N  read all motor positions: payload 'N' + 2 parameter bytes; reply 'N'
//      and 6 encoders of 16 bits (13 bytes). A1–A4 are motors 1–4.
//   C  one motor's target: payload 'C', slave id, encoder hi, lo, flag;
//      reply 3 bytes.
//   B  the start-up handshake (an assumption: see KatanaWireAssumptions.h).
// Everything the public facts leave open is in KatanaWireAssumptions.h.
namespace KatanaProtocol {

using Bytes = std::vector<std::uint8_t>;

constexpr int baudRate = 57600;
constexpr std::uint8_t requestStart = 0x01;
constexpr std::uint8_t address = 24;
constexpr std::size_t requestHeaderSize = 3;  // start, address, n
constexpr std::size_t crcSize = 2;
constexpr int motorCount = 6;
constexpr std::uint8_t readPositionsCommand = 'N';
constexpr std::uint8_t moveMotorCommand = 'C';
constexpr std::size_t readPositionsPayloadSize = 3;
constexpr std::size_t readPositionsReplyPayloadSize = 1 + 2 * motorCount;  // 13
constexpr std::size_t moveMotorPayloadSize = 5;
constexpr std::size_t moveMotorReplyPayloadSize = 3;
// The longest payload a request may carry (n is one byte; the commands
// used here carry at most 5).
constexpr std::size_t maximumRequestPayloadSize = 16;

std::uint16_t crc16(const std::uint8_t* data, std::size_t size);
inline std::uint16_t crc16(const Bytes& data) { return crc16(data.data(), data.size()); }

// "N (read positions)", "C (move a motor)", "B (version)" or "0x7A".
std::string commandName(std::uint8_t command);
// The payload size of the reply to `command` (0 for a command not used here).
std::size_t replyPayloadSize(std::uint8_t command);

/// @name Requests (PC -> arm)
/// @{
Bytes encodeRequest(const Bytes& payload);
Bytes handshakeRequest();
Bytes readPositionsRequest();
// `encoder` is clamped into int16.
Bytes moveMotorRequest(int slaveId, int encoder);
/// @}

/// @name Replies (arm -> PC)
/// @{
Bytes encodeReply(const Bytes& payload);
Bytes handshakeReply(std::uint8_t major, std::uint8_t minor);
Bytes readPositionsReply(const std::array<std::int16_t, motorCount>& encoders);
Bytes moveMotorReply(int slaveId);
Bytes errorReply(std::uint8_t refusedCommand, std::uint8_t code);
/// @}

// What a received reply to one request is.
enum class ReplyStatus {
    Complete,     // the whole reply, checksum right: `payload` holds it
    Incomplete,   // fewer bytes than the reply needs: read on
    ErrorReply,   // the arm refused the request: errorCode holds its code
    BadChecksum,  // the CRC does not match the payload
    Garbage,      // the first byte is neither the command echo nor the error flag
};

struct Reply {
    ReplyStatus status = ReplyStatus::Incomplete;
    Bytes payload;
    std::uint8_t errorCode = 0;
    std::size_t expectedSize = 0;  // the bytes this reply needs (payload + CRC)
};

// Checks the bytes received so far after a request with `command`.
// Complete and ErrorReply only when exactly the reply's size is there;
// with more bytes the reply is checked on its first expectedSize bytes.
Reply checkReply(std::uint8_t command, const std::uint8_t* data, std::size_t size);
inline Reply checkReply(std::uint8_t command, const Bytes& data) {
    return checkReply(command, data.data(), data.size());
}
// One line about a reply that is not Complete ("a bad checksum", "an error
// reply (code 0x02)", "garbage (0x7A where 'N' was expected)").
std::string describeProblem(std::uint8_t command, const Reply& reply);

// The 6 encoders of a complete N reply's payload.
std::array<std::int16_t, motorCount> decodePositions(const Bytes& payload);

/// @name The arm's side (the emulator)
/// @{
struct Request {
    std::uint8_t command = 0;
    Bytes payload;  // including the command byte
};

// Splits the PC's byte stream into requests. A candidate starts at the
// start byte followed by the address and a plausible length; when its CRC
// fails, only the start byte is dropped and the search goes on, so garbage
// costs only the requests it touches.
class RequestDecoder {
public:
    void feed(const std::uint8_t* data, std::size_t size);
    bool next(Request& request);
    std::uint64_t bytesDiscarded() const { return bytesDiscarded_; }

private:
    Bytes buffer_;
    std::uint64_t bytesDiscarded_ = 0;
};

// A C payload's slave id and target encoder; false for a malformed one.
bool decodeMoveMotor(const Bytes& payload, int& slaveId, int& encoder);
/// @}

}  // namespace KatanaProtocol
