// Ranks of twist matrices by SVD with a gap test, the closure kernel, and a
// walk on the loop closure by product of exponentials with Newton projection.
#include "engine/screw_check.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/check.h"
#include "engine/topology.h"

namespace pocsynth::engine {

namespace {

using Twist = Eigen::Matrix<double, 6, 1>;
// At most 6 legs of at most 6 joints (Mechanism enforces both), so every
// matrix has a small fixed upper size and lives on the stack.
constexpr int kMaxJoints = 36;
constexpr int kMaxClosureRows = 30;
using LegMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using WideMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
using ClosureMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxClosureRows, kMaxJoints>;
using KernelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using ResidualVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxClosureRows, 1>;
using BasisMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using ResidualBasis =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxClosureRows, kMaxClosureRows>;

// Newton iterations per pose before the projection counts as failed; the
// iteration converges quadratically from a step of ~0.1, in 3-5 iterations.
constexpr int kNewtonIterations = 30;
// Step retries (halving the step, new direction) before the walk fails:
// down to 1/32 of the step.
constexpr int kStepRetries = 6;
// Relative cut of the least-squares Newton step: design.md lesson (b), the
// closure Jacobian of a mobile mechanism is rank-deficient by construction.
constexpr double kNewtonCut = 1e-9;
// Part of the second-order closure equation outside the Jacobian's range
// above which a unit kernel direction is blocked: the velocity products are
// O(1) at unit scale and a blocked random direction leaves O(0.1); round-off
// leaves ~1e-14.
constexpr double kSecondOrderTolerance = 1e-8;
// Largest Newton correction, relative to the predictor step, accepted in the
// walk: a finite motion needs O(step) relative corrections (~0.05 at the
// default step); the projection of an instantaneous one returns to the start
// (a correction of 1).
constexpr double kMaxCorrection = 0.5;
constexpr const char* kNoFiniteMotion =
    "the closure kernel does not extend to a finite motion (the mobility is instantaneous)";

// ---------------------------------------------------------------- SE(3)

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

Pose operator*(const Pose& a, const Pose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

Pose Inverse(const Pose& a) {
  const Eigen::Matrix3d rt = a.rotation.transpose();
  return {rt, -(rt * a.translation)};
}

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
  if (theta < kSeriesAngle) return Eigen::Matrix3d::Identity() + 0.5 * w + (1.0 / 6.0) * w * w;
  const double t2 = theta * theta;
  const double half_sine = std::sin(0.5 * theta);
  return Eigen::Matrix3d::Identity() + (2.0 * half_sine * half_sine / t2) * w +
         ((theta - std::sin(theta)) / (t2 * theta)) * w * w;
}

Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d w = Hat(phi);
  if (theta < kSeriesAngle) return Eigen::Matrix3d::Identity() - 0.5 * w + (1.0 / 12.0) * w * w;
  const double half = 0.5 * theta;
  const double c = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  return Eigen::Matrix3d::Identity() - 0.5 * w + c * w * w;
}

// exp of the twist xi (angular on top) times q.
Pose Exp(const Twist& xi, double q) {
  const Eigen::Vector3d phi = xi.head<3>() * q;
  const Eigen::Vector3d rho = xi.tail<3>() * q;
  Pose pose;
  const double theta = phi.norm();
  if (theta > 0.0) pose.rotation = Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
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

// Adjoint: the twist moved by the rigid motion.
Twist Moved(const Pose& pose, const Twist& xi) {
  Twist out;
  out.head<3>() = pose.rotation * xi.head<3>();
  out.tail<3>() = pose.rotation * xi.tail<3>() + pose.translation.cross(out.head<3>());
  return out;
}

// ---------------------------------------------------------------- ranks

template <typename Matrix>
Eigen::VectorXd SingularValues(const Matrix& m) {
  if (m.rows() == 0 || m.cols() == 0) return Eigen::VectorXd();
  return Eigen::JacobiSVD<Matrix>(m).singularValues();
}

// Rank decisions of one pose with the smallest gap seen.
class Ranker {
 public:
  Ranker(double tolerance, double min_gap) : tolerance_(tolerance), min_gap_(min_gap) {}
  int Rank(const Eigen::Ref<const Eigen::VectorXd>& s, const char* what) {
    // Every matrix here has unit-scale entries: scale 1 (see kRankTolerance).
    const RankDecision d = DecideRank(s, 1.0, tolerance_, min_gap_);
    min_gap = std::min(min_gap, d.gap);
    if (!d.clear && clear) {
      clear = false;
      ambiguous = fmt::format("{}: singular-value gap {:.3g} below {:.3g}", what, d.gap, min_gap_);
    }
    return d.rank;
  }
  bool clear = true;
  double min_gap = std::numeric_limits<double>::infinity();
  std::string ambiguous;

 private:
  double tolerance_;
  double min_gap_;
};

struct PoseAnalysis {
  int dof = 0;
  int t = 0;
  int r = 0;
  std::vector<int> leg_ranks;
  std::vector<int> loops;
  KernelMatrix kernel;  // sum f x dof, orthonormal basis of the closure kernel
  ResidualBasis left_null;  // rows x (rows - rank): complement of the Jacobian's range
  bool clear = true;
  double min_gap = std::numeric_limits<double>::infinity();
  std::string ambiguous;
};

ClosureMatrix ClosureJacobian(const std::vector<LegMatrix>& legs, int total) {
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

// Orthonormal basis of the column space of m, rank decided by `ranker`.
BasisMatrix ColumnBasis(const WideMatrix& m, Ranker& ranker, const char* what) {
  if (m.cols() == 0) return BasisMatrix(6, 0);
  const Eigen::JacobiSVD<WideMatrix> svd(m, Eigen::ComputeFullU);
  const int rank = ranker.Rank(svd.singularValues(), what);
  return svd.matrixU().leftCols(rank);
}

PoseAnalysis AnalysePose(const std::vector<LegMatrix>& legs, bool with_loops,
                         const NumericOptions& options) {
  Ranker ranker(options.rank_tolerance, options.min_rank_gap);
  PoseAnalysis out;
  const int k = static_cast<int>(legs.size());
  int total = 0;
  for (const LegMatrix& j : legs) total += static_cast<int>(j.cols());
  std::vector<BasisMatrix> leg_basis;
  if (with_loops) {
    for (const LegMatrix& j : legs) {
      const Eigen::JacobiSVD<LegMatrix> svd(j, Eigen::ComputeFullU);
      const int rank = ranker.Rank(svd.singularValues(), "leg twist matrix");
      out.leg_ranks.push_back(rank);
      leg_basis.push_back(svd.matrixU().leftCols(rank));
    }
  }
  // eq. (5): F = sum f - rank of the closure Jacobian; its kernel holds the
  // joint rates (q_1..q_k) with J_1 q_1 = ... = J_k q_k.
  if (k == 1) {
    out.dof = total;
    out.kernel = KernelMatrix::Identity(total, total);
  } else {
    const ClosureMatrix jacobian = ClosureJacobian(legs, total);
    const Eigen::JacobiSVD<ClosureMatrix> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const int rank = ranker.Rank(svd.singularValues(), "closure Jacobian");
    out.dof = total - rank;
    out.kernel = svd.matrixV().rightCols(out.dof);
    out.left_null = svd.matrixU().rightCols(jacobian.rows() - rank);
  }
  // S = J_1 (kernel, leg-1 block): the platform twists of the closure.
  const int f1 = static_cast<int>(legs[0].cols());
  const WideMatrix platform = legs[0] * out.kernel.topRows(f1);
  const BasisMatrix s = ColumnBasis(platform, ranker, "platform twist space");
  const int dim_s = static_cast<int>(s.cols());
  if (dim_s > 0) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> angular = s.topRows<3>();
    out.r = ranker.Rank(SingularValues(angular), "angular part of the platform twist space");
  }
  out.t = dim_s - out.r;
  if (with_loops && k > 1) {
    // eq. (6), incrementally on orthonormal bases: xi_Lj = dim(S_(1..j) +
    // col J_(j+1)) and S_(1..j+1) = S_(1..j) ∩ col J_(j+1). The kernel
    // vectors (a; b) of [B_S B_J] give the intersection B_S a, of dimension
    // d + r - xi (a = 0 would force b = 0).
    BasisMatrix sub = leg_basis[0];
    for (int leg = 1; leg < k; ++leg) {
      const int d = static_cast<int>(sub.cols());
      const int r = static_cast<int>(leg_basis[leg].cols());
      Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12> joined(6, d + r);
      joined << sub, leg_basis[leg];
      const Eigen::JacobiSVD<decltype(joined)> svd(joined, Eigen::ComputeFullV);
      const int xi = ranker.Rank(svd.singularValues(), "loop");
      out.loops.push_back(xi);
      const int dim = d + r - xi;
      const BasisMatrix intersection = sub * svd.matrixV().block(0, xi, d, dim);
      const Eigen::HouseholderQR<BasisMatrix> qr(intersection);
      sub = qr.householderQ() * BasisMatrix::Identity(6, dim);
    }
    if (static_cast<int>(sub.cols()) != dim_s && ranker.clear) {
      ranker.clear = false;
      ranker.ambiguous = fmt::format(
          "platform twist space: dimension {} from the closure kernel, {} from the loops", dim_s,
          sub.cols());
    }
  }
  out.clear = ranker.clear;
  out.min_gap = ranker.min_gap;
  out.ambiguous = ranker.ambiguous;
  return out;
}

// ---------------------------------------------------------------- walk

struct Kinematics {
  std::vector<LegMatrix> twists;  // current joint twists per leg
  std::vector<Pose> platform;     // g_l(q_l)
  std::vector<Pose> prefix;       // per global joint: product of the joints before it
};

class Legs {
 public:
  Legs(const Mechanism& mechanism, const Realisation& realisation) : mechanism_(mechanism) {
    for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
      LegMatrix j(6, mechanism.joint_count(leg));
      for (int i = 0; i < mechanism.joint_count(leg); ++i) {
        const int g = mechanism.Global(leg, i);
        j.col(i) = JointTwist(mechanism.closure().type(g), realisation.axes[g]);
      }
      home_.push_back(j);
    }
  }
  const std::vector<LegMatrix>& home() const { return home_; }
  int total() const { return mechanism_.total_joints(); }

  // Product of exponentials per leg; the current twist of joint i is the home
  // twist moved by the joints before it.
  void Evaluate(const JointVector& q, Kinematics& out) const {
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

  // Loop closure g_1(q_1) = g_k(q_k) as log(g_1 g_k^-1), k = 2..legs.
  static ResidualVector Residual(const Kinematics& kinematics) {
    const int k = static_cast<int>(kinematics.platform.size());
    ResidualVector e(6 * (k - 1));
    for (int leg = 1; leg < k; ++leg) {
      e.segment<6>(6 * (leg - 1)) =
          Log(kinematics.platform[0] * Inverse(kinematics.platform[leg]));
    }
    return e;
  }

 private:
  const Mechanism& mechanism_;
  std::vector<LegMatrix> home_;
};

// Newton projection onto the closure: to first order the loop error moves
// by J_1 dq_1 - J_k dq_k, i.e. the closure Jacobian of the current twists.
bool Project(const Legs& legs, JointVector& q, Kinematics& kinematics) {
  legs.Evaluate(q, kinematics);
  if (kinematics.platform.size() == 1) return true;
  for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
    const ResidualVector e = Legs::Residual(kinematics);
    const double norm = e.norm();
    if (norm < kClosureTolerance) return true;
    if (!(norm < 1.0)) return false;  // diverging, or not a number
    const ClosureMatrix jacobian = ClosureJacobian(kinematics.twists, legs.total());
    // A rank-revealing QR with the same relative cut gives the minimum-norm
    // step on the retained rank, like a truncated SVD, at a fraction of the
    // cost; ranks that decide a result still come from the SVD (AnalysePose).
    Eigen::CompleteOrthogonalDecomposition<ClosureMatrix> decomposition;
    decomposition.setThreshold(kNewtonCut);
    decomposition.compute(jacobian);
    q -= decomposition.solve(e);
    legs.Evaluate(q, kinematics);
  }
  return Legs::Residual(kinematics).norm() < kClosureTolerance;
}

std::vector<Axis> MovedAxes(const Realisation& realisation, const Kinematics& kinematics) {
  std::vector<Axis> axes = realisation.axes;
  for (std::size_t j = 0; j < axes.size(); ++j) {
    const Pose& g = kinematics.prefix[j];
    axes[j].direction = g.rotation * axes[j].direction;
    axes[j].point = g.rotation * axes[j].point + g.translation;
  }
  return axes;
}

// Lie bracket of two twists (angular on top).
Twist Bracket(const Twist& a, const Twist& b) {
  Twist out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() = a.head<3>().cross(b.tail<3>()) - b.head<3>().cross(a.tail<3>());
  return out;
}

// Second-order test of a closure-kernel direction qd: differentiating
// J_1 qd_1 = J_k qd_k gives K qdd = -(b_1 - b_k) with the velocity product
// b_l = sum_{i<j} qd_i qd_j [xi_i, xi_j] of leg l's current twists; a
// direction that a finite motion follows leaves that right-hand side in the
// range of K. Returns the part outside it, for a unit qd.
double SecondOrderResidual(const std::vector<LegMatrix>& twists, const ResidualBasis& left_null,
                           const JointVector& qd) {
  const int k = static_cast<int>(twists.size());
  if (k == 1 || left_null.cols() == 0) return 0.0;
  std::vector<Twist> b(k, Twist::Zero());
  int offset = 0;
  for (int leg = 0; leg < k; ++leg) {
    const int f = static_cast<int>(twists[leg].cols());
    for (int i = 0; i < f; ++i) {
      for (int j = i + 1; j < f; ++j) {
        b[leg] += (qd(offset + i) * qd(offset + j)) *
                  Bracket(twists[leg].col(i), twists[leg].col(j));
      }
    }
    offset += f;
  }
  ResidualVector rhs(6 * (k - 1));
  for (int leg = 1; leg < k; ++leg) rhs.segment<6>(6 * (leg - 1)) = b[0] - b[leg];
  return (left_null.transpose() * rhs).norm();
}

// Walks from the reference pose; fills full_cycle, poses_walked, detail and
// possibly status.
void Walk(const Mechanism& mechanism, const Realisation& realisation, const Legs& legs,
          const PoseAnalysis& reference, const NumericOptions& options, NumericResult& result) {
  std::mt19937_64 rng(DeriveSeed(options.seed, 0x3a1c));
  std::normal_distribution<double> normal;
  JointVector q = JointVector::Zero(legs.total());
  KernelMatrix kernel = reference.kernel;
  ResidualBasis left_null = reference.left_null;
  std::vector<LegMatrix> twists = legs.home();
  Kinematics kinematics;
  auto not_full_cycle = [&result](int pose, const std::string& why) {
    result.full_cycle = false;
    result.detail = fmt::format("walk pose {}: {}", pose, why);
  };
  for (int pose = 1; pose <= options.walk_poses; ++pose) {
    bool stepped = false;
    PoseAnalysis here;
    JointVector trial;
    std::string failure;
    double step = options.walk_step;
    for (int retry = 0; retry < kStepRetries && !stepped; ++retry, step *= 0.5) {
      JointVector coefficients(kernel.cols());
      for (int i = 0; i < coefficients.size(); ++i) coefficients(i) = normal(rng);
      JointVector direction = kernel * coefficients;
      direction.normalize();
      // A random kernel direction is blocked at second order exactly when the
      // directions of finite motion do not fill the kernel: part of the
      // mobility is instantaneous, here and along any finite motion that
      // stays in the same singular set (the DOF comparison cannot see that).
      if (SecondOrderResidual(twists, left_null, direction) > kSecondOrderTolerance) {
        not_full_cycle(pose,
                       "a closure-kernel direction is blocked at second order (part of the "
                       "mobility is instantaneous)");
        return;
      }
      direction *= step / direction.cwiseAbs().maxCoeff();
      trial = q + direction;
      if (!Project(legs, trial, kinematics)) {
        failure = "Newton projection onto the loop closure did not converge";
        continue;
      }
      // On a finite motion the Newton correction is of second order in the
      // step. A large one means the path bends sharply in joint space, or the
      // projection jumped to another branch of the closure (design.md lesson
      // (a)): a smaller step is tried. Pulled back to where it started at
      // every step size, the kernel direction has no finite motion behind it.
      if ((trial - q).norm() < kMaxCorrection * direction.norm()) {
        failure = kNoFiniteMotion;
        continue;
      }
      if ((trial - q - direction).norm() > kMaxCorrection * direction.norm()) {
        failure = "the projection onto the loop closure strays from the kernel direction at "
                  "every step size";
        continue;
      }
      // design.md lesson (a): a relation may be lost, by the motion itself or
      // because the walk left the declared operation mode.
      const std::string broken = FindViolatedRelation(
          mechanism.closure(), MovedAxes(realisation, kinematics), kWalkRelationTolerance);
      if (!broken.empty()) {
        not_full_cycle(pose, fmt::format("{} after the motion (a declared relation is not kept, "
                                         "or the walk left the declared operation mode)",
                                         broken));
        result.poses_walked = pose;
        return;
      }
      here = AnalysePose(kinematics.twists, /*with_loops=*/false, options);
      if (!here.clear) {
        failure = here.ambiguous;
        continue;
      }
      stepped = true;
    }
    if (!stepped) {
      if (failure != kNoFiniteMotion) result.status = NumericStatus::kWalkFailed;
      not_full_cycle(pose, failure);
      return;
    }
    q = trial;
    kernel = here.kernel;
    left_null = here.left_null;
    twists = kinematics.twists;
    result.poses_walked = pose;
    if (here.dof != reference.dof || here.t != reference.t || here.r != reference.r) {
      not_full_cycle(pose, fmt::format("DOF {} {} at the reference pose, DOF {} {} after the "
                                       "motion (the reference pose is singular or the mobility "
                                       "is instantaneous)",
                                       reference.dof, MotionLabel(reference.t, reference.r),
                                       here.dof, MotionLabel(here.t, here.r)));
      return;
    }
  }
  result.full_cycle = true;
}

}  // namespace

