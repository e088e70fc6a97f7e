#pragma once

#include "datasources/pendulum/PendulumProtocol.h"

#include <cstddef>
#include <cstdint>
#include <vector>

// Splits a byte stream of one direction of the pendulum protocol into valid
// frames. Bytes arrive in arbitrary chunks (a serial read returns whatever
// the driver holds); the decoder keeps a partial frame until it completes.
// Resynchronisation: a candidate frame starts at a sync byte; when its
// checksum or range check fails, only that one byte is dropped and the
// search resumes at the next sync byte, so a real frame that begins inside a
// rejected candidate is still found.
class PendulumFrameDecoder {
public:
    explicit PendulumFrameDecoder(PendulumProtocol::FrameKind kind);

    void feed(const std::uint8_t* data, std::size_t size);
    void feed(const std::vector<std::uint8_t>& data) { feed(data.data(), data.size()); }

    // Each returns the next valid frame in arrival order, or false when none
    // is complete. Only the one matching the decoder's kind ever succeeds.
    bool nextSensorReading(PendulumProtocol::SensorReading& reading);
    bool nextMotorCommand(double& command);

    // Drops buffered bytes (after a reconnect the old partial frame is void).
    void reset();

    std::uint64_t framesDecoded() const { return framesDecoded_; }
    // Bytes skipped while searching for a frame: garbage, or parts of
    // corrupted frames.
    std::uint64_t bytesDiscarded() const { return bytesDiscarded_; }
    // Candidates that started with a sync byte but did not check out.
    std::uint64_t rejectedFrames() const { return rejectedFrames_; }

private:
    // Moves the next valid frame into `frame` (frameSize bytes).
    bool nextFrame(std::uint8_t* frame);
    bool isValid(const std::uint8_t* frame) const;

    PendulumProtocol::FrameKind kind_;
    std::vector<std::uint8_t> buffer_;
    std::size_t start_ = 0;  // first unexamined byte of buffer_
    std::uint64_t framesDecoded_ = 0;
    std::uint64_t bytesDiscarded_ = 0;
    std::uint64_t rejectedFrames_ = 0;
};
