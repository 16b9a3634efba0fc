// Twist spaces through the SVD; sizes are at most 6 x 12.
#include "engine/twist_space.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace pocsynth::engine {

namespace {

// Eigen's decompositions cut pivots at threshold x max pivot; this gives the
// threshold for an absolute cut (at most 1: all-tiny input has rank 0).
double RelativeCut(double absolute, double max_pivot) {
  return max_pivot > absolute ? absolute / max_pivot : 1.0;
}

// Orthonormal null space of a unit-scale matrix, by full-pivot LU with the
// absolute cut kTwistTolerance.
Eigen::MatrixXd Kernel(const Eigen::MatrixXd& m) {
  if (m.cols() == 0) return Eigen::MatrixXd(0, 0);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  lu.setThreshold(RelativeCut(kTwistTolerance, lu.maxPivot()));
  if (lu.rank() == m.cols()) return Eigen::MatrixXd(m.cols(), 0);
  // LU's kernel vectors have arbitrary scale; make them orthonormal so that
  // the absolute cuts downstream see unit-scale vectors.
  const Eigen::MatrixXd kernel = lu.kernel();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(kernel);
  return qr.householderQ() * Eigen::MatrixXd::Identity(kernel.rows(), kernel.cols());
}

}  // namespace

TwistSpace TwistSpace::Span(const Matrix6X& twists) {
  // Column-pivoted QR reveals the rank of these small, generic, unit-scale
  // matrices as reliably as the SVD (genuine pivots stay above ~1e-4, round-
  // off near 1e-15) at a fraction of the cost; Q's leading columns are an
  // orthonormal basis of the span.
  TwistSpace result;
  if (twists.cols() == 0) return result;
  const double scale = std::max(1.0, twists.colwise().norm().maxCoeff());
  Eigen::ColPivHouseholderQR<Matrix6X> qr(twists);
  qr.setThreshold(RelativeCut(kTwistTolerance * scale, qr.maxPivot()));
  const Eigen::Index rank = qr.rank();
  // As in Subspace3::Span: an empty block makes Eigen offset a null pointer.
  if (rank == 0) return result;
  result.basis_ = (qr.householderQ() * Eigen::Matrix<double, 6, Eigen::Dynamic>::Identity(6, rank));
  return result;
}

Subspace3 TwistSpace::Rotations() const {
  return Subspace3::Span(Eigen::Matrix3Xd(basis_.topRows<3>()));
}

Subspace3 TwistSpace::Translations() const {
  // Combinations with zero angular part: the kernel of the angular block.
  if (dim() == 0) return {};
  const Eigen::MatrixXd kernel = Kernel(basis_.topRows<3>());
  return Subspace3::Span(Eigen::Matrix3Xd(basis_.bottomRows<3>() * kernel));
}

TwistSpace TwistSpace::Sum(const TwistSpace& a, const TwistSpace& b) {
  Matrix6X both(6, a.dim() + b.dim());
  both << a.basis_, b.basis_;
  return Span(both);
}

TwistSpace TwistSpace::Intersect(const TwistSpace& a, const TwistSpace& b) {
  // x = A p = B q  <=>  [A -B] [p; q] = 0.
  if (a.dim() == 0 || b.dim() == 0) return {};
  Eigen::MatrixXd stacked(6, a.dim() + b.dim());
  stacked << a.basis_, -b.basis_;
  const Eigen::MatrixXd kernel = Kernel(stacked);
  return Span(Matrix6X(a.basis_ * kernel.topRows(a.dim())));
}

}  // namespace pocsynth::engine
