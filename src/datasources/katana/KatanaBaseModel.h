#pragma once

#include "datasources/DataModel.h"
#include "datasources/ExplorableSource.h"
#include "datasources/katana/KatanaKinematics.h"

#include <QString>
#include <QStringList>

#include <random>
#include <vector>

// The common part of every Katana data source (§3.7.1, Fig. 3.19): a
// DataModel whose data points hold the four joint angles A1–A4 (radians,
// KNI's convention), the gripper centre X, Y, Z (mm, KNI's frame, computed
// from the angles with KNI's formulas, as the dissertation's software did)
// and the target angles the controller last sent; one row per control call
// (DataModel::stepSeconds, 40 ms by default: one KNI call for all motors).
//
// Moves are linear in joint space towards a set of target angles, all
// joints arriving together (the servo controllers' linear movement). Every
// move passes the collision filter of §3.7.2 first (moveTo): a move whose
// straight path would bring the arm into the table, into its base or into
// itself is shortened to its safe part and the arm stops there —
// lastMoveStopped() says so. Subclasses only carry out what moveTo allows.
class KatanaBaseModel : public DataModel, public ExplorableSource {
public:
    enum Column {
        A1Column = 0, A2Column, A3Column, A4Column, XColumn, YColumn, ZColumn,
        TargetA1Column, TargetA2Column, TargetA3Column, TargetA4Column
    };

    explicit KatanaBaseModel(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    // a1 a2 a3 a4 x y z target_a1 target_a2 target_a3 target_a4
    QStringList quantities() const override;

    /// @name The arm
    /// @{
    // The last observed joint angles (encoder resolution).
    virtual katana::JointAngles jointAngles() const = 0;
    katana::Point tipPosition() const { return katana::tipPosition(jointAngles()); }
    // The target of the current move (the angles themselves when at rest).
    katana::JointAngles targetAngles() const { return target_; }
    // Starts a linear move towards `target` (clamped into the joint ranges),
    // shortened by the collision filter. Returns false when the filter
    // shortened it. Throws FWError for a NaN angle or when the device
    // cannot take the command (naming the device and the reason).
    bool moveTo(const katana::JointAngles& target);
    // Stops where the arm is.
    void stop();
    // Advances one control call (stepSeconds()): the arm moves, the angles
    // are read, and the data point is recorded when recording is on.
    virtual void step() = 0;
    // Whether the arm is still on its way to targetAngles().
    virtual bool isMoving() const = 0;
    // Whether the filter shortened the current (or last) move.
    bool lastMoveStopped() const { return lastMoveStopped_; }
    // Why, in words ("the gripper centre would be 12 mm above the table").
    const QString& lastStopReason() const { return lastStopReason_; }
    // Seconds simulated or spent on the device since the start.
    virtual double elapsedSeconds() const = 0;

    virtual bool lastStepObserved() const { return true; }
    virtual bool isOperational() const { return true; }
    virtual QString status() const;
    // The serial arm must be connected first (see PendulumBaseModel).
    virtual bool needsConnection() const { return false; }
    virtual void connectDevice() {}
    virtual void disconnectDevice() {}
    /// @}

    /// @name The collision filter (§3.7.2), lengths in mm
    /// Setters throw FWError for a negative or non-finite length.
    /// @{
    const katana::CollisionLimits& collisionLimits() const { return limits_; }
    void setTableMargin(double millimetres);
    void setBaseColumnRadius(double millimetres);
    void setSelfClearance(double millimetres);
    bool isSafe(const katana::JointAngles& angles) const { return katana::isSafe(angles, limits_); }
    /// @}

    /// @name Recording
    /// @{
    bool isRecording() const { return recording_; }
    void setRecording(bool on) { recording_ = on; }
    /// @}

    /// @name Standard variables (Fig. 3.20)
    /// @{
    // Creates (or reconfigures) the DataVariables X, Y, Z (ranges: the
    // workspace, ±reach horizontally, from the filter's lowest height to the
    // reach vertically) and A1–A4 (the joint ranges) with `states` states
    // each; the angles use the population code (decay populationDecay()),
    // X, Y, Z the single-state code. Throws FWError for fewer than 2 states.
    std::vector<DataVariable*> createStandardVariables(int states);
    static QStringList standardVariableNames();
    /// @}

    /// @name Reaching movements (training data)
    /// @{
    // Moves the arm from where it is through random target configurations
    // (uniform in the joint ranges, collision-free) with linear moves at a
    // random fraction in [0.3, 1] of the speed limits, recording every
    // control call, until `points` data points are recorded (recording is on
    // meanwhile); a move that takes longer than 10 s or is stopped by the
    // filter is given up for the next target. The same seed gives the same
    // data. Returns the number recorded. A dead device throws FWError naming
    // the step; the points recorded until then are kept.
    int recordReachingMovements(int points, qint64 seed);
    // ExplorableSource: reaching movements; afterwards the variables observe
    // the arm's last recorded pose (where it now is), so that graphs linked
    // to them have evidence.
    QString explorationVerb() const override { return QStringLiteral("recording reaching movements on"); }
    bool explorationUsesSeed() const override { return true; }
    void prepareExploration() override;
    int explorePoints(int points, qint64 seed) override;
    QString explorationStatus() const override { return status(); }
    // A uniformly drawn collision-free configuration (rejection sampling;
    // uniform doubles from the engine's raw bits, so the same seed gives the
    // same poses with every standard library).
    katana::JointAngles randomSafePose(std::mt19937_64& random) const;
    /// @}

    // A row of the trace as angles and tip position.
    katana::JointAngles recordedAngles(int step) const;
    katana::Point recordedTip(int step) const;

    // Checks the recorded trace: every angle finite and within its joint
    // range (a little tolerance for encoder rounding). Throws FWError naming
    // the step and the joint. Trainers call this before using the data.
    void validateTrace() const;

protected:
    // Carries out a filtered target; called by moveTo/stop.
    virtual void sendTargetAngles(const katana::JointAngles& target) = 0;
    // Appends the current observation as a data point when recording is on.
    void recordObservation();

private:
    void setLimit(double& member, const char* parameter, double millimetres);

    katana::CollisionLimits limits_;
    katana::JointAngles target_ = katana::homePose();
    bool lastMoveStopped_ = false;
    QString lastStopReason_;
    bool recording_ = false;
};
