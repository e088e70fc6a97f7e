#include "datasources/pendulum/PotentiometerAngleDecoder.h"

#include <algorithm>
#include <cmath>

namespace {
double wrapDegrees(double degrees) {
    double w = std::fmod(degrees, 360.0);
    if (w < 0) w += 360.0;
    return w >= 360.0 ? 0.0 : w;
}
}  // namespace

PotentiometerAngleDecoder::PotentiometerAngleDecoder() = default;

PotentiometerAngleDecoder::PotentiometerAngleDecoder(const Calibration& calibration) : calibration_(calibration) {}

const char* PotentiometerAngleDecoder::problemWith(const Calibration& c) {
    if (!(c.electricalRangeDegrees > 180 && c.electricalRangeDegrees <= 360))
        return "the electrical range must lie in (180, 360] degrees, or the two potentiometers cannot cover the "
               "circle";
    if (c.fullScaleReading < 1 || c.fullScaleReading > 4095) return "the full-scale reading must lie in [1, 4095]";
    if (!(c.switchMarginDegrees >= 0) || !(c.hysteresisDegrees >= 0))
        return "the switching margin and the hysteresis must not be negative";
    // When one potentiometer sits at its switching margin, the other must be
    // beyond margin + hysteresis from its own dead zone, or neither is usable.
    const double deadZone = 360.0 - c.electricalRangeDegrees;
    if (2 * c.switchMarginDegrees + c.hysteresisDegrees + deadZone >= 180.0)
        return "switching margin and hysteresis are too large for the electrical range";
    if (!std::isfinite(c.offsetADegrees) || !std::isfinite(c.offsetBDegrees)) return "offsets must be finite";
    const double separation = std::abs(wrapDegrees(c.offsetBDegrees - c.offsetADegrees) - 180.0);
    if (separation > 10.0) return "the potentiometers must be mounted 180 degrees (within 10) apart";
    return "";
}

double PotentiometerAngleDecoder::trackAngle(int reading) const {
    const int r = std::clamp(reading, 0, calibration_.fullScaleReading);
    return calibration_.electricalRangeDegrees * r / calibration_.fullScaleReading;
}

double PotentiometerAngleDecoder::distanceFromDeadZone(double trackDegrees) const {
    return std::min(trackDegrees, calibration_.electricalRangeDegrees - trackDegrees);
}

double PotentiometerAngleDecoder::decode(int readingA, int readingB) {
    const double track[2] = {trackAngle(readingA), trackAngle(readingB)};
    const double distance[2] = {distanceFromDeadZone(track[0]), distanceFromDeadZone(track[1])};
    if (active_ < 0) {
        // No history: a potentiometer in its dead zone reads a rail, which is
        // at distance 0, so the farther one is the one on its track.
        active_ = distance[0] >= distance[1] ? 0 : 1;
    } else {
        const int other = 1 - active_;
        if (distance[active_] < calibration_.switchMarginDegrees &&
            distance[other] > calibration_.switchMarginDegrees + calibration_.hysteresisDegrees)
            active_ = other;
    }
    const double offset = active_ == 0 ? calibration_.offsetADegrees : calibration_.offsetBDegrees;
    return wrapDegrees(offset + track[active_]);
}

std::array<int, 2> PotentiometerAngleDecoder::readingsFor(double angleDegrees) const {
    std::array<int, 2> readings{};
    const double offsets[2] = {calibration_.offsetADegrees, calibration_.offsetBDegrees};
    for (int pot = 0; pot < 2; ++pot) {
        const double track = wrapDegrees(angleDegrees - offsets[pot]);
        if (track > calibration_.electricalRangeDegrees)
            readings[static_cast<std::size_t>(pot)] = calibration_.fullScaleReading;
        else
            readings[static_cast<std::size_t>(pot)] = static_cast<int>(
                std::lround(track / calibration_.electricalRangeDegrees * calibration_.fullScaleReading));
    }
    return readings;
}
