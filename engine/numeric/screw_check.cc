// Ranks of twist matrices by SVD with a gap test, the closure kernel, and a
// walk on the loop closure by product of exponentials with Newton projection.
#include "engine/numeric/screw_check.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/check.h"
#include "engine/model/topology.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/second_order.h"

namespace pocsynth::engine {

namespace {

using WideMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxMechanismJoints>;
using KernelMatrix = JointMatrix;
using BasisMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using LegMatrix = LegTwists;

// Newton iterations per pose of the walk before the projection counts as
// failed: the walk steps along kernel directions of a regular motion, where
// the iteration converges quadratically in 3-5 iterations.
constexpr int kWalkNewtonIterations = 30;
// Step retries (halving the step, new direction) before the walk fails:
// down to 1/32 of the step.
constexpr int kStepRetries = 6;
// Largest Newton correction, relative to the predictor step, accepted in the
// walk: a finite motion needs O(step) relative corrections (~0.05 at the
// default step); the projection of an instantaneous one returns to the start
// (a correction of 1).
constexpr double kMaxCorrection = 0.5;
constexpr const char* kNoFiniteMotion =
    "the closure kernel does not extend to a finite motion (the mobility is instantaneous)";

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

// The walk from the reference pose along random closure-kernel directions,
// one pose at a time; fills full_cycle, poses_walked, detail and possibly
// status of the result.
class Walker {
 public:
  Walker(const Mechanism& mechanism, const LoopKinematics& legs, const PoseAnalysis& reference,
         const NumericOptions& options)
      : mechanism_(mechanism),
        legs_(legs),
        reference_(reference),
        options_(options),
        rng_(DeriveSeed(options.seed, 0x3a1c)),
        q_(JointVector::Zero(legs.total())),
        kernel_(reference.kernel),
        left_null_(reference.left_null),
        twists_(legs.home()) {}

  /// One more pose, at up to kStepRetries halvings of the step; false when
  /// the walk ends at it (the result says why).
  bool NextPose(int pose, NumericResult& result) {
    failure_.clear();
    bool stepped = false;
    double step = options_.walk_step;
    for (int retry = 0; retry < kStepRetries && !stepped; ++retry, step *= 0.5) {
      const Try outcome = TryStep(pose, step, result);
      if (outcome == Try::kEnd) return false;
      stepped = outcome == Try::kStepped;
    }
    if (!stepped) {
      if (failure_ != kNoFiniteMotion) result.status = NumericStatus::kWalkFailed;
      NotFullCycle(pose, failure_, result);
      return false;
    }
    q_ = trial_;
    kernel_ = here_.kernel;
    left_null_ = here_.left_null;
    twists_ = kinematics_.twists;
    result.poses_walked = pose;
    if (here_.dof != reference_.dof || here_.t != reference_.t || here_.r != reference_.r) {
      NotFullCycle(pose,
                   fmt::format("DOF {} {} at the reference pose, DOF {} {} after the "
                               "motion (the reference pose is singular or the mobility "
                               "is instantaneous)",
                               reference_.dof, MotionLabel(reference_.t, reference_.r), here_.dof,
                               MotionLabel(here_.t, here_.r)),
                   result);
      return false;
    }
    return true;
  }

 private:
  enum class Try { kStepped, kRetry, kEnd };

  static void NotFullCycle(int pose, const std::string& why, NumericResult& result) {
    result.full_cycle = false;
    result.detail = fmt::format("walk pose {}: {}", pose, why);
  }

