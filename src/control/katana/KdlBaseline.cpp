#include "control/katana/KdlBaseline.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <Eigen/Core>

#include <cmath>

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double millimetresPerMetre = 1000;

// KNI's angles and KDL's joint values differ by the offsets of KNI's direct
// kinematics: q2 = θ2 − π/2, q3 = θ3 − π, q4 = π − θ4 (KDL turns joint 4
// the other way round, hence the sign).
KDL::JntArray toKdl(const katana::JointAngles& a) {
    KDL::JntArray q(katana::jointCount);
    q(0) = a[0];
    q(1) = a[1] - pi / 2;
    q(2) = a[2] - pi;
    q(3) = pi - a[3];
    return q;
}

katana::JointAngles fromKdl(const KDL::JntArray& q) {
    return {q(0), q(1) + pi / 2, q(2) + pi, pi - q(3)};
}
}  // namespace

// The chain in metres (KDL's convention; the tolerances below are in
// metres too): joint 1 about z at the shoulder, joints 2–4 about the
// horizontal axis of the arm's plane, each segment along its local z.
struct KdlBaseline::Chain {
    KDL::Chain chain;
    std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
    std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;
    Chain() {
        const double l1 = katana::upperArmLength / millimetresPerMetre;
        const double l2 = katana::forearmLength / millimetresPerMetre;
        const double l34 = katana::wristToTcpLength / millimetresPerMetre;
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::Identity()));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY), KDL::Frame(KDL::Vector(0, 0, l1))));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY), KDL::Frame(KDL::Vector(0, 0, l2))));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY), KDL::Frame(KDL::Vector(0, 0, l34))));
        fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
        Eigen::Matrix<double, 6, 1> weights;
        weights << 1, 1, 1, 0, 0, 0;  // position only
        // 1e-5 (m, squared error norm scale): KDL's default precision;
        // 500 iterations as its default.
        ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, weights, 1e-5, 500);
    }
};

KdlBaseline::KdlBaseline() : chain_(std::make_unique<Chain>()) {}
KdlBaseline::~KdlBaseline() = default;

katana::Point KdlBaseline::forwardKinematics(const katana::JointAngles& angles) const {
    KDL::Frame tip;
    chain_->fk->JntToCart(toKdl(angles), tip);
    return {tip.p.x() * millimetresPerMetre, tip.p.y() * millimetresPerMetre, tip.p.z() * millimetresPerMetre};
}

katana::JointAngles KdlBaseline::decide(const katana::Point& target, const katana::JointAngles& current) {
    const KDL::Frame goal(KDL::Vector(target.x / millimetresPerMetre, target.y / millimetresPerMetre,
                                      target.z / millimetresPerMetre));
    KDL::JntArray solution(katana::jointCount);
    const int status = chain_->ik->CartToJnt(toKdl(current), goal, solution);
    lastConverged_ = status >= 0;
    if (status < 0 && status != KDL::ChainIkSolverPos_LMA::E_GRADIENT_JOINTS_TOO_SMALL &&
        status != KDL::ChainIkSolverPos_LMA::E_INCREMENT_JOINTS_TOO_SMALL &&
        status != KDL::SolverI::E_MAX_ITERATIONS_EXCEEDED)
        return current;  // no usable answer: stay
    // KDL knows no joint limits: fold each angle into its range's turn, then clamp.
    katana::JointAngles angles = fromKdl(solution);
    for (int j = 0; j < katana::jointCount; ++j) {
        const katana::JointSpec& s = katana::joints()[j];
        const double middle = (s.minimum + s.maximum) / 2;
        angles[j] = middle + std::remainder(angles[j] - middle, 2 * pi);
    }
    return katana::clampToRanges(angles);
}
