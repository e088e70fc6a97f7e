#include "datasources/katana/KatanaKinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace katana {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double twoPi = 2 * pi;

// 180 encoder counts per 10 ms (KNI's speed unit) in rad/s for a joint
// with `encodersPerCycle`.
constexpr double speedLimit(int encodersPerCycle) { return 18000.0 * twoPi / encodersPerCycle; }

// The cfg ranges (the URDF limits, KNI angles = URDF + π except for A2) and
// calibration of the 6M180. A3 runs at half its nominal speed (measured on
// the real arm), which makes it as slow as A2.
const std::array<JointSpec, jointCount> sixM180 = {{
    {"A1", 0.116064, 6.032690, 0.116064, 51200, 31000, +1, speedLimit(51200)},
    {"A2", -0.135228, 2.168572, 2.168572, 94976, -31000, +1, speedLimit(94976)},
    {"A3", 0.919789, 5.195816, 0.919789, 47488, -31000, -1, speedLimit(47488) / 2},
    {"A4", 1.108284, 5.017726, 1.108284, 51200, 31000, +1, speedLimit(51200)},
}};

// A step of `along` (radial, in the arm's vertical plane at azimuth theta1)
// and `up` (z) from p.
Point add(const Point& p, double theta1, double along, double up) {
    return {p.x + along * std::cos(theta1), p.y + along * std::sin(theta1), p.z + up};
}

struct Vec {
    double x, y, z;
};
Vec minus(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The shortest distance between the segments p0–p1 and q0–q1 (the closest
// points' parameters clamped to the segments).
double segmentDistance(const Point& p0, const Point& p1, const Point& q0, const Point& q1) {
    const Vec d1 = minus(p1, p0), d2 = minus(q1, q0), r = minus(p0, q0);
    const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-12 && e <= 1e-12) {
        s = t = 0;
    } else if (a <= 1e-12) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = dot(d1, r);
        if (e <= 1e-12) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = dot(d1, d2), denominator = a * e - b * b;
            s = denominator > 1e-12 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    const Point cp{p0.x + d1.x * s, p0.y + d1.y * s, p0.z + d1.z * s};
    const Point cq{q0.x + d2.x * t, q0.y + d2.y * t, q0.z + d2.z * t};
    return distance(cp, cq);
}

std::string millimetres(double value) {
    std::ostringstream s;
    s.precision(3);
    s << std::fixed << value;
    std::string text = s.str();
    // "12.000" reads better as "12"
    while (!text.empty() && text.back() == '0') text.pop_back();
    if (!text.empty() && text.back() == '.') text.pop_back();
    return text + " mm";
}
}  // namespace

