// Linear subspaces of R^3 (directions of translation or of rotation axes)
// with the sum and intersection that Tables 3-6 of the seed paper encode.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace pocsynth::engine {

/// Singular values below this (relative to 1 for unit spanning vectors) are
/// zero. Generic realisations keep unrelated directions at least 1e-3 apart
/// (kGenericAngleTolerance), so genuine ranks sit many orders above it.
inline constexpr double kSubspaceTolerance = 1e-8;

/// At most three basis vectors: fixed-capacity storage, no heap allocation.
using Basis3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;

class Subspace3 {
 public:
  Subspace3() : basis_(3, 0) {}
  /// Span of the columns of `vectors`.
  static Subspace3 Span(const Eigen::Matrix3Xd& vectors);
  static Subspace3 Span(const std::vector<Eigen::Vector3d>& vectors);
  /// Span of the columns of a 3-row expression of at most 12 columns,
  /// without a heap copy.
  template <typename Derived>
  static Subspace3 SpanOfColumns(const Eigen::MatrixBase<Derived>& vectors) {
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> columns = vectors;
    return SpanOf(columns);
  }
  static Subspace3 Full();

  int dim() const { return static_cast<int>(basis_.cols()); }
  /// Orthonormal basis, 3 x dim.
  const Basis3& basis() const { return basis_; }
  bool Contains(const Eigen::Vector3d& v) const;
  /// Unit normal of a plane (dim 2 only).
  Eigen::Vector3d Normal() const;

  /// Union of outputs (Tables 5-6): the span of both.
  static Subspace3 Sum(const Subspace3& a, const Subspace3& b);
  /// Intersection of outputs (Tables 3-4, with the errata of design.md).
  static Subspace3 Intersect(const Subspace3& a, const Subspace3& b);

 private:
  template <typename Columns>
  static Subspace3 SpanOf(Columns& columns);

  Basis3 basis_;
};

}  // namespace pocsynth::engine
