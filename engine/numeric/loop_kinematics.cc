// SE(3) by closed forms, product of exponentials per leg, and the Newton
// projection onto the loop closure.
#include "engine/numeric/loop_kinematics.h"


#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>

namespace pocsynth::engine {

namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

// Below this angle (rad) the Jacobians of SO(3) use their Taylor series to
// second order; the first omitted term is ~theta^3 / 24 < 1e-13 and, where
// the closed forms would cancel, the series is the more accurate.
constexpr double kSeriesAngle = 1e-4;

// Left Jacobian of SO(3): exp([phi; rho]) has translation V(phi) rho.
// Half-angle forms avoid the cancellation in 1 - cos(theta).
Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d w = Hat(phi);
  if (theta < kSeriesAngle)
    return Eigen::Matrix3d::Identity() + 0.5 * w + (1.0 / 6.0) * w * w;
  const double t2 = theta * theta;
  const double half_sine = std::sin(0.5 * theta);
  return Eigen::Matrix3d::Identity() + (2.0 * half_sine * half_sine / t2) * w +
         ((theta - std::sin(theta)) / (t2 * theta)) * w * w;
}

Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d w = Hat(phi);
  if (theta < kSeriesAngle)
    return Eigen::Matrix3d::Identity() - 0.5 * w + (1.0 / 12.0) * w * w;
  const double half = 0.5 * theta;
  const double c =
      (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  return Eigen::Matrix3d::Identity() - 0.5 * w + c * w * w;
}

}  // namespace

Pose operator*(const Pose& a, const Pose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

Pose Inverse(const Pose& a) {
  const Eigen::Matrix3d rt = a.rotation.transpose();
  return {rt, -(rt * a.translation)};
}

Pose Exp(const Twist& xi, double q) {
  const Eigen::Vector3d phi = xi.head<3>() * q;
  const Eigen::Vector3d rho = xi.tail<3>() * q;
  Pose pose;
  const double theta = phi.norm();
  if (theta > 0.0)
    pose.rotation = Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
  pose.translation = LeftJacobian(phi) * rho;
  return pose;
}

Twist Log(const Pose& pose) {
  const Eigen::AngleAxisd angle_axis(pose.rotation);
  const Eigen::Vector3d phi = angle_axis.angle() * angle_axis.axis();
  Twist xi;
  xi.head<3>() = phi;
  xi.tail<3>() = InverseLeftJacobian(phi) * pose.translation;
  return xi;
}

Twist Moved(const Pose& pose, const Twist& xi) {
  Twist out;
  out.head<3>() = pose.rotation * xi.head<3>();
  out.tail<3>() =
      pose.rotation * xi.tail<3>() + pose.translation.cross(out.head<3>());
  return out;
}

Twist Bracket(const Twist& a, const Twist& b) {
  Twist out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() =
      a.head<3>().cross(b.tail<3>()) - b.head<3>().cross(a.tail<3>());
  return out;
}

Twist JointTwist(JointType type, const Axis& axis) {
  Twist xi;
  if (type == JointType::kRevolute) {
    xi << axis.direction, axis.point.cross(axis.direction);
  } else {
    xi << Eigen::Vector3d::Zero(), axis.direction;
  }
  return xi;
}

ClosureMatrix ClosureJacobian(const std::vector<LegTwists>& legs, int total) {
  const int k = static_cast<int>(legs.size());
  ClosureMatrix jacobian = ClosureMatrix::Zero(6 * (k - 1), total);
  const int f1 = static_cast<int>(legs[0].cols());
  int column = f1;
  for (int leg = 1; leg < k; ++leg) {
    const int f = static_cast<int>(legs[leg].cols());
    jacobian.block(6 * (leg - 1), 0, 6, f1) = legs[0];
    jacobian.block(6 * (leg - 1), column, 6, f) = -legs[leg];
    column += f;
  }
  return jacobian;
}

LoopKinematics::LoopKinematics(const Mechanism& mechanism,
                               const Realisation& realisation)
    : mechanism_(mechanism), realisation_(realisation) {
  for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
    LegTwists j(6, mechanism.joint_count(leg));
    for (int i = 0; i < mechanism.joint_count(leg); ++i) {
      const int g = mechanism.Global(leg, i);
      j.col(i) = JointTwist(mechanism.closure().type(g), realisation.axes[g]);
    }
    home_.push_back(j);
  }
}

void LoopKinematics::Evaluate(const JointVector& q, LoopState& out) const {
  out.twists.resize(home_.size());
  out.platform.resize(home_.size());
  out.prefix.resize(total());
  for (std::size_t leg = 0; leg < home_.size(); ++leg) {
    const int l = static_cast<int>(leg);
    Pose g;
    out.twists[leg].resize(6, home_[leg].cols());
    for (int i = 0; i < home_[leg].cols(); ++i) {
      const int index = mechanism_.Global(l, i);
      out.prefix[index] = g;
      out.twists[leg].col(i) = Moved(g, home_[leg].col(i));
      g = g * Exp(home_[leg].col(i), q(index));
    }
    out.platform[leg] = g;
  }
}

ResidualVector LoopKinematics::Residual(const LoopState& state) {
  const int k = static_cast<int>(state.platform.size());
  ResidualVector e(6 * (k - 1));
  for (int leg = 1; leg < k; ++leg) {
    e.segment<6>(6 * (leg - 1)) =
        Log(state.platform[0] * Inverse(state.platform[leg]));
  }
  return e;
}

// To first order the loop error moves by J_1 dq_1 - J_l dq_l, i.e. the
// closure Jacobian of the current twists.
bool LoopKinematics::Project(JointVector& q,
                             LoopState& state,
                             int iterations) const {
  Evaluate(q, state);
  if (state.platform.size() == 1) return true;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const ResidualVector e = Residual(state);
    const double norm = e.norm();
    if (norm < kClosureTolerance) return true;
    if (!(norm < 1.0)) return false;  // diverging, or not a number
    const ClosureMatrix jacobian = ClosureJacobian(state.twists, total());
    // A rank-revealing QR with the same relative cut gives the minimum-norm
    // step on the retained rank, like a truncated SVD, at a fraction of the
    // cost; ranks that decide a result come from SVDs.
    Eigen::CompleteOrthogonalDecomposition<ClosureMatrix> decomposition;
    decomposition.setThreshold(kNewtonCut);
    decomposition.compute(jacobian);
    q -= decomposition.solve(e);
    Evaluate(q, state);
  }
  return Residual(state).norm() < kClosureTolerance;
}

std::vector<Axis> LoopKinematics::MovedAxes(const LoopState& state) const {
  std::vector<Axis> axes = realisation_.axes;
  for (std::size_t j = 0; j < axes.size(); ++j) {
    const Pose& g = state.prefix[j];
    axes[j].direction = g.rotation * axes[j].direction;
    axes[j].point = g.rotation * axes[j].point + g.translation;
  }
  return axes;
}

}  // namespace pocsynth::engine
