// Subspaces of R^3 through the SVD: tiny matrices, so exactness beats speed.
#include "engine/subspace.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace pocsynth::engine {

Subspace3 Subspace3::Span(const Eigen::Matrix3Xd& vectors) {
  Subspace3 result;
  if (vectors.cols() == 0) return result;
  // Column-pivoted QR: rank-revealing for these unit-scale generic vectors
  // and much cheaper than an SVD; Q's leading columns are orthonormal.
  Eigen::ColPivHouseholderQR<Eigen::Matrix3Xd> qr(vectors);
  // An absolute cut, as a fraction of the largest pivot (1: all tiny, rank 0).
  qr.setThreshold(qr.maxPivot() > kSubspaceTolerance ? kSubspaceTolerance / qr.maxPivot() : 1.0);
  const Eigen::Index rank = qr.rank();
  // Q times an empty block makes Eigen offset a null pointer (UB): rank 0 is
  // the empty basis already.
  if (rank == 0) return result;
  result.basis_ = qr.householderQ() * Eigen::Matrix<double, 3, Eigen::Dynamic>::Identity(3, rank);
  return result;
}

Subspace3 Subspace3::Span(const std::vector<Eigen::Vector3d>& vectors) {
  Eigen::Matrix3Xd m(3, vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) m.col(i) = vectors[i];
  return Span(m);
}

Subspace3 Subspace3::Full() { return Span(Eigen::Matrix3d::Identity()); }

bool Subspace3::Contains(const Eigen::Vector3d& v) const {
  const Eigen::Vector3d rest = v - basis_ * (basis_.transpose() * v);
  return rest.norm() <= kSubspaceTolerance * std::max(1.0, v.norm()) * 1e2;
}

Eigen::Vector3d Subspace3::Normal() const {
  return basis_.col(0).cross(basis_.col(1)).normalized();
}

Subspace3 Subspace3::Sum(const Subspace3& a, const Subspace3& b) {
  Eigen::Matrix3Xd m(3, a.dim() + b.dim());
  m << a.basis_, b.basis_;
  return Span(m);
}

Subspace3 Subspace3::Intersect(const Subspace3& a, const Subspace3& b) {
  // A ∩ B = (A⊥ + B⊥)⊥.
  auto complement = [](const Subspace3& s) {
    const Eigen::Matrix3d projector =
        Eigen::Matrix3d::Identity() - s.basis_ * s.basis_.transpose();
    return Span(Eigen::Matrix3Xd(projector));
  };
  return complement(Sum(complement(a), complement(b)));
}

}  // namespace pocsynth::engine
