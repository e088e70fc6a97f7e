#pragma once

#include <array>
#include <string>

// The geometry of the Katana 6M180 (Katana 300) as far as the four joints of
// §3.7 (Fig. 3.19) move the gripper centre, in the conventions of the
// manufacturer's library KNI (docs/models.md, "The Katana arm"):
//  - joint angles in radians, KNI's convention (each joint's range starts at
//    its calibration angle: A1 from 0.116 rad, A2 down from 2.169 rad, ...);
//  - millimetres in KNI's frame: the origin on the shoulder (J2) axis, z up,
//    x / y horizontal, the base plate 201.5 mm below the origin;
//  - the tool centre point (TCP) is the gripper centre, 302.8 mm from J4.
// Only A1–A4 move the TCP (A5 turns the gripper about its own axis), which
// is why the task has four degrees of freedom.
//
// Everything here is a pure function of the angles: the simulated arm, the
// serial arm, the collision filter, the controller and the baseline all use
// the same formulas, so a trial can be checked with KNI's alone.
namespace katana {

constexpr int jointCount = 4;
using JointAngles = std::array<double, jointCount>;

struct Point {
    double x = 0, y = 0, z = 0;
};

double distance(const Point& a, const Point& b);

/// @name Segment lengths (mm)
/// @{
constexpr double upperArmLength = 190.0;     // J2 to J3
constexpr double forearmLength = 139.0;      // J3 to J4
constexpr double wristToTcpLength = 302.8;   // J4 to the gripper centre
constexpr double basePlateDepth = 201.5;     // the base plate (the table) below the J2 axis
// The farthest the TCP can be from the J2 axis: all segments in line.
constexpr double reach = upperArmLength + forearmLength + wristToTcpLength;
/// @}

// One joint's calibration (the cfg's [MOT[i]] [INIT] values) and range.
struct JointSpec {
    const char* name;            // "A1" ...
    double minimum, maximum;     // the joint range in KNI angles (rad)
    double angleOffset;          // the KNI angle at encoderOffset
    int encodersPerCycle;
    int encoderOffset;
    int rotationDirection;       // +1 or -1
    double maximumSpeed;         // rad/s (180 encoders per 10 ms; A3 at half its nominal speed)
};

const std::array<JointSpec, jointCount>& joints();

// Clamps every angle into its joint's range.
JointAngles clampToRanges(const JointAngles& angles);
bool withinRanges(const JointAngles& angles, double tolerance = 0);
// The middle of every joint range: the arm's resting pose in the simulation.
JointAngles homePose();

/// @name Encoders (the wire protocol talks in encoder counts)
/// enc = encoderOffset + (angleOffset − θ) · encodersPerCycle · dir / 2π
/// (KNI's conversion θ = angleOffset − (enc − encoderOffset) · 2π / (epc · dir)).
/// @{
int encoderOf(int joint, double angle);
double angleOfEncoder(int joint, int encoder);
// The angle as an encoder reads it: rounded to a whole count.
double quantised(int joint, double angle);
/// @}

// The points the collision filter watches, in KNI's frame (mm).
struct ArmPoints {
    Point shoulder;  // J2 (the origin)
    Point elbow;     // J3
    Point wrist;     // J4
    Point tcp;       // the gripper centre
};

// KNI's direct kinematics (Kinematics6M180::directKinematics) for A1–A4:
// with a2 = θ2 − π/2, a23 = a2 + θ3 − π, a234 = a23 + π − θ4,
//   r = L1 sin a2 + L2 sin a23 + L34 sin a234,  x = r cos θ1,  y = r sin θ1,
//   z = L1 cos a2 + L2 cos a23 + L34 cos a234.
ArmPoints armPoints(const JointAngles& angles);
Point tipPosition(const JointAngles& angles);

// The collision filter of §3.7.2: a configuration is safe when J3, J4 and
// the TCP stay `tableMargin` above the table, the TCP and J4 stay outside
// the base column (a vertical cylinder of radius baseColumnRadius from the
// table up to the J2 axis), and the gripper segment J4–TCP stays
// `selfClearance` away from the upper arm J2–J3 (the arm folding into
// itself). Lengths in mm; docs/models.md gives the reasons for the defaults.
struct CollisionLimits {
    double tableMargin = 30;
    double baseColumnRadius = 90;
    double selfClearance = 60;
};

// Empty when safe; otherwise what collides ("the gripper centre is 12 mm
// above the table").
std::string collisionOf(const JointAngles& angles, const CollisionLimits& limits);
inline bool isSafe(const JointAngles& angles, const CollisionLimits& limits) {
    return collisionOf(angles, limits).empty();
}
// How far (mm) the arm is inside the deepest region the filter forbids;
// 0 when it is safe.
double collisionDepth(const JointAngles& angles, const CollisionLimits& limits);

// Empty when `target` can be the gripper centre of some configuration as far
// as distance goes (within `reach` of the shoulder, above the table plus the
// filter's margin, finite); otherwise why not, naming the point.
std::string workspaceProblem(const Point& target, const CollisionLimits& limits);

// The fraction t in [0, 1] of the straight joint-space path from `from` to
// `to` up to which every configuration is safe, checked every
// `stepRadians` of the largest joint change (the path is what the arm's
// linear move follows). 1 = the whole path is safe. From a configuration
// that is already unsafe, the path is allowed while it leads out: up to the
// first sample that is no less deep inside the forbidden region than the
// one before it.
double safeFractionOfPath(const JointAngles& from, const JointAngles& to, const CollisionLimits& limits,
                          double stepRadians = 0.005);

// from + t (to − from).
JointAngles interpolate(const JointAngles& from, const JointAngles& to, double t);
// The largest |to_i − from_i|.
double largestChange(const JointAngles& from, const JointAngles& to);
// The seconds a linear move from `from` to `to` takes when every joint
// arrives together and none exceeds its maximum speed times speedFraction.
double linearMoveSeconds(const JointAngles& from, const JointAngles& to, double speedFraction = 1);

}  // namespace katana
