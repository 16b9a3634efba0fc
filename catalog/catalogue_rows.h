// Row types of the catalogue: what the writer stores and the reader returns.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/result_status.h"
#include "engine/topology.h"

namespace pocsynth::catalog {

/// Largest number of legs of a catalogued mechanism, and of joints per leg.
using engine::kMaxLegs;
using engine::kMaxLegJoints;
/// Largest DOF the packed row holds (5 bits). Non-degenerate legs give at
/// most 6; sum f - sum xi stays below 32 for any 6 legs of 6 joints.
inline constexpr int kMaxDof = 31;

/// The engine's outcomes, stored as they are: a value is the id of its row in
/// the catalogue's poc_statuses, numeric_statuses and mobility_classes tables
/// (static_asserts in row_codec.cc, names checked by tests/catalog).
using engine::MobilityClass;
using engine::NumericStatus;
using engine::PocStatus;

/// The finite-mobility figures beside the finite dof, t, r of a row
/// (design.md section 7).
struct MobilityRow {
  MobilityClass mobility_class = MobilityClass::kRegular;
  /// First order: the closure-Jacobian kernel at the reference configuration
  /// (instantaneous_dof >= dof; each 0..kMaxDof, t and r 0..3).
  int instantaneous_dof = 0;
  int instantaneous_t = 0;
  int instantaneous_r = 0;
  int internal_dof = 0;  ///< leg motions with the platform held still, 0..31
  bool pure = false;     ///< the platform motion is a displacement subgroup
  /// False when the finite analysis could not decide (engine
  /// FiniteMobility::decided): dof, t, r are then the first-order figures.
  bool decided = true;
  /// The result follows the operation mode of the declared relations, which
  /// the mechanism can leave at the reference configuration (engine
  /// FiniteMobility::leaves_mode).
  bool leaves_mode = false;
  /// False when no motion keeps the declared relations: the figures are the
  /// mechanism's motion, not of its declared topology.
  bool keeps_relations = true;

  friend bool operator==(const MobilityRow&, const MobilityRow&) = default;
};

/// The actuation of a mechanism (engine/actuation.h): its valid schemes of
/// driven joints. Absent from a row when it was not checked (numeric check
/// not run: --verify none, or an immobile row).
struct ActuationRow {
  /// False when the actuation could not be decided (a shaky or singular
  /// reference configuration, an undecided POC result); nothing else is set.
  bool decided = true;
  /// Valid schemes, 0..kMaxStoredSchemes (larger counts are stored as that).
  int schemes = 0;
  /// The best scheme, engine::PackScheme's form (per leg l, bits 6l..6l+5
  /// = its driven joints); 0 when there is none.
  std::uint64_t best = 0;
  friend bool operator==(const ActuationRow&, const ActuationRow&) = default;
};
inline constexpr int kMaxStoredSchemes = 65535;

/// State of an enumeration run (runs.status).
enum class RunStatus : std::uint8_t { kRunning, kFinished, kFailed, kInterrupted };
/// "running", "finished", "failed", "interrupted".
const char* RunStatusName(RunStatus status);
/// Inverse of RunStatusName; nullopt for an unknown name.
std::optional<RunStatus> RunStatusFromName(std::string_view name);

/// One distinct leg (table legs).
struct LegRow {
  std::int64_t id = 0;  ///< assigned by the catalogue; ignored by AddLeg
  int joints = 0;       ///< 1..kMaxLegJoints
  /// Closed ordered topology matrix as compact JSON, "[[8,1],[1,9]]": the
  /// leg's identity (legs are deduplicated by this exact text).
  std::string matrix;
  std::string chain;  ///< canonical chain notation, "R||R||R||P"
  int t = 0;          ///< the leg's own POC: translations 0..3
  int r = 0;          ///< rotations 0..3
  /// Every relation survives the leg's own motion (design.md section 3).
  bool leg_invariant = true;

  friend bool operator==(const LegRow&, const LegRow&) = default;
};

/// Result of the numeric screw check of one mechanism.
struct NumericRow {
  int dof = 0;  ///< 0..kMaxDof
  int t = 0;    ///< 0..3
  int r = 0;    ///< 0..3
  bool full_cycle = false;
  bool agrees = false;  ///< POC rules and numeric check agree (finite results)
  NumericStatus status = NumericStatus::kOk;
  /// Both routes decided a finite result of the declared relations
  /// (engine::EnginesComparable); agrees is false where they did not.
  bool compared = false;

  friend bool operator==(const NumericRow&, const NumericRow&) = default;
};

/// One mechanism (table mechanisms): k legs, arrangements and results.
struct MechanismRow {
  std::int64_t id = 0;  ///< assigned by the writer; ignored by AddMechanism
  /// Leg ids (LegRow::id), leg 1 first; k = legs.size(), 1..kMaxLegs.
  std::vector<std::int64_t> legs;
  /// A preset (kMatrix is not storable).
  engine::ArrangementPreset base = engine::ArrangementPreset::kGeneral;
  engine::ArrangementPreset platform = engine::ArrangementPreset::kGeneral;
  /// The finite result: the local dimension of the configuration space and
  /// the platform's motion along it (eq. (5) and the POC where regular).
  int dof = 0;  ///< 0..kMaxDof
  int t = 0;    ///< platform translations, 0..3
  int r = 0;    ///< platform rotations, 0..3
  MobilityRow mobility;
  /// xi_Lj of the loops j = 1..k-1 (eq. 6), each 0..6.
  std::vector<int> loop_xi;
  PocStatus status = PocStatus::kDecided;
  /// Set when the numeric check was run.
  std::optional<NumericRow> numeric;
  /// Set when the actuation was checked (with the numeric check).
  std::optional<ActuationRow> actuation;
  /// Total joints of the legs: computed by the writer from the legs (the
  /// value given is ignored), filled by the reader.
  int joints = 0;

