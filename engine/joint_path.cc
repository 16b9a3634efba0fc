// The animation walk. It follows engine/screw_check.cc's walk (kernel step,
// minimum-norm Newton projection with a relative cut, pull-back test, the
// relations checked after each step) but continues one direction instead of
// drawing a new random one per pose, and keeps every pose's joint values.
#include "engine/joint_path.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/mechanism_geometry.h"
#include "engine/screw_check.h"

namespace pocsynth::engine {

namespace {

// As in the screw check: Newton iterations per projection, step halvings
// before the walk stops, the relative cut of the least-squares step (design.md
// lesson (b)), and the largest correction relative to the step (a finite
// motion needs O(step); a pull-back to the start is a correction of 1).
constexpr int kNewtonIterations = 40;
constexpr int kStepRetries = 5;
constexpr double kNewtonCut = 1e-9;
constexpr double kMaxCorrection = 0.5;
// Below this norm the previous direction, projected onto the new kernel, has
// vanished (a unit vector's projection; the path turns back here).
constexpr double kTurningPoint = 1e-6;

struct State {
  Eigen::MatrixXd jacobian;  // closure Jacobian of the current twists
  Eigen::VectorXd residual;  // loop errors of legs 2..k against leg 1
};

Eigen::Matrix<double, 6, 1> Difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  // a b^-1 as a rotation vector and a translation: zero exactly when a = b,
  // and to first order the spatial twist difference of the two legs.
  const Eigen::Isometry3d delta = a * b.inverse();
  const Eigen::AngleAxisd angle_axis(delta.linear());
  Eigen::Matrix<double, 6, 1> e;
  e << angle_axis.angle() * angle_axis.axis(), delta.translation();
  return e;
}

State Evaluate(const Mechanism& mechanism, const Realisation& realisation,
               const Eigen::VectorXd& q) {
  const int k = mechanism.leg_count();
  const int n = mechanism.total_joints();
  std::vector<Eigen::Isometry3d> ends(k, Eigen::Isometry3d::Identity());
  Eigen::MatrixXd twists(6, n);
  for (int leg = 0; leg < k; ++leg) {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    for (int j = 0; j < mechanism.joint_count(leg); ++j) {
      const int index = mechanism.Global(leg, j);
      const JointType type = mechanism.closure().type(index);
      const Axis& home = realisation.axes[index];
      const Axis current{g.linear() * home.direction, g * home.point};
      twists.col(index) = JointTwist(type, current);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (type == JointType::kRevolute) {
        motion.linear() = Eigen::AngleAxisd(q(index), home.direction).toRotationMatrix();
        motion.translation() = home.point - motion.linear() * home.point;
      } else {
        motion.translation() = q(index) * home.direction;
      }
      g = g * motion;
    }
    ends[leg] = g;
  }
  State state;
  state.jacobian = Eigen::MatrixXd::Zero(6 * (k - 1), n);
  state.residual = Eigen::VectorXd::Zero(6 * (k - 1));
  const int f1 = mechanism.joint_count(0);
  for (int leg = 1; leg < k; ++leg) {
    const int row = 6 * (leg - 1);
    state.jacobian.block(row, 0, 6, f1) = twists.leftCols(f1);
    state.jacobian.block(row, mechanism.Global(leg, 0), 6, mechanism.joint_count(leg)) =
        -twists.middleCols(mechanism.Global(leg, 0), mechanism.joint_count(leg));
    state.residual.segment<6>(row) = Difference(ends[0], ends[leg]);
  }
  return state;
}

bool Project(const Mechanism& mechanism, const Realisation& realisation, Eigen::VectorXd& q) {
  if (mechanism.leg_count() == 1) return true;
  for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
    const State state = Evaluate(mechanism, realisation, q);
    const double norm = state.residual.norm();
    if (norm < kPathClosureTolerance) return true;
    if (!(norm < 1.0)) return false;  // diverging, or not a number
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition;
    decomposition.setThreshold(kNewtonCut);
    decomposition.compute(state.jacobian);
    q -= decomposition.solve(state.residual);
  }
  return Evaluate(mechanism, realisation, q).residual.norm() < kPathClosureTolerance;
}

// Orthonormal basis of the closure kernel at q (every joint for one leg).
Eigen::MatrixXd Kernel(const Mechanism& mechanism, const Realisation& realisation,
                       const Eigen::VectorXd& q) {
  const int n = mechanism.total_joints();
  if (mechanism.leg_count() == 1) return Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd jacobian = Evaluate(mechanism, realisation, q).jacobian;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  const RankDecision rank = DecideRank(svd.singularValues(), 1.0);
  return svd.matrixV().rightCols(n - rank.rank);
}

std::vector<Axis> MovedAxes(const Mechanism& mechanism, const Realisation& realisation,
                            const Eigen::VectorXd& q) {
  std::vector<Axis> axes(mechanism.total_joints());
  for (const PlacedLeg& leg : PlaceAt(mechanism, realisation, q).legs) {
    for (const PlacedJoint& joint : leg.joints) {
      axes[mechanism.Global(joint.ref.leg, joint.ref.joint)] = joint.axis;
    }
  }
  return axes;
}

}  // namespace

JointPath SampleJointPath(const Mechanism& mechanism, const Realisation& realisation, int poses,
                          double step, std::uint64_t seed) {
  const int n = mechanism.total_joints();
  JointPath path;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  path.poses.push_back(q);
  Eigen::MatrixXd kernel = Kernel(mechanism, realisation, q);
  if (kernel.cols() == 0) {
    path.rigid = true;
    path.detail = "the closure Jacobian has no kernel";
    return path;
  }
  std::mt19937_64 rng(DeriveSeed(seed, 0x51de));
  std::normal_distribution<double> normal;
  Eigen::VectorXd coefficients(kernel.cols());
  for (int i = 0; i < coefficients.size(); ++i) coefficients(i) = normal(rng);
  Eigen::VectorXd direction = (kernel * coefficients).normalized();
  for (int pose = 1; pose < poses; ++pose) {
    bool stepped = false;
    std::string failure;
    double length = step;
    Eigen::VectorXd trial;
    for (int retry = 0; retry < kStepRetries && !stepped; ++retry, length *= 0.5) {
      const Eigen::VectorXd move = direction * (length / direction.cwiseAbs().maxCoeff());
      trial = q + move;
      if (!Project(mechanism, realisation, trial)) {
        failure = "the projection onto the loop closure did not converge";
        continue;
      }
      if ((trial - q).norm() < kMaxCorrection * move.norm()) {
        failure = "the closure kernel does not extend to a finite motion";
        continue;
      }
      const std::string broken = FindViolatedRelation(
          mechanism.closure(), MovedAxes(mechanism, realisation, trial), kWalkRelationTolerance);
      if (!broken.empty()) {
        failure = fmt::format("{} (the motion leaves the declared operation mode)", broken);
        continue;
      }
      stepped = true;
    }
    if (!stepped) {
      path.detail = fmt::format("stopped at pose {}: {}", pose, failure);
      break;
    }
    const Eigen::VectorXd taken = (trial - q).normalized();
    q = trial;
    path.poses.push_back(q);
    kernel = Kernel(mechanism, realisation, q);
    if (kernel.cols() == 0) break;
    direction = kernel * (kernel.transpose() * taken);
    if (direction.norm() < kTurningPoint) break;
    direction.normalize();
  }
  path.moved = path.poses.size() > 1;
  return path;
}

}  // namespace pocsynth::engine