  Try TryStep(int pose, double step, NumericResult& result) {
    JointVector coefficients(kernel_.cols());
    for (int i = 0; i < coefficients.size(); ++i) coefficients(i) = normal_(rng_);
    JointVector direction = kernel_ * coefficients;
    direction.normalize();
    // A random kernel direction is blocked at second order exactly when the
    // directions of finite motion do not fill the kernel: part of the
    // mobility is instantaneous, here and along any finite motion that
    // stays in the same singular set (the DOF comparison cannot see that).
    if (SecondOrderResidual(twists_, left_null_, direction) > kSecondOrderTolerance) {
      NotFullCycle(pose,
                   "a closure-kernel direction is blocked at second order (part of the "
                   "mobility is instantaneous)",
                   result);
      return Try::kEnd;
    }
    direction *= step / direction.cwiseAbs().maxCoeff();
    trial_ = q_ + direction;
    if (!legs_.Project(trial_, kinematics_, kWalkNewtonIterations)) {
      failure_ = "Newton projection onto the loop closure did not converge";
      return Try::kRetry;
    }
    // On a finite motion the Newton correction is of second order in the
    // step. A large one means the path bends sharply in joint space, or the
    // projection jumped to another branch of the closure (design.md lesson
    // (a)): a smaller step is tried. Pulled back to where it started at
    // every step size, the kernel direction has no finite motion behind it.
    if ((trial_ - q_).norm() < kMaxCorrection * direction.norm()) {
      failure_ = kNoFiniteMotion;
      return Try::kRetry;
    }
    if ((trial_ - q_ - direction).norm() > kMaxCorrection * direction.norm()) {
      failure_ =
          "the projection onto the loop closure strays from the kernel direction at "
          "every step size";
      return Try::kRetry;
    }
    // design.md lesson (a): a relation may be lost, by the motion itself or
    // because the walk left the declared operation mode.
    const std::string broken = FindViolatedRelation(
        mechanism_.closure(), legs_.MovedAxes(kinematics_), kWalkRelationTolerance);
    if (!broken.empty()) {
      NotFullCycle(pose,
                   fmt::format("{} after the motion (a declared relation is not kept, "
                               "or the walk left the declared operation mode)",
                               broken),
                   result);
      result.poses_walked = pose;
      return Try::kEnd;
    }
    here_ = AnalysePose(kinematics_.twists, /*with_loops=*/false, options_);
    if (!here_.clear) {
      failure_ = here_.ambiguous;
      return Try::kRetry;
    }
    return Try::kStepped;
  }

  const Mechanism& mechanism_;
  const LoopKinematics& legs_;
  const PoseAnalysis& reference_;
  const NumericOptions& options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  // Where the walk stands.
  JointVector q_;
  KernelMatrix kernel_;
  ResidualBasis left_null_;
  std::vector<LegMatrix> twists_;
  // The step being tried.
  JointVector trial_;
  LoopState kinematics_;
  PoseAnalysis here_;
  std::string failure_;
};

void Walk(const Mechanism& mechanism, const LoopKinematics& legs,
          const PoseAnalysis& reference, const NumericOptions& options, NumericResult& result) {
  Walker walker(mechanism, legs, reference, options);
  for (int pose = 1; pose <= options.walk_poses; ++pose) {
    if (!walker.NextPose(pose, result)) return;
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


NumericResult CheckRealisation(const Mechanism& mechanism, const Realisation& realisation,
                               const NumericOptions& options) {
  POCSYNTH_CHECK(static_cast<int>(realisation.axes.size()) == mechanism.total_joints());
  NumericResult result;
  result.seed = realisation.seed;
  result.attempts = 1;
  const LoopKinematics legs(mechanism, realisation);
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
  // The finite result, by the local dimension test on this realisation
  // (design.md section 7): independent of the POC route's second-order
  // shortcut.
  FiniteOptions finite_options;
  finite_options.seed = DeriveSeed(options.seed, 0x10ca1);
  finite_options.second_order_shortcut = false;
  result.finite = AnalyseFiniteMobility(mechanism, realisation, finite_options);
  result.dof = result.finite.dof;
  result.t = result.finite.t;
  result.r = result.finite.r;
  result.label = MotionLabel(result.t, result.r);
  if (!result.finite.decided) {
    result.status = NumericStatus::kWalkFailed;
    result.detail = result.finite.detail;
    return result;
  }
  if (!options.full_cycle) return result;
  if (result.dof == 0) {
    result.full_cycle = true;  // no motion to follow
    return result;
  }
  if (result.finite.mobility_class != MobilityClass::kRegular ||
      result.finite.follows_relations) {
    // The closure's kernel directions at q0 are not the motion's (a shaky or
    // singular q0, or a closure that also moves breaking a declared
    // relation): the local dimension test's samples followed it instead.
    result.full_cycle = result.finite.keeps_relations;
    if (!result.full_cycle) result.detail = result.finite.detail;
    return result;
  }
  Walk(mechanism, legs, reference, options, result);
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
