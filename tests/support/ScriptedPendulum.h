#pragma once

// A pendulum whose device follows a script, for the rules on dead devices
// without real time: step k (counted from 1) is observed unless it is in
// `unobserved`; from step `disconnectAt` on it is not operational. An
// observed step reads a fresh angle (`angleOfStep`); an unobserved one reads
// `frozenMarker`, standing in for the stale value a stalled serial line
// repeats, so that a test sees where it went. Steps take no time.
#include "datasources/pendulum/PendulumBaseModel.h"

#include <algorithm>
#include <cmath>
#include <set>

class ScriptedPendulum : public PendulumBaseModel {
public:
    std::set<int> unobserved;
    int disconnectAt = -1;  // -1 = never
    // An angle that no controller reaches: a frozen reading stands out.
    static constexpr double frozenMarker = 123.456;  // never 7 k mod 360

    explicit ScriptedPendulum(const QString& name = QString(), FWSerializable* parent = nullptr)
        : PendulumBaseModel(name, parent) {}

    QString getType() const override { return QStringLiteral("ScriptedPendulum"); }
    void setMotorCommand(double command) override {
        command_ = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
    }
    double motorCommand() const override { return command_; }
    void step() override {
        if (observed_) recordObservation(currentObservation());
        ++steps_;
        if (disconnectAt >= 0 && steps_ >= disconnectAt) operational_ = false;
        observed_ = operational_ && unobserved.count(steps_) == 0;
        angle_ = observed_ ? angleOfStep(steps_) : frozenMarker;
    }
    Observation currentObservation() const override {
        Observation o;
        o.angleDegrees = angle_;
        o.motorCommand = command_;
        return o;
    }
    bool lastStepObserved() const override { return observed_; }
    bool isOperational() const override { return operational_; }
    QString status() const override {
        if (!operational_) return QStringLiteral("disconnected (scripted)");
        return observed_ ? QStringLiteral("ok") : QStringLiteral("no data (scripted)");
    }

    static double angleOfStep(int step) { return std::fmod(7.0 * step, 360.0); }
    int steps() const { return steps_; }

private:
    double command_ = 0;
    double angle_ = 0;
    int steps_ = 0;
    bool observed_ = false;  // no reading before the first step
    bool operational_ = true;
};
