// The validity predicate of generated legs: closed, consistent, keepable
// (leg_keeping.h), non-degenerate and canonical, in stages the
// search (leg_generator.cc) can stop between.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/model/closure.h"
#include "engine/model/leg_closure.h"
#include "engine/model/topology.h"

namespace pocsynth::enumerate {

/// Why a matrix is, or is not, a generated leg: the first check that fails
/// (roughly in this order; the costly geometric checks come last).
enum class LegStatus : std::uint8_t {
  kValid,
  kMalformed,     ///< not 1..6 joints, a code out of range, not symmetric
  kInconsistent,  ///< the closure contradicts itself or admits no geometry
  kNotClosed,     ///< its closure shows a different matrix
  kNotKeepable,   ///< a non-neighbour relation is lost when the leg moves
  kAmbiguous,     ///< no generic realisation: the closure misses a relation
                  ///< that all its geometries share
  kDegenerate,    ///< leg rank below the joint count
  kNotCanonical,  ///< the same geometry has another matrix, which is the one
                  ///< emitted: a class the other relations imply (a vacuous
                  ///< coplanar class is one), or a lone intersection written
                  ///< # where the * form is also closed
};
const char* LegStatusName(LegStatus status);

struct LegCheck {
  LegStatus status = LegStatus::kValid;
  bool leg_invariant = true;  ///< meaningful when status is kValid
  /// The leg's own POC (its twist space at the POC engine's realisation:
  /// AnalyzePoc of the leg alone), meaningful when status is kValid.
  int t = 0;
  int r = 0;
  std::string detail;         ///< one line: what failed
};

/// The validity predicate shared by the generator and its tests: `matrix`
/// is closed, consistent, every non-neighbour relation keepable, generic,
/// non-degenerate (rank from AnalyzePoc's leg POC space) and canonical.
/// Never throws; bad input is kMalformed.
LegCheck CheckLeg(const engine::TopologyMatrix& matrix);

/// A common-point or coplanar class of the closed `matrix` that its other
/// relations imply although the closure does not derive it (kNotCanonical:
/// the matrix without it is the same leg), as text; empty when none. The
/// invariance rules judge each relation on its own, so such a class can be
/// kept by implication without passing its own rule.
std::string ImpliedClass(const engine::TopologyMatrix& matrix);

/// CheckLeg(matrix).status == kValid; `leg_invariant` (if given) receives
/// whether the leg keeps its relations under its own motion.
bool IsValidLeg(const engine::TopologyMatrix& matrix, bool* leg_invariant = nullptr);

namespace leg_validity {

struct Evaluation {
  LegCheck check;
  bool extendable = false;  // some longer leg may have this as its first joints
  // The closure of the matrix, once it closed to itself (the search extends
  // and emits from it instead of closing the matrix again).
  std::optional<engine::Closure> closure;
};

// The checks of CheckLeg, with `extendable` for the search (leg_check.cc).
Evaluation Evaluate(const engine::TopologyMatrix& matrix, bool need_extendable);

}  // namespace leg_validity
}  // namespace pocsynth::enumerate