const char* NumericStatusName(NumericStatus status) {
  switch (status) {
    case NumericStatus::kOk: return "ok";
    case NumericStatus::kAmbiguousRank: return "ambiguous-rank";
    case NumericStatus::kNoGeometry: return "no-generic-geometry";
    case NumericStatus::kWalkFailed: return "walk-failed";
  }
  return "?";
}

RankDecision DecideRank(const Eigen::Ref<const Eigen::VectorXd>& singular_values, double scale,
                        double tolerance, double min_gap) {
  RankDecision decision;
  const Eigen::Index n = singular_values.size();
  if (n == 0) return decision;
  const double reference = std::max(singular_values(0), scale);
  const double threshold = tolerance * reference;
  while (decision.rank < n && singular_values(decision.rank) > threshold) ++decision.rank;
  const double kept = decision.rank > 0 ? singular_values(decision.rank - 1) : reference;
  const double dropped = decision.rank < n ? singular_values(decision.rank)
                                           : std::numeric_limits<double>::epsilon() * reference;
  decision.gap = dropped > 0.0 ? kept / dropped : std::numeric_limits<double>::infinity();
  decision.clear = decision.gap > min_gap;
  return decision;
}

Eigen::Matrix<double, 6, 1> JointTwist(JointType type, const Axis& axis) {
  Twist xi;
  if (type == JointType::kRevolute) {
    xi << axis.direction, axis.point.cross(axis.direction);
  } else {
    xi << Eigen::Vector3d::Zero(), axis.direction;
  }
  return xi;
}

