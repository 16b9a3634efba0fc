// Rank decisions by SVD: a relative tolerance and a singular-value gap check
// (design.md section 4). The lowest numeric header: every analysis that ranks
// a matrix includes it, and it includes nothing of the engine.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace pocsynth::engine {

/// Singular values below this times max(largest singular value, 1) are zero.
/// Every matrix ranked here has unit-scale entries (unit directions, points
/// in a box of size ~1), so round-off sits near 1e-15 and genuine values
/// (kept away from special positions by the realisation) far above 1e-9.
inline constexpr double kRankTolerance = 1e-9;
/// Smallest accepted ratio between the last kept and the first dropped
/// singular value; design.md lesson (c): reference mechanisms show gaps
/// above 1e13, a gap below 1e4 means the pose is too close to a special one.
inline constexpr double kMinRankGap = 1e4;
/// A rank decision from singular values sorted in decreasing order.
struct RankDecision {
  int rank = 0;
  /// Last kept / first dropped singular value; with nothing kept the kept
  /// side is the scale, with nothing dropped the dropped side is round-off
  /// (machine epsilon times the scale).
  double gap = std::numeric_limits<double>::infinity();
  bool clear = true;  ///< gap > min_gap
};
/// Keeps singular values above tolerance * max(s_0, scale).
RankDecision DecideRank(const Eigen::Ref<const Eigen::VectorXd>& singular_values, double scale,
                        double tolerance = kRankTolerance, double min_gap = kMinRankGap);

/// By SVD with the cut kRankTolerance * max(s_0, 1) (absolute for a matrix
/// of round-off, where a relative cut would keep the round-off): a basis of
/// the null space of `m` (its columns' count), and the minimum-norm least-
/// squares solution of m x = b.
Eigen::MatrixXd NullSpace(const Eigen::MatrixXd& m);
Eigen::VectorXd MinimumNormSolution(const Eigen::MatrixXd& m, const Eigen::VectorXd& b);

}  // namespace pocsynth::engine
