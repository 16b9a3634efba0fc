// Linear spaces of platform twists [omega; v] (Plücker, angular part on top)
// at the common base point O' (the base-frame origin): the union and
// intersection of POC sets once derived translations are written out.
#pragma once

#include <Eigen/Core>

#include "engine/numeric/subspace.h"

namespace pocsynth::engine {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// At most six basis vectors: fixed-capacity storage, no heap allocation.
using TwistBasis = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

/// Relative singular-value cut for twist spaces built from a generic
/// realisation at unit scale: genuine singular values stay above ~1e-4
/// (kGenericDistance), round-off is ~1e-15; 1e-9 sits between with margin.
inline constexpr double kTwistTolerance = 1e-9;

class TwistSpace {
 public:
  TwistSpace() : basis_(6, 0) {}
  static TwistSpace Span(const Matrix6X& twists);

  int dim() const { return static_cast<int>(basis_.cols()); }
  const TwistBasis& basis() const { return basis_; }
  /// Directions of the rotation axes: the span of the angular parts.
  Subspace3 Rotations() const;
  /// The pure translations it contains.
  Subspace3 Translations() const;
  /// xi_r and xi_t of the space (dim = xi_t + xi_r).
  int xi_r() const { return Rotations().dim(); }
  int xi_t() const { return dim() - xi_r(); }

  static TwistSpace Sum(const TwistSpace& a, const TwistSpace& b);
  static TwistSpace Intersect(const TwistSpace& a, const TwistSpace& b);

 private:
  TwistBasis basis_;  // orthonormal columns
};

}  // namespace pocsynth::engine
