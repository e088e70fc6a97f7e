#include "datasources/pendulum/PendulumFrameDecoder.h"

#include <algorithm>

using namespace PendulumProtocol;

PendulumFrameDecoder::PendulumFrameDecoder(FrameKind kind) : kind_(kind) {}

void PendulumFrameDecoder::feed(const std::uint8_t* data, std::size_t size) {
    // Compact before growing so a long-running stream does not accumulate
    // consumed bytes.
    if (start_ > 0 && start_ >= buffer_.size() / 2) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
        start_ = 0;
    }
    buffer_.insert(buffer_.end(), data, data + size);
}

void PendulumFrameDecoder::reset() {
    buffer_.clear();
    start_ = 0;
}

bool PendulumFrameDecoder::isValid(const std::uint8_t* frame) const {
    if (kind_ == FrameKind::Sensor) {
        SensorReading ignored;
        return decodeSensorFrame(frame, ignored);
    }
    double ignored = 0;
    return decodeMotorCommand(frame, ignored);
}

bool PendulumFrameDecoder::nextFrame(std::uint8_t* frame) {
    const std::size_t size = frameSize(kind_);
    const std::uint8_t sync = syncByte(kind_);
    while (buffer_.size() - start_ >= size) {
        if (buffer_[start_] != sync) {
            ++start_;
            ++bytesDiscarded_;
            continue;
        }
        if (isValid(&buffer_[start_])) {
            std::copy_n(&buffer_[start_], size, frame);
            start_ += size;
            ++framesDecoded_;
            return true;
        }
        ++rejectedFrames_;
        ++start_;
        ++bytesDiscarded_;
    }
    return false;
}

bool PendulumFrameDecoder::nextSensorReading(SensorReading& reading) {
    if (kind_ != FrameKind::Sensor) return false;
    SensorFrame frame{};
    return nextFrame(frame.data()) && decodeSensorFrame(frame.data(), reading);
}

bool PendulumFrameDecoder::nextMotorCommand(double& command) {
    if (kind_ != FrameKind::MotorCommand) return false;
    MotorCommandFrame frame{};
    return nextFrame(frame.data()) && decodeMotorCommand(frame.data(), command);
}
