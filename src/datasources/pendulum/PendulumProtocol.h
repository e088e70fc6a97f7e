#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

// The wire protocol between the pendulum's microcontroller and the PC
// (docs/serial-protocol.md). Both directions use fixed-length frames that
// start with a sync byte and end with a CRC-8, so that a reader which lost
// track (garbage on the line, a partial frame at start-up) can resynchronise
// by searching for the next sync byte whose frame checks out.
//
//  sensor frame, microcontroller -> PC, 1000 per second, 7 bytes:
//    0xA5 | sequence | potA lo | potA hi | potB lo | potB hi | crc8(bytes 1..5)
//    readings are 12-bit (0..4095) little-endian; the sequence counts frames
//    modulo 256 so the reader can tell lost frames from a slow line.
//  motor command frame, PC -> microcontroller, 4 bytes:
//    0x5A | command lo | command hi | crc8(bytes 1..2)
//    command is a signed 16-bit value in per mille of the maximum torque
//    (-1000..1000); the microcontroller holds it until the next command.
namespace PendulumProtocol {

constexpr std::uint8_t sensorSync = 0xA5;
constexpr std::size_t sensorFrameSize = 7;
constexpr std::uint8_t commandSync = 0x5A;
constexpr std::size_t commandFrameSize = 4;
constexpr int maximumReading = 4095;  // 12-bit ADC
constexpr int commandScale = 1000;    // per mille of the maximum torque
constexpr int framesPerSecond = 1000;

enum class FrameKind { Sensor, MotorCommand };

struct SensorReading {
    std::uint8_t sequence = 0;
    std::uint16_t potentiometerA = 0;
    std::uint16_t potentiometerB = 0;
};

using SensorFrame = std::array<std::uint8_t, sensorFrameSize>;
using MotorCommandFrame = std::array<std::uint8_t, commandFrameSize>;

// CRC-8 with polynomial 0x07 (CRC-8/ATM), initial value 0: cheap on a
// microcontroller and catches every single-byte and every two-bit error of
// these short frames, which a plain sum would not.
std::uint8_t crc8(const std::uint8_t* data, std::size_t size);

constexpr std::size_t frameSize(FrameKind kind) {
    return kind == FrameKind::Sensor ? sensorFrameSize : commandFrameSize;
}
constexpr std::uint8_t syncByte(FrameKind kind) { return kind == FrameKind::Sensor ? sensorSync : commandSync; }

// Readings above maximumReading are clamped.
SensorFrame encodeSensorFrame(const SensorReading& reading);
// `command` is the normalised motor command; it is clamped to [-1, 1] and
// rounded to the nearest per mille.
MotorCommandFrame encodeMotorCommand(double command);

// Each returns false (and leaves the output alone) for a frame whose sync
// byte, checksum or value range is wrong. `frame` must hold frameSize bytes.
bool decodeSensorFrame(const std::uint8_t* frame, SensorReading& reading);
bool decodeMotorCommand(const std::uint8_t* frame, double& command);

}  // namespace PendulumProtocol