  int leg_count() const { return static_cast<int>(legs.size()); }
  /// The POC method's count: 6 (k - 1) - sum of xi_Lj.
  int overconstraints() const;

  friend bool operator==(const MechanismRow&, const MechanismRow&) = default;
};

/// A mechanism as the reader returns it, with its legs and readable text.
struct CatalogueEntry {
  MechanismRow mechanism;
  std::string label;     ///< "<t>T<r>R" of the POC rules, "0" when immobile
  std::string notation;  ///< "3-R||R||R||P, base coplanar" (see notation.h)
  /// The notation as `query` prints it, "3-R||R||C, base coplanar"
  /// (DisplayNotation: U, S, C where they apply).
  std::string display_notation;
  std::vector<LegRow> legs;  ///< the k legs, leg 1 first (repeats included)
};

enum class Order {
  /// Simplest first, the designs a designer would try first on top: fewest
  /// joints in total, then fewest legs (both read from the query index),
  /// then fewest prismatic joints (revolute joints are the cheaper, stiffer
  /// and more often base-actuated ones), then fewest overconstraints (fewer
  /// tolerances the assembly depends on), then rows whose numeric check
  /// agrees and is full-cycle, then general base, then general platform
  /// (fewer special conditions to build), then id.
  kSimplestFirst,
  /// By id: the generation order, deterministic for a given run.
  kId,
};

/// Which mechanisms a query returns; every field left empty matches all.
struct Filter {
  std::optional<int> t;     ///< platform translations (POC rules)
  std::optional<int> r;     ///< platform rotations
  std::optional<int> dof;
  std::optional<int> legs;  ///< leg count k
  /// At most this many overconstraints, 6 (k - 1) - sum xi_Lj.
  std::optional<int> max_overconstraints;
  /// Every leg has at most this many joints / prismatic joints.
  std::optional<int> max_leg_joints;
  std::optional<int> max_leg_prismatic;
  /// Every leg's joint letters, base to platform, are these ("RRPRR"; see
  /// NormalizeLegType).
  std::optional<std::string> leg_type;
  std::optional<engine::ArrangementPreset> base;      ///< a preset, not kMatrix
  std::optional<engine::ArrangementPreset> platform;  ///< a preset, not kMatrix
  /// Only rows with a finite DOF > 0.
  bool mobile_only = false;
  /// Only rows whose reference configuration is regular (mobility class) and
  /// whose finite mobility was decided.
  bool regular_only = false;
  /// Only rows whose platform motion is a displacement subgroup.
  bool pure_only = false;
  /// Only rows with a valid actuation scheme ...
  bool actuated_any = false;
  /// ... whose best drives first joints only (motors on the base; a leg may
  /// have none where the DOF is below the leg count).
  bool actuated_base = false;
  /// Only rows free of degenerate geometry (engine::FindDegenerateGeometry,
  /// computed from the stored legs and presets while reading: no column
  /// holds it).
  bool hide_degenerate = false;
  std::optional<std::int64_t> limit;
  Order order = Order::kSimplestFirst;
};

/// "RRPRR" from a designer's letters: upper case, C as RP, U as RR, S as
/// RRR; whitespace and '-' ignored. Throws Error naming a letter that is not
/// R, P, C, U or S.
std::string NormalizeLegType(std::string_view letters);

/// One type of mechanism: rows with the same legs (equal closed leg
/// matrices) up to leg order and the same DOF, motion and POC status, which
/// differ only by their arrangement presets (`3-R||R||R, platform parallel`
/// and its variant with coaxial platform joints). Its first row in the
/// query's order and how many rows of the query it has.
struct TypeEntry {
  CatalogueEntry representative;
  std::int64_t count = 0;
};

/// One enumeration run (table runs).
struct RunInfo {
  std::int64_t id = 0;
  std::string parameters;  ///< JSON text
  std::string program_version;
  std::string started_at;  ///< ISO 8601 UTC, "2025-01-31T12:00:00.000Z"
  std::optional<std::string> finished_at;
  std::int64_t resume_point = 0;  ///< generation items fully written
  RunStatus status = RunStatus::kRunning;
};

/// Number of mechanisms with one platform motion.
struct LabelCount {
  int t = 0;
  int r = 0;
  std::string label;
  std::int64_t count = 0;

  friend bool operator==(const LabelCount&, const LabelCount&) = default;
};

/// How CatalogueWriter opens a catalogue.
struct WriterOptions {
  /// The run's parameters as JSON text; a resumed run must give the same
  /// (compared after JSON minification).
  std::string parameters = "{}";
  std::string program_version;
  /// Continue the catalogue's run instead of refusing a catalogue that
  /// holds one.
  bool resume = false;
};

}  // namespace pocsynth::catalog
