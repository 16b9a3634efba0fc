// Twist spaces by small decompositions of fixed capacity (at most 6 x 12,
// the sum of two spaces), so that no step allocates.
#include "engine/twist_space.h"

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

// Orthonormal null space of a unit-scale matrix (at most 12 columns), by
// full-pivot LU with the absolute cut kTwistTolerance.
template <int Rows>
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12> Kernel(
    const Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, 12>& m) {
  using Result = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  if (m.cols() == 0) return Result(0, 0);
  Eigen::FullPivLU<Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, 12>> lu(m);
  lu.setThreshold(RelativeCut(kTwistTolerance, lu.maxPivot()));
  if (lu.rank() == m.cols()) return Result(m.cols(), 0);
  // LU's kernel vectors have arbitrary scale; make them orthonormal so that
  // the absolute cuts downstream see unit-scale vectors.
  const Result kernel = lu.kernel();
  Eigen::HouseholderQR<Result> qr(kernel);
  return qr.householderQ() * Result::Identity(kernel.rows(), kernel.cols());
}

// Column-pivoted QR reveals the rank of these small, generic, unit-scale
// matrices as reliably as the SVD (genuine pivots stay above ~1e-4, round-
// off near 1e-15) at a fraction of the cost; Q's leading columns are an
// orthonormal basis of the span.
TwistBasis SpanBasis(const Twists12& twists) {
  if (twists.cols() == 0) return TwistBasis(6, 0);
  const double scale = std::max(1.0, twists.colwise().norm().maxCoeff());
  Eigen::ColPivHouseholderQR<Twists12> qr(twists);
  qr.setThreshold(RelativeCut(kTwistTolerance * scale, qr.maxPivot()));
  const Eigen::Index rank = qr.rank();
  Eigen::Matrix<double, 6, 6> q = qr.householderQ();
  return q.leftCols(rank);
}

}  // namespace

TwistSpace TwistSpace::Span(const Matrix6X& twists) {
  TwistSpace result;
  if (twists.cols() <= 12) {
    result.basis_ = SpanBasis(twists);
    return result;
  }
  // Wider inputs (not formed by the engine itself): reduce 12 at a time.
  TwistSpace partial;
  for (Eigen::Index first = 0; first < twists.cols(); first += 6) {
    const Eigen::Index count = std::min<Eigen::Index>(6, twists.cols() - first);
    Twists12 both(6, partial.dim() + count);
    both << partial.basis_, twists.middleCols(first, count);
    partial.basis_ = SpanBasis(both);
  }
  return partial;
}

Subspace3 TwistSpace::Rotations() const {
  return Subspace3::SpanOfColumns(basis_.topRows<3>());
}

Subspace3 TwistSpace::Translations() const {
  // Combinations with zero angular part: the kernel of the angular block.
  if (dim() == 0) return {};
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> angular = basis_.topRows<3>();
  const auto kernel = Kernel<3>(angular);
  return Subspace3::SpanOfColumns(basis_.bottomRows<3>() * kernel);
}

TwistSpace TwistSpace::Sum(const TwistSpace& a, const TwistSpace& b) {
  Twists12 both(6, a.dim() + b.dim());
  both << a.basis_, b.basis_;
  TwistSpace result;
  result.basis_ = SpanBasis(both);
  return result;
}

TwistSpace TwistSpace::Intersect(const TwistSpace& a, const TwistSpace& b) {
  // x = A p = B q  <=>  [A -B] [p; q] = 0.
  if (a.dim() == 0 || b.dim() == 0) return {};
  Twists12 stacked(6, a.dim() + b.dim());
  stacked << a.basis_, -b.basis_;
  const auto kernel = Kernel<6>(stacked);
  TwistSpace result;
  result.basis_ = SpanBasis(a.basis_ * kernel.topRows(a.dim()));
  return result;
}

}  // namespace pocsynth::engine
