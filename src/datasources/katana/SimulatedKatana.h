#pragma once

#include "datasources/katana/KatanaBaseModel.h"

// The simulated Katana 6M180, the default arm (docs/models.md): KNI's
// kinematics, the cfg's joint ranges, linear moves towards the target
// angles with every joint arriving together and none faster than its speed
// limit times speedFraction, angles read through the encoders (rounded to a
// whole count), and one control call per data step (40 ms, as one KNI call
// takes). The collision filter is KatanaBaseModel's.
class SimulatedKatana : public KatanaBaseModel {
public:
    explicit SimulatedKatana(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("SimulatedKatana"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Parameters (setters throw FWError naming the parameter)
    /// @{
    // The fraction of the joints' speed limits a move uses, in (0, 1].
    double speedFraction() const { return speedFraction_; }
    void setSpeedFraction(double fraction);
    // Whether observed angles are rounded to whole encoder counts.
    bool simulateEncoderResolution() const { return simulateEncoderResolution_; }
    void setSimulateEncoderResolution(bool on);
    /// @}

    /// @name KatanaBaseModel
    /// @{
    katana::JointAngles jointAngles() const override { return observed_; }
    void step() override;
    bool isMoving() const override;
    double elapsedSeconds() const override { return clock_; }
    /// @}

    // The true angles (not rounded).
    const katana::JointAngles& trueAngles() const { return true_; }
    // Puts the arm at `angles` (clamped into the ranges) at rest, at once.
    // Throws FWError for a NaN angle.
    void setPose(const katana::JointAngles& angles);
    // Moves for `seconds` without observing or recording: the emulator
    // drives the simulation in short slices with it.
    void advance(double seconds);

protected:
    void sendTargetAngles(const katana::JointAngles& target) override;

private:
    void observe();

    double speedFraction_ = 1;
    bool simulateEncoderResolution_ = true;
    katana::JointAngles true_ = katana::homePose();
    katana::JointAngles observed_ = katana::homePose();
    katana::JointAngles moveTarget_ = katana::homePose();
    double clock_ = 0;
};
