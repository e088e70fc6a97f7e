#pragma once

#include <cstddef>
#include <cstdint>

// Everything about the Katana 300's serial framing that the public
// descriptions leave open and FGControl therefore had to choose. Every such
// choice lives here and nowhere else, so that a check against a real arm
// corrects it in one place; docs/serial-protocol.md ("Katana", Assumptions)
// lists the same items with the reasons. The facts that are known (start
// byte, address, the N and C command sizes) are in KatanaProtocol.h.
namespace KatanaWireAssumptions {

/// @name Checksum: CRC-16/CCITT-FALSE over the payload only
/// (the polynomial and initial value are not public; this is the most common
/// 16-bit CRC of serial devices), sent high byte first.
/// @{
constexpr std::uint16_t crcPolynomial = 0x1021;
constexpr std::uint16_t crcInitialValue = 0xFFFF;
/// @}

/// @name Error replies
/// An error reply starts with this flag instead of the command echo; we
/// assume a 3-byte payload (flag, the command refused, an error code) and
/// the usual CRC.
/// @{
constexpr std::uint8_t errorFlag = 0xC0;
constexpr std::size_t errorPayloadSize = 3;
/// @}

/// @name Start-up handshake: the master firmware version
/// 'B' alone; the reply is 'B', major, minor. Any version is accepted: the
/// handshake only proves that a Katana answers on the line.
/// @{
constexpr std::uint8_t handshakeCommand = 'B';
constexpr std::size_t handshakePayloadSize = 1;
constexpr std::size_t handshakeReplyPayloadSize = 3;
/// @}

/// @name The N request's two parameter bytes
/// "all motors, their positions" (N takes 3 bytes; what the 2nd and 3rd
/// mean is not public).
/// @{
constexpr std::uint8_t readPositionsSelector = 0x03;
constexpr std::uint8_t readPositionsReserved = 0x00;
/// @}

/// @name The C request
/// Payload order 'C', slave id, encoder high, encoder low, flag; the flag
/// value that asks for a position-controlled move; the reply echoes 'C' and
/// the slave id, its third byte (a motor status) is ignored.
/// @{
constexpr std::uint8_t moveFlag = 0x01;
/// @}

/// Motor slave ids: motor m (1..6) answers to slave id m, so joint A1..A4
/// (index 0..3) is slave id index + 1.
constexpr int slaveIdOfJoint(int joint) { return joint + 1; }

/// Encoders are two's-complement 16-bit, high byte first (big-endian), in
/// requests and replies alike.
constexpr bool encodersBigEndian = true;

}  // namespace KatanaWireAssumptions
