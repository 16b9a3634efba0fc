// The first order at one configuration (engine/numeric/first_order.h).
#include "engine/numeric/first_order.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "engine/numeric/twist_space.h"

namespace pocsynth::engine::first_order {

namespace {

int DecidedRank(const Eigen::VectorXd& singular_values,
                const RankRule& rule,
                bool& clear) {
  // Unit-scale twists: scale 1 (see kRankTolerance).
  const RankDecision decision =
      DecideRank(singular_values, 1.0, rule.tolerance, rule.min_gap);
  clear = clear && decision.clear;
  return decision.rank;
}

// Orthonormal basis of the platform twists `twists`, with its t and r.
void PlatformMotion(const WideMatrix& twists, FirstOrder& out) {
  const RankRule& rule = kReferenceRule;
  if (twists.cols() == 0) {
    out.platform = BasisMatrix(6, 0);
    return;
  }
  const Eigen::JacobiSVD<WideMatrix> svd(twists, Eigen::ComputeFullU);
  const int dim = DecidedRank(svd.singularValues(), rule, out.platform_clear);
  out.platform = svd.matrixU().leftCols(dim);
  out.r = 0;
  if (dim > 0) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> angular =
        out.platform.topRows<3>();
    out.r = DecidedRank(
        Eigen::JacobiSVD<Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6>>(
            angular)
            .singularValues(),
        rule,
        out.platform_clear);
  }
  out.t = dim - out.r;
}

}  // namespace

FirstOrder FirstOrderAt(const std::vector<LegTwists>& twists,
                        int total,
                        const RankRule& rule) {
  FirstOrder out;
  if (twists.size() == 1) {
    out.dof = total;
    out.kernel = JointMatrix::Identity(total, total);
    out.left_null = ResidualBasis(0, 0);
  } else {
    const ClosureMatrix jacobian = ClosureJacobian(twists, total);
    const Eigen::JacobiSVD<ClosureMatrix> svd(
        jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const int rank = DecidedRank(svd.singularValues(), rule, out.clear);
    if (rank > 0) out.smallest_kept = svd.singularValues()(rank - 1);
    out.dof = total - rank;
    out.kernel = svd.matrixV().rightCols(out.dof);
    out.left_null = svd.matrixU().rightCols(jacobian.rows() - rank);
  }
  const int f1 = static_cast<int>(twists[0].cols());
  PlatformMotion(twists[0] * out.kernel.topRows(f1), out);
  return out;
}

// The first order of the motion that keeps the declared relations: the
// kernel of the closure Jacobian stacked on the relations' Jacobian (no
// left null space: the mode is decided by the local dimension test alone).
FirstOrder FirstOrderKeeping(const LoopKinematics& kinematics,
                             const LoopState& state,
                             const RelationResiduals& relations,
                             const RankRule& rule) {
  const int total = kinematics.total();
  FirstOrder out;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      KeepingJacobian(kinematics, state, kinematics.MovedAxes(state), relations),
      Eigen::ComputeFullV);
  const int rank = DecidedRank(svd.singularValues(), rule, out.clear);
  if (rank > 0) out.smallest_kept = svd.singularValues()(rank - 1);
  out.dof = total - rank;
  out.kernel = svd.matrixV().rightCols(out.dof);
  out.left_null = ResidualBasis(0, 0);
  const int f1 = static_cast<int>(state.twists[0].cols());
  PlatformMotion(state.twists[0] * out.kernel.topRows(f1), out);
  return out;
}

// The first order at q0 when the POC engine has decided it already (its DOF,
// t, r and orthonormal platform twist basis on the same realisation): the
// kernel and the complement of the range from two column-pivoted QR
// decompositions with the known rank, a fraction of an SVD's cost.
FirstOrder FirstOrderKnown(const std::vector<LegTwists>& twists, int total, int dof,
                           const BasisMatrix& platform, int t, int r) {
  FirstOrder out;
  out.dof = dof;
  out.t = t;
  out.r = r;
  out.platform = platform;
  if (twists.size() == 1) {
    out.kernel = JointMatrix::Identity(total, total);
    out.left_null = ResidualBasis(0, 0);
    return out;
  }
  const ClosureMatrix jacobian = ClosureJacobian(twists, total);
  const int rows = static_cast<int>(jacobian.rows());
  const int rank = total - dof;
  const Eigen::ColPivHouseholderQR<ClosureMatrix> range(jacobian);
  const ResidualBasis q_range = range.householderQ();
  out.left_null = q_range.rightCols(rows - rank);
  const JointMatrix transposed = jacobian.transpose();
  const Eigen::ColPivHouseholderQR<JointMatrix> rows_qr(transposed);
  const JointMatrix q_rows = rows_qr.householderQ();
  out.kernel = q_rows.rightCols(dof);
  if (rank > 0) {
    out.smallest_kept = std::abs(range.matrixQR()(rank - 1, rank - 1));
  }
  return out;
}

// The platform twists at a configuration of a regular motion: the
// intersection of the legs' twist spaces (J_1 q_1 = ... = J_k q_k), by the
// POC engine's allocation-light algebra.
BasisMatrix PlatformTwistsAt(const std::vector<LegTwists>& twists) {
  TwistSpace platform = TwistSpace::Span(twists[0]);
  for (std::size_t l = 1; l < twists.size(); ++l) {
    platform = TwistSpace::Intersect(platform, TwistSpace::Span(twists[l]));
  }
  return platform.basis();
}

// Closed under the bracket: [s_a, s_b] in span(S) for every pair. A platform
// that does not move (d = 0) has no motion to call pure.
bool IsSubalgebra(const BasisMatrix& basis) {
  const int d = static_cast<int>(basis.cols());
  if (d == 0) return false;
  for (int a = 0; a < d; ++a) {
    for (int b = a + 1; b < d; ++b) {
      const Twist bracket = Bracket(basis.col(a), basis.col(b));
      const Twist outside = bracket - basis * (basis.transpose() * bracket);
      if (outside.norm() > kSubalgebraTolerance) return false;
    }
  }
  return true;
}

bool SameSpace(const BasisMatrix& a, const BasisMatrix& b) {
  if (a.cols() != b.cols()) return false;
  if (a.cols() == 0) return true;
  const BasisMatrix outside = b - a * (a.transpose() * b);
  return outside.colwise().norm().maxCoeff() <= kSubgroupTolerance;
}

}  // namespace pocsynth::engine::first_order