double distance(const Point& a, const Point& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

const std::array<JointSpec, jointCount>& joints() { return sixM180; }

JointAngles clampToRanges(const JointAngles& angles) {
    JointAngles clamped = angles;
    for (int j = 0; j < jointCount; ++j) clamped[j] = std::clamp(angles[j], sixM180[j].minimum, sixM180[j].maximum);
    return clamped;
}

bool withinRanges(const JointAngles& angles, double tolerance) {
    for (int j = 0; j < jointCount; ++j)
        if (!(angles[j] >= sixM180[j].minimum - tolerance && angles[j] <= sixM180[j].maximum + tolerance))
            return false;
    return true;
}

JointAngles homePose() {
    JointAngles home{};
    for (int j = 0; j < jointCount; ++j) home[j] = (sixM180[j].minimum + sixM180[j].maximum) / 2;
    return home;
}

int encoderOf(int joint, double angle) {
    const JointSpec& s = sixM180.at(joint);
    return s.encoderOffset +
           static_cast<int>(std::lround((s.angleOffset - angle) * s.encodersPerCycle * s.rotationDirection / twoPi));
}

double angleOfEncoder(int joint, int encoder) {
    const JointSpec& s = sixM180.at(joint);
    return s.angleOffset - (encoder - s.encoderOffset) * twoPi / (double(s.encodersPerCycle) * s.rotationDirection);
}

double quantised(int joint, double angle) { return angleOfEncoder(joint, encoderOf(joint, angle)); }

ArmPoints armPoints(const JointAngles& angles) {
    const double theta1 = angles[0];
    const double a2 = angles[1] - pi / 2;
    const double a23 = a2 + angles[2] - pi;
    const double a234 = a23 + pi - angles[3];
    ArmPoints p;
    p.shoulder = {0, 0, 0};
    p.elbow = add(p.shoulder, theta1, upperArmLength * std::sin(a2), upperArmLength * std::cos(a2));
    p.wrist = add(p.elbow, theta1, forearmLength * std::sin(a23), forearmLength * std::cos(a23));
    p.tcp = add(p.wrist, theta1, wristToTcpLength * std::sin(a234), wristToTcpLength * std::cos(a234));
    return p;
}

Point tipPosition(const JointAngles& angles) { return armPoints(angles).tcp; }

namespace {
// The filter's rules on one configuration: the first rule it breaks (in
// the order table, base column, self-clearance) and how far the arm is
// inside the deepest forbidden region, in mm (0 when safe).
struct FilterVerdict {
    std::string firstCollision;
    double depth = 0;
};

FilterVerdict judge(const JointAngles& angles, const CollisionLimits& limits) {
    FilterVerdict verdict;
    const auto breaks = [&verdict](double depth, const std::string& why) {
        if (!(depth > 0)) return;
        if (verdict.firstCollision.empty()) verdict.firstCollision = why;
        verdict.depth = std::max(verdict.depth, depth);
    };
    const ArmPoints p = armPoints(angles);
    const double lowest = -basePlateDepth + limits.tableMargin;
    const std::pair<const char*, const Point*> watched[] = {
        {"the elbow (J3)", &p.elbow}, {"the wrist (J4)", &p.wrist}, {"the gripper centre", &p.tcp}};
    for (const auto& [name, point] : watched)
        if (point->z < lowest)
            breaks(lowest - point->z, std::string(name) + " would be " + millimetres(point->z + basePlateDepth) +
                                          " above the table (the filter keeps " + millimetres(limits.tableMargin) +
                                          ")");
    for (const auto& [name, point] : {watched[1], watched[2]}) {
        const double radial = std::hypot(point->x, point->y);
        if (point->z < 0 && radial < limits.baseColumnRadius)
            breaks(limits.baseColumnRadius - radial, std::string(name) + " would be " + millimetres(radial) +
                                                         " from the base axis, inside the base column");
    }
    const double clearance = segmentDistance(p.wrist, p.tcp, p.shoulder, p.elbow);
    if (clearance < limits.selfClearance)
        breaks(limits.selfClearance - clearance,
               "the gripper would come " + millimetres(clearance) + " close to the upper arm");
    return verdict;
}
}  // namespace

std::string collisionOf(const JointAngles& angles, const CollisionLimits& limits) {
    return judge(angles, limits).firstCollision;
}

double collisionDepth(const JointAngles& angles, const CollisionLimits& limits) {
    return judge(angles, limits).depth;
}

std::string workspaceProblem(const Point& target, const CollisionLimits& limits) {
    const std::string where = "the target (" + millimetres(target.x) + ", " + millimetres(target.y) + ", " +
                              millimetres(target.z) + ")";
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.z))
        return "the target is not a finite point";
    const double fromShoulder = distance(target, Point{});
    if (fromShoulder > reach)
        return where + " is " + millimetres(fromShoulder) + " from the shoulder, beyond the arm's reach of " +
               millimetres(reach);
    if (target.z < -basePlateDepth + limits.tableMargin)
        return where + " lies below the lowest height the collision filter allows (" +
               millimetres(-basePlateDepth + limits.tableMargin) + ")";
    return {};
}

JointAngles interpolate(const JointAngles& from, const JointAngles& to, double t) {
    JointAngles q{};
    for (int j = 0; j < jointCount; ++j) q[j] = from[j] + t * (to[j] - from[j]);
    return q;
}

double largestChange(const JointAngles& from, const JointAngles& to) {
    double largest = 0;
    for (int j = 0; j < jointCount; ++j) largest = std::max(largest, std::abs(to[j] - from[j]));
    return largest;
}

double safeFractionOfPath(const JointAngles& from, const JointAngles& to, const CollisionLimits& limits,
                          double stepRadians) {
    const double change = largestChange(from, to);
    const int samples = std::max(1, static_cast<int>(std::ceil(change / std::max(stepRadians, 1e-6))));
    // An arm already inside a forbidden region (the encoders' rounding can
    // leave it a fraction of a millimetre past the last safe sample) may move
    // as long as it does not go deeper: a move out of a collision causes none.
    double depth = collisionDepth(from, limits);
    double lastAllowed = 0;
    for (int k = 1; k <= samples; ++k) {
        const double t = double(k) / samples;
        const double d = collisionDepth(interpolate(from, to, t), limits);
        if (d > 0 && d >= depth) return lastAllowed;
        depth = d;
        lastAllowed = t;
    }
    return 1;
}

double linearMoveSeconds(const JointAngles& from, const JointAngles& to, double speedFraction) {
    double seconds = 0;
    for (int j = 0; j < jointCount; ++j)
        seconds = std::max(seconds, std::abs(to[j] - from[j]) / (sixM180[j].maximumSpeed * speedFraction));
    return seconds;
}

}  // namespace katana
