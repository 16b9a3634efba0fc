// Subspaces of R^3 by column-pivoted Gram-Schmidt: at most three basis
// vectors, so no decomposition object and no heap allocation is needed.
#include "engine/numeric/subspace.h"

#include <Eigen/Geometry>

namespace pocsynth::engine {

namespace {

// Inputs up to this many vectors are copied to the stack; more (a long list
// of joint directions) go to the heap.
constexpr int kStackColumns = 36;
using StackColumns = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kStackColumns>;

}  // namespace

// Column-pivoted Gram-Schmidt, which decides the rank exactly as a
// column-pivoted QR with the absolute cut kSubspaceTolerance does: the k-th
// pivot is the largest norm left after projecting out the first k - 1, and
// the rank is the number of pivots above the cut. `columns` is overwritten.
template <typename Columns>
Subspace3 Subspace3::SpanOf(Columns& columns) {
  Subspace3 result;
  const Eigen::Index n = columns.cols();
  int rank = 0;
  Eigen::Vector3d basis[3];
  while (rank < 3) {
    Eigen::Index pivot = -1;
    double best = kSubspaceTolerance;
    for (Eigen::Index c = 0; c < n; ++c) {
      const double norm = columns.col(c).norm();
      if (norm > best) best = norm, pivot = c;
    }
    if (pivot < 0) break;
    const Eigen::Vector3d q = columns.col(pivot) / best;
    basis[rank++] = q;
    for (Eigen::Index c = 0; c < n; ++c) columns.col(c) -= q.dot(columns.col(c)) * q;
  }
  result.basis_.resize(3, rank);
  for (int i = 0; i < rank; ++i) result.basis_.col(i) = basis[i];
  return result;
}

template Subspace3 Subspace3::SpanOf(Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>&);

Subspace3 Subspace3::Span(const Eigen::Matrix3Xd& vectors) {
  if (vectors.cols() <= kStackColumns) {
    StackColumns columns = vectors;
    return SpanOf(columns);
  }
  Eigen::Matrix3Xd columns = vectors;
  return SpanOf(columns);
}

Subspace3 Subspace3::Span(const std::vector<Eigen::Vector3d>& vectors) {
  const auto n = static_cast<Eigen::Index>(vectors.size());
  if (n <= kStackColumns) {
    StackColumns columns(3, n);
    for (Eigen::Index i = 0; i < n; ++i) columns.col(i) = vectors[i];
    return SpanOf(columns);
  }
  Eigen::Matrix3Xd columns(3, n);
  for (Eigen::Index i = 0; i < n; ++i) columns.col(i) = vectors[i];
  return SpanOf(columns);
}

Subspace3 Subspace3::Full() {
  Subspace3 result;
  result.basis_ = Eigen::Matrix3d::Identity();
  return result;
}

bool Subspace3::Contains(const Eigen::Vector3d& v) const {
  const Eigen::Vector3d rest = v - basis_ * (basis_.transpose() * v);
  return rest.norm() <= kSubspaceTolerance * std::max(1.0, v.norm()) * 1e2;
}

Eigen::Vector3d Subspace3::Normal() const {
  return basis_.col(0).cross(basis_.col(1)).normalized();
}

Subspace3 Subspace3::Sum(const Subspace3& a, const Subspace3& b) {
  StackColumns m(3, a.dim() + b.dim());
  m << a.basis_, b.basis_;
  return SpanOf(m);
}

Subspace3 Subspace3::Intersect(const Subspace3& a, const Subspace3& b) {
  // A ∩ B = (A⊥ + B⊥)⊥.
  auto complement = [](const Subspace3& s) {
    StackColumns projector = Eigen::Matrix3d::Identity() - s.basis_ * s.basis_.transpose();
    return SpanOf(projector);
  };
  return complement(Sum(complement(a), complement(b)));
}

}  // namespace pocsynth::engine
