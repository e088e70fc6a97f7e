#include "datasources/katana/SimulatedKatana.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <cmath>

REGISTER_SERIALIZABLE(SimulatedKatana, KatanaBaseModel)

SimulatedKatana::SimulatedKatana(const QString& name, FWSerializable* parent) : KatanaBaseModel(name, parent) {
    observe();
}

void SimulatedKatana::serializeParameters(FWParameterSynchronizationInterface& archive) {
    KatanaBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SimulatedKatana")) == ARCHIVE_OK) {
        double fraction = speedFraction_;
        bool resolution = simulateEncoderResolution_;
        archive.synchronize(QStringLiteral("speedFraction"), fraction, FWParameterOptions::range(1e-6, 1));
        archive.synchronize(QStringLiteral("simulateEncoderResolution"), resolution);
        // The pose, so that a saved simulation continues where it was.
        katana::JointAngles pose = true_;
        for (int j = 0; j < katana::jointCount; ++j) {
            const katana::JointSpec& s = katana::joints()[j];
            archive.synchronize(QStringLiteral("angle%1").arg(j + 1), pose[j],
                                FWParameterOptions::range(s.minimum, s.maximum));
        }
        archive.closeSection();
        if (archive.isLoading()) {
            setSpeedFraction(fraction);
            setSimulateEncoderResolution(resolution);
            // A parameter edit in the editor loads every value again: only
            // a pose that really changed stops the arm and moves it there.
            if (katana::largestChange(pose, true_) > 1e-12) setPose(pose);
        }
    }
}

void SimulatedKatana::setSpeedFraction(double fraction) {
    FWParameterCheck::inRange(*this, "speedFraction", "the speed fraction", fraction, 1e-6, 1);
    FWParameterCheck::assign(*this, speedFraction_, fraction);
}

void SimulatedKatana::setSimulateEncoderResolution(bool on) {
    FWParameterCheck::assign(*this, simulateEncoderResolution_, on);
    observe();
}

void SimulatedKatana::setPose(const katana::JointAngles& angles) {
    for (int j = 0; j < katana::jointCount; ++j)
        if (!std::isfinite(angles[j]))
            throw FWError("angle " + std::string(katana::joints()[j].name) + " is not a number", errorLocation());
    true_ = katana::clampToRanges(angles);
    moveTarget_ = true_;
    observe();
    stop();
}

void SimulatedKatana::sendTargetAngles(const katana::JointAngles& target) {
    // A target the base model sends from the observed (rounded) angles:
    // when the arm is at rest there, it stays where it truly is.
    moveTarget_ = katana::largestChange(target, observed_) == 0 ? true_ : target;
}

bool SimulatedKatana::isMoving() const { return katana::largestChange(true_, moveTarget_) > 1e-9; }

void SimulatedKatana::advance(double seconds) {
    if (!(seconds > 0)) return;
    // Every joint on the straight line to the target, arriving together:
    // the remaining time shrinks by `seconds`, the direction stays.
    const double remaining = katana::linearMoveSeconds(true_, moveTarget_, speedFraction_);
    if (remaining <= seconds)
        true_ = moveTarget_;
    else
        true_ = katana::interpolate(true_, moveTarget_, seconds / remaining);
    clock_ += seconds;
}

void SimulatedKatana::step() {
    advance(stepSeconds());
    observe();
    recordObservation();
}

void SimulatedKatana::observe() {
    for (int j = 0; j < katana::jointCount; ++j)
        observed_[j] = simulateEncoderResolution_ ? katana::quantised(j, true_[j]) : true_[j];
}
