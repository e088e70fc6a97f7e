#pragma once

#include "control/katana/KatanaPolicy.h"

#include <memory>

// The numeric inverse-kinematics baseline: Orocos KDL's Levenberg–Marquardt
// position solver (ChainIkSolverPos_LMA, weights 1,1,1,0,0,0: position
// only, the gripper's orientation free) on a KDL chain with KNI's geometry,
// started from the current angles; the solution is clamped into the joint
// ranges. The same linear move and collision filter follow it as follow the
// factor graph (KatanaEvaluation).
class KdlBaseline : public KatanaPolicy {
public:
    KdlBaseline();
    ~KdlBaseline() override;

    katana::JointAngles decide(const katana::Point& target, const katana::JointAngles& current) override;
    const char* policyName() const override { return "KDL"; }

    // The tip position KDL's own forward kinematics gives (a check that the
    // chain is KNI's arm).
    katana::Point forwardKinematics(const katana::JointAngles& angles) const;
    // Whether the last solve converged (KDL's return code).
    bool lastSolveConverged() const { return lastConverged_; }

private:
    struct Chain;
    std::unique_ptr<Chain> chain_;
    bool lastConverged_ = false;
};
