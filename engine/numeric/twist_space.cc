// Twist spaces by small decompositions of fixed capacity (at most 6 x 12,
// the sum of two spaces), so that no step allocates.
#include "engine/numeric/twist_space.h"

#include <Eigen/LU>
#include <Eigen/QR>

namespace pocsynth::engine {

namespace {

// Two spaces side by side: the widest matrix any operation forms.
using Twists12 = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12>;

// Eigen's decompositions cut pivots at threshold x max pivot; this gives the
// threshold for an absolute cut (at most 1: all-tiny input has rank 0).
double RelativeCut(double absolute, double max_pivot) {
  return max_pivot > absolute ? absolute / max_pivot : 1.0;
}

// Orthonormal basis of the null space of a unit-scale matrix m (at most 6
// columns): the orthogonal complement of its row space, read off the Q of a
// column-pivoted QR of m^T (the first rank columns of Q span the row space,
// the others its complement), with the absolute cut kTwistTolerance.
template <int Rows>
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> Kernel(
    const Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, 6>& m) {
  using Result = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const Eigen::Index n = m.cols();
  if (n == 0) return Result(0, 0);
  const Eigen::Matrix<double, Eigen::Dynamic, Rows, 0, 6, Rows> transposed = m.transpose();
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, Rows, 0, 6, Rows>> qr(
      transposed);
  qr.setThreshold(RelativeCut(kTwistTolerance, qr.maxPivot()));
  const Eigen::Index rank = qr.rank();
  const Result q = qr.householderQ();
  return q.rightCols(n - rank);
}

// Column-pivoted QR reveals the rank of these small, generic, unit-scale
// matrices as reliably as the SVD (genuine pivots stay above ~1e-4, round-
// off near 1e-15) at a fraction of the cost; Q's leading columns are an
// orthonormal basis of the span.
TwistBasis SpanBasis(const Twists12& twists, double scale) {
  if (twists.cols() == 0) return TwistBasis(6, 0);
  Eigen::ColPivHouseholderQR<Twists12> qr(twists);
  qr.setThreshold(RelativeCut(kTwistTolerance * scale, qr.maxPivot()));
  const Eigen::Index rank = qr.rank();
  Eigen::Matrix<double, 6, 6> q = qr.householderQ();
  return q.leftCols(rank);
}

}  // namespace

TwistSpace TwistSpace::Span(const Matrix6X& twists) {
  TwistSpace result;
  const double scale = std::max(1.0, twists.colwise().norm().maxCoeff());
  if (twists.cols() <= 12) {
    result.basis_ = SpanBasis(twists, scale);
    return result;
  }
  // Wider inputs (not formed by the engine itself): reduce 12 at a time.
  TwistSpace partial;
  for (Eigen::Index first = 0; first < twists.cols(); first += 6) {
    const Eigen::Index count = std::min<Eigen::Index>(6, twists.cols() - first);
    Twists12 both(6, partial.dim() + count);
    both << partial.basis_, twists.middleCols(first, count);
    partial.basis_ = SpanBasis(both, scale);
  }
  return partial;
}

Subspace3 TwistSpace::Rotations() const {
  return Subspace3::SpanOfColumns(basis_.topRows<3>());
}

Subspace3 TwistSpace::Translations() const {
  // Combinations with zero angular part: the kernel of the angular block.
  if (dim() == 0) return {};
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> angular = basis_.topRows<3>();
  const auto kernel = Kernel<3>(angular);
  return Subspace3::SpanOfColumns(basis_.bottomRows<3>() * kernel);
}

TwistSpace TwistSpace::Sum(const TwistSpace& a, const TwistSpace& b) {
  // A + B = A ⊕ span((I - A A^T) B): only B's part outside A needs a
  // decomposition, and A's orthonormal basis is kept as it is.
  if (a.dim() == 0) return b;
  if (b.dim() == 0 || a.dim() == 6) return a;
  const TwistBasis rest = b.basis_ - a.basis_ * (a.basis_.transpose() * b.basis_);
  const TwistBasis extra = SpanBasis(rest, /*scale=*/1.0);
  TwistSpace result;
  result.basis_.resize(6, a.dim() + extra.cols());
  result.basis_ << a.basis_, extra;
  return result;
}

TwistSpace TwistSpace::Intersect(const TwistSpace& a, const TwistSpace& b) {
  // x = A p lies in B iff (I - B B^T) A p = 0: A ∩ B = A ker((I - B B^T) A),
  // orthonormal as it stands (A and the kernel basis both are).
  if (a.dim() == 0 || b.dim() == 0) return {};
  if (b.dim() == 6) return a;
  const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> outside =
      a.basis_ - b.basis_ * (b.basis_.transpose() * a.basis_);
  const auto kernel = Kernel<6>(outside);
  TwistSpace result;
  result.basis_ = a.basis_ * kernel;
  return result;
}

}  // namespace pocsynth::engine
