#include "datasources/pendulum/PendulumProtocol.h"

#include <algorithm>
#include <cmath>

namespace PendulumProtocol {

std::uint8_t crc8(const std::uint8_t* data, std::size_t size) {
    std::uint8_t crc = 0;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit)
            crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x07 : crc << 1);
    }
    return crc;
}

namespace {
void putLittleEndian(std::uint8_t* out, std::uint16_t value) {
    out[0] = static_cast<std::uint8_t>(value & 0xFF);
    out[1] = static_cast<std::uint8_t>(value >> 8);
}
std::uint16_t getLittleEndian(const std::uint8_t* in) {
    return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}
}  // namespace

SensorFrame encodeSensorFrame(const SensorReading& reading) {
    SensorFrame frame{};
    frame[0] = sensorSync;
    frame[1] = reading.sequence;
    putLittleEndian(&frame[2], std::min<std::uint16_t>(reading.potentiometerA, maximumReading));
    putLittleEndian(&frame[4], std::min<std::uint16_t>(reading.potentiometerB, maximumReading));
    frame[6] = crc8(&frame[1], 5);
    return frame;
}

MotorCommandFrame encodeMotorCommand(double command) {
    if (!std::isfinite(command)) command = 0;  // never send a torque nobody asked for
    const double clamped = std::clamp(command, -1.0, 1.0);
    const auto perMille = static_cast<std::int16_t>(std::lround(clamped * commandScale));
    MotorCommandFrame frame{};
    frame[0] = commandSync;
    putLittleEndian(&frame[1], static_cast<std::uint16_t>(perMille));
    frame[3] = crc8(&frame[1], 2);
    return frame;
}

bool decodeSensorFrame(const std::uint8_t* frame, SensorReading& reading) {
    if (frame[0] != sensorSync || crc8(&frame[1], 5) != frame[6]) return false;
    const std::uint16_t a = getLittleEndian(&frame[2]);
    const std::uint16_t b = getLittleEndian(&frame[4]);
    // The range check also rejects most false frames that a sync byte inside
    // garbage would start: a 12-bit reading has its top four bits clear.
    if (a > maximumReading || b > maximumReading) return false;
    reading.sequence = frame[1];
    reading.potentiometerA = a;
    reading.potentiometerB = b;
    return true;
}

bool decodeMotorCommand(const std::uint8_t* frame, double& command) {
    if (frame[0] != commandSync || crc8(&frame[1], 2) != frame[3]) return false;
    const auto perMille = static_cast<std::int16_t>(getLittleEndian(&frame[1]));
    if (perMille < -commandScale || perMille > commandScale) return false;
    command = static_cast<double>(perMille) / commandScale;
    return true;
}

}  // namespace PendulumProtocol