NumericResult CheckRealisation(const Mechanism& mechanism, const Realisation& realisation,
                               const NumericOptions& options) {
  POCSYNTH_CHECK(static_cast<int>(realisation.axes.size()) == mechanism.total_joints());
  NumericResult result;
  result.seed = realisation.seed;
  result.attempts = 1;
  const Legs legs(mechanism, realisation);
  const PoseAnalysis reference = AnalysePose(legs.home(), /*with_loops=*/true, options);
  result.dof = reference.dof;
  result.t = reference.t;
  result.r = reference.r;
  result.label = MotionLabel(reference.t, reference.r);
  result.leg_ranks = reference.leg_ranks;
  result.loops = reference.loops;
  result.min_gap = reference.min_gap;
  if (!realisation.generic) {
    result.status = NumericStatus::kNoGeometry;
    result.detail = fmt::format(
        "no generic geometry: in every sample {} although the closure does not say so",
        realisation.non_generic);
    return result;
  }
  if (!reference.clear) {
    result.status = NumericStatus::kAmbiguousRank;
    result.detail = reference.ambiguous;
    return result;
  }
  if (!options.full_cycle) return result;
  if (reference.dof == 0) {
    result.full_cycle = true;  // no motion to follow
    return result;
  }
  Walk(mechanism, realisation, legs, reference, options, result);
  return result;
}

NumericResult CheckNumerically(const Mechanism& mechanism, const NumericOptions& options) {
  NumericResult result;
  std::uint64_t seed = options.seed;
  for (int attempt = 1; attempt <= std::max(1, options.max_attempts); ++attempt) {
    Realisation realisation = RealiseGeometry(mechanism, seed);
    if (options.random_base_frame) {
      realisation = Transformed(realisation, RandomRigidMotion(DeriveSeed(seed, 0xf7a3e)));
    }
    NumericOptions pose_options = options;
    pose_options.seed = seed;
    result = CheckRealisation(mechanism, realisation, pose_options);
    result.attempts = attempt;
    if (result.status != NumericStatus::kAmbiguousRank) return result;
    seed = DeriveSeed(seed, 0xa3b1);  // resample: a new seed derived from the old
  }
  result.detail = fmt::format("rank ambiguous in all {} realisations; last: {}", result.attempts,
                              result.detail);
  return result;
}

}  // namespace pocsynth::engine
