// MechanismSummary: what one analysis of a mechanism concludes, in the form a
// catalogue row stores it (catalog/row_codec.h packs it, the reader unpacks
// it into the same type), and whether the default listing shows it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/result_status.h"

namespace pocsynth::engine {

/// The finite-mobility figures beside the finite dof, t, r (design.md
/// section 7).
struct MobilitySummary {
  MobilityClass mobility_class = MobilityClass::kRegular;
  /// First order: the closure-Jacobian kernel at the reference configuration
  /// (instantaneous_dof >= dof; each 0..31, t and r 0..3).
  int instantaneous_dof = 0;
  int instantaneous_t = 0;
  int instantaneous_r = 0;
  int internal_dof = 0;  ///< leg motions with the platform held still, 0..31
  bool pure = false;     ///< the platform motion is a displacement subgroup
  /// False when the finite analysis could not decide (FiniteMobility::
  /// decided): dof, t, r are then the first-order figures.
  bool decided = true;
  /// The closure alone also moves along a motion that breaks a declared
  /// relation, while the declared topology moves (FiniteMobility::
  /// leaves_mode).
  bool leaves_mode = false;
  /// False when no motion keeps the declared relations while the closure
  /// alone moves: the declared topology is rigid, not a type.
  bool keeps_relations = true;
  /// The closure's own finite motion where it differs from the declared
  /// topology's (FiniteMobility::without_relations; each figure in the ranges
  /// above).
  std::optional<MotionFigures> without_relations;

  friend bool operator==(const MobilitySummary&, const MobilitySummary&) = default;
};

/// The numeric screw check's conclusion (NumericResult, EnginesAgree).
struct NumericSummary {
  int dof = 0;  ///< 0..31
  int t = 0;    ///< 0..3
  int r = 0;    ///< 0..3
  bool full_cycle = false;
  bool agrees = false;  ///< POC rules and numeric check agree (finite results)
  NumericStatus status = NumericStatus::kOk;
  /// Both routes decided a finite result of the declared relations
  /// (EnginesComparable); agrees is false where they did not.
  bool compared = false;

  friend bool operator==(const NumericSummary&, const NumericSummary&) = default;
};

/// Largest scheme count stored; larger counts are stored as this.
inline constexpr int kMaxStoredSchemes = 65535;

/// The valid actuation schemes (engine/analysis/actuation.h), as stored.
struct ActuationSummary {
  /// False when the actuation could not be decided (a shaky or singular
  /// reference configuration, an undecided POC result); nothing else is set.
  bool decided = true;
  /// Valid schemes, 0..kMaxStoredSchemes (larger counts saturate).
  int schemes = 0;
  /// The best scheme, PackScheme's form (per leg l, bits 6l..6l+5 = its
  /// driven joints); 0 when there is none.
  std::uint64_t best = 0;
  friend bool operator==(const ActuationSummary&, const ActuationSummary&) = default;
};

/// The kinds of degenerate geometry found (FindDegenerateGeometry), one bit
/// per DegeneracyKind: bit k is kind k.
struct DegeneracySummary {
  std::uint8_t kinds = 0;
  bool any() const { return kinds != 0; }
  friend bool operator==(const DegeneracySummary&, const DegeneracySummary&) = default;
};

/// Why the default listing leaves a row out, in the order the checks run:
/// the first that applies is the reason.
enum class HiddenReason : std::uint8_t {
  kListed,       ///< shown
  /// No motion keeps the declared relations although the closure alone
  /// moves: the declared topology is rigid and the row is no type.
  kRelationsNotKept,
  kRigid,        ///< finite DOF 0
  /// The relations fix no generic geometry (POC status undecided-geometry):
  /// the figures are of a special realisation, verified by nothing.
  kUndecidedGeometry,
  kUndecided,    ///< the finite analysis could not decide
  kNotRegular,   ///< a shaky or singular reference configuration
  kDegenerate,   ///< degenerate geometry (coaxial joints, idle joints, ...)
};
/// "listed", "relations-not-kept", "rigid", "undecided-geometry", "undecided",
/// "not-regular", "degenerate": the view's
/// hidden_reason (NULL for listed) and the JSON's.
const char* HiddenReasonName(HiddenReason reason);

/// One mechanism's analysis as a row stores it: the finite result, the loops,
/// and the parts that ran (numeric check, actuation, degeneracy).
struct MechanismSummary {
  /// The finite result: the local dimension of the configuration space and
  /// the platform's motion along it (eq. (5) and the POC where regular).
  int dof = 0;  ///< 0..31
  int t = 0;    ///< platform translations, 0..3
  int r = 0;    ///< platform rotations, 0..3
  MobilitySummary mobility;
  /// xi_Lj of the loops j = 1..k-1 (eq. 6), each 0..6.
  std::vector<int> loop_xi;
  PocStatus status = PocStatus::kDecided;
  /// Set when the numeric check was run.
  std::optional<NumericSummary> numeric;
  /// Set when the actuation was checked.
  std::optional<ActuationSummary> actuation;
  /// Set when degenerate geometry was looked for (every mobile row: finite
  /// DOF > 0).
  std::optional<DegeneracySummary> degeneracy;

  /// The POC method's count: 6 (k - 1) - sum of xi_Lj, k - 1 = loop_xi.size().
  int overconstraints() const;
  /// Whether the default listing shows this row, and if not, why.
  HiddenReason Listing() const;

  friend bool operator==(const MechanismSummary&, const MechanismSummary&) = default;
};

}  // namespace pocsynth::engine
