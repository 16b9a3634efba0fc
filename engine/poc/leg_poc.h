// POC of one leg by the seed paper's leg procedure: recognise planar (G2, G3)
// and spherical (S2, S3) sub-chains (Table 2), OR their supplemented POC
// matrices (eq. 13), then process rotations that add no new direction
// (rule ④ of the leg procedure, generalised).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/closure.h"
#include "engine/numeric/twist_space.h"
#include "engine/numeric/subspace.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

enum class SubChainKind : std::uint8_t { kG2, kG3, kS2, kS3, kJoint };
const char* SubChainName(SubChainKind kind);

struct SubChain {
  SubChainKind kind = SubChainKind::kJoint;
  int first = 0;   ///< 0-based joint index in the leg
  int length = 1;
};

/// The paper's 2 x f POC matrix (eq. 9): row t, row r; column i is joint i.
struct PocMatrix {
  std::vector<int> t;
  std::vector<int> r;
  int XiT() const;
  int XiR() const;
};

struct LegPoc {
  std::vector<SubChain> subchains;
  PocMatrix initial;  ///< M_L^0, the OR of the supplemented matrices
  PocMatrix matrix;   ///< M_L after rule ④, as the paper prints it
  Subspace3 translations;  ///< independent translations (generic pose)
  Subspace3 rotations;     ///< rotation axis directions
  /// The leg's POC set at the base point O' with its derived translations
  /// written out: the independent translations plus, for each independent
  /// rotation, the rotation about that joint's axis (which moves O' by
  /// p x u). Its dimension is xi_t + xi_r.
  TwistSpace space;
  int xi_t() const { return translations.dim(); }
  int xi_r() const { return rotations.dim(); }
  /// True when the leg has fewer independent outputs than joints.
  bool degenerate = false;
};

/// Leg POC of the `f` joints starting at global index `offset` of `closure`,
/// evaluated on the generic axes `axes` (indexed like the closure).
///
/// Rule ④, generalised: a revolute joint whose axis direction u_j is already
/// spanned by earlier rotations u_k (u_j = sum a_k u_k) adds no rotation but
/// the translation p_j x u_j - sum a_k p_k x u_k (two parallel axes: a
/// translation normal to their plane, the paper's G2; more than three
/// rotations: the paper's rule ④a).
LegPoc ComputeLegPoc(const Closure& closure, int offset, int f, const std::vector<Axis>& axes);

/// Step ① of the leg procedure on its own: the sub-chains, left to right,
/// planar before spherical at each position.
std::vector<SubChain> RecogniseSubChains(const Closure& closure, int offset, int f);

}  // namespace pocsynth::engine
