#pragma once

#include <array>

// Turns the readings of the pendulum's two potentiometers into a blade angle
// over the full circle (§3.2.1).
//
// A continuous-rotation potentiometer has a dead zone: over
// `electricalRangeDegrees` of the shaft its wiper is on the track and the
// reading grows linearly from 0 to `fullScaleReading`; over the remaining
// 360 - electricalRangeDegrees the wiper is off the track and the reading is
// meaningless (it rests at a rail). The two potentiometers are mounted
// `offsetB - offsetA` = 180 degrees apart, so one of them is always far from
// its dead zone. The decoder uses the active one until it comes within
// `switchMarginDegrees` of its dead zone and the other one is more than
// switchMarginDegrees + hysteresisDegrees from its own; the hysteresis keeps
// noise near the switching point from flipping between the two (each has
// its own small calibration error, which would show as a jitter).
class PotentiometerAngleDecoder {
public:
    struct Calibration {
        double offsetADegrees = 0;    // blade angle at which potentiometer A reads 0
        double offsetBDegrees = 180;  // the same for B
        double electricalRangeDegrees = 340;
        int fullScaleReading = 4095;  // the reading at the end of the track
        double switchMarginDegrees = 40;
        double hysteresisDegrees = 10;
    };

    PotentiometerAngleDecoder();
    explicit PotentiometerAngleDecoder(const Calibration& calibration);

    const Calibration& calibration() const { return calibration_; }
    // Checks the calibration; returns an empty string when it is usable, or
    // what is wrong with it (the switching rule needs both margins to fit
    // inside half the track).
    static const char* problemWith(const Calibration& calibration);

    // The blade angle in [0, 360) for one pair of readings.
    double decode(int readingA, int readingB);
    // Which potentiometer the last decode used: 0 = A, 1 = B, -1 none yet.
    int activePotentiometer() const { return active_; }
    void reset() { active_ = -1; }

    // The forward model: the readings a blade angle produces; a
    // potentiometer in its dead zone reads full scale (its wiper rests
    // against the upper rail). Used by the emulator and the tests.
    std::array<int, 2> readingsFor(double angleDegrees) const;

private:
    double trackAngle(int reading) const;  // degrees along the track
    double distanceFromDeadZone(double trackDegrees) const;

    Calibration calibration_;
    int active_ = -1;
};
