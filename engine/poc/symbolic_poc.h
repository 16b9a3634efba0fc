// The symbolic POC route (issue 24): a symmetric mechanism's DOF, POC, loop
// xi and overconstraints from its leg's code (leg_poc_code.h), its leg count
// and its base and platform presets, without realising the mechanism.
//
// Only the end joints of a leg are related to other legs, so a leg is
// described by what of it the end joints see: its pure translations and
// rotation directions, each by its bearings on the end directions, and
// whether its rotations are all about one point (a centre) or where that
// point is. The route places, for each of the k legs, a leg of that code on
// end joints realised once per (k, presets, end relations): its translations
// and rotations on the end directions, its centre (in general position where
// the end joints' own twists allow, or at their meeting point), else the end
// joints' twists and twists in general position. It then runs the POC
// procedure (eqs. 4-6: loop unions, sub-PM intersections, DOF) on those twist
// spaces, as mobility.cc does on the mechanism's own. A mechanism costs the
// lookup of its (k, presets, code) entry: the seed paper's Tables 3-6, one
// entry for every leg of a code.
//
// Where the arrangements relate more of a leg than its end joints, the code
// cannot see it and the result is a named class left to the twist-space
// route (SymbolicStatus).
#pragma once

#include <array>
#include <cstdint>

#include "engine/model/topology.h"
#include "engine/poc/leg_poc_code.h"

namespace pocsynth::engine {

/// Why the codes cannot decide a mechanism; kDecided when they do.
enum class SymbolicStatus : std::uint8_t {
  kDecided,
  kUncodedLeg,       ///< the leg has no code (UncodedReason)
  /// A coplanar arrangement (or concurrent end lines that all lie in one
  /// plane) on an end joint that shares a plane or a point with other joints
  /// of its leg: the arrangement plane may then hold middle joints too.
  kSharedPlane,
  /// A concurrent arrangement with a plane of the leg that the common point
  /// relates across legs (EvaluateSymbolicPoc lists the cases): the
  /// realisation can force points or lines into one.
  kSharedPoint,
  /// Both arrangements parallel and a middle joint whose direction the end
  /// joints fix (EndCode::middle_fixed): the realisation forces those
  /// joints of all legs parallel.
  kForcedAcrossLegs,
  /// The end joints' relations contradict the presets (the mechanism is
  /// then invalid), the presets make end joints of different legs one line,
  /// or the code does not fit the realised end joints (a || b forced by the
  /// arrangements): the realisation decides.
  kEndsUnfit,
};
inline constexpr int kSymbolicStatusCount = 6;
const char* SymbolicStatusName(SymbolicStatus status);

/// The first-order figures of the POC route (AnalyzePoc without the finite
/// analysis), where status is kDecided.
struct SymbolicPoc {
  SymbolicStatus status = SymbolicStatus::kDecided;
  int dof = 0;
  int t = 0;
  int r = 0;
  std::array<std::int8_t, 5> loop_xi_t{};  ///< loops 1..k-1
  std::array<std::int8_t, 5> loop_xi_r{};
  int overconstraints = 0;
  bool decided() const { return status == SymbolicStatus::kDecided; }
};

/// Evaluates k legs of `code` with the presets (the end joints realised with
/// `seed`). Deterministic.
SymbolicPoc EvaluateSymbolicPoc(int legs, ArrangementPreset base, ArrangementPreset platform,
                                const LegPocCode& code, std::uint64_t seed);

}  // namespace pocsynth::engine
