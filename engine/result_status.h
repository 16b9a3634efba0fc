// The status enums of the analyses' results (tier-3 outcomes), in a header of
// their own so that the catalogue stores them without the analysis code. The
// values are stored: catalog/row_codec.cc ties each to its schema table id.
#pragma once

#include <cstdint>

namespace pocsynth::engine {

/// Whether the POC rules decided the result (tier-3 outcome, never an
/// exception).
enum class PocStatus : std::uint8_t {
  kDecided = 0,
  /// A leg has fewer independent outputs than joints (its joints are not
  /// independent; the DOF counts the idle motion).
  kDegenerateLeg = 1,
  /// No realisation of the relations avoided every relation the closure does
  /// not state: the relations leave a choice (e.g. X _|_ A, B and Y _|_ A, B
  /// with nothing saying whether A || B or X || Y) and the result depends on
  /// it.
  kUndecidedGeometry = 2,
};

/// Outcome of the numeric screw check (tier-3 data, never an exception).
enum class NumericStatus : std::uint8_t {
  kOk = 0,
  /// Every realisation tried had a singular-value gap below the minimum.
  kAmbiguousRank = 1,
  /// No generic realisation: every sample showed a relation between two axes
  /// that the closure does not imply (`detail` names it). The numbers are
  /// those of the last sample, for diagnosis only.
  kNoGeometry = 2,
  /// The finite-motion walk could not be completed at any step size (Newton
  /// did not converge, strayed from the kernel direction, or the rank at the
  /// walked pose stayed ambiguous); the reference-pose results stand,
  /// `full_cycle` is false.
  kWalkFailed = 3,
};

/// How the reference configuration q0 sits in the configuration space V.
enum class MobilityClass : std::uint8_t {
  /// The instantaneous analysis equals the finite one: V is smooth at q0 with
  /// the closure kernel as its tangent space.
  kRegular = 0,
  /// The instantaneous DOF exceeds the finite DOF at the regular
  /// configurations too (an infinitesimally mobile structure, or a motion
  /// whose closure Jacobian is rank-deficient all along it).
  kShaky = 1,
  /// q0 is a singularity of V: nearby configurations of the motion have a
  /// smaller instantaneous DOF than q0.
  kSingular = 2,
};

/// A finite motion's figures: its DOF, platform translations and rotations
/// (the closure's own motion beside the declared topology's, FiniteMobility::
/// without_relations and MobilitySummary::without_relations).
struct MotionFigures {
  int dof = 0;
  int t = 0;
  int r = 0;
  friend bool operator==(const MotionFigures&, const MotionFigures&) = default;
};

}  // namespace pocsynth::engine
