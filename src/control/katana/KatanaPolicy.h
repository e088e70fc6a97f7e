#pragma once

#include "datasources/katana/KatanaKinematics.h"

// What steers the arm towards a Cartesian target: a set of target angles
// for the next linear move, given where the arm is (§3.7.3 step 4–5). The
// factor-graph controller and the numeric IK baseline both are one.
class KatanaPolicy {
public:
    virtual ~KatanaPolicy() = default;
    // The angles to move towards next. Throws FWError when it cannot decide
    // at all (a broken link, a graph without the variables).
    virtual katana::JointAngles decide(const katana::Point& target, const katana::JointAngles& current) = 0;
    // A short name for results ("factor graph", "KDL").
    virtual const char* policyName() const = 0;
};
