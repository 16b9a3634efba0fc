// Row types of the catalogue: what the writer stores and the reader returns.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/analysis/mechanism_summary.h"
#include "engine/model/topology.h"
#include "engine/result_status.h"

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

/// The parts of a row's analysis, engine::MechanismSummary's (one type,
/// written by the codec and read back into the same).
using MobilityRow = engine::MobilitySummary;
using ActuationRow = engine::ActuationSummary;
using NumericRow = engine::NumericSummary;
using DegeneracyRow = engine::DegeneracySummary;
using engine::kMaxStoredSchemes;

/// State of an enumeration run (runs.status).
enum class RunStatus : std::uint8_t { kRunning, kFinished, kFailed, kInterrupted };
/// "running", "finished", "failed", "interrupted".
const char* RunStatusName(RunStatus status);
/// Inverse of RunStatusName; nullopt for an unknown name.
std::optional<RunStatus> RunStatusFromName(std::string_view name);

/// One distinct leg (table legs).
/// A closed leg matrix in the form legs.matrix stores it (compact JSON,
/// "[[8,1],[1,9]]"): the one writer of that text, for rows and for lookups.
std::string LegMatrixText(const std::vector<std::vector<int>>& matrix);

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

/// One mechanism (table mechanisms): k legs, arrangements, and its analysis
/// (the engine's summary, as AnalyseMechanism filled it).
struct MechanismRow : engine::MechanismSummary {
  std::int64_t id = 0;  ///< assigned by the writer; ignored by AddMechanism
  /// Leg ids (LegRow::id), leg 1 first; k = legs.size(), 1..kMaxLegs.
  std::vector<std::int64_t> legs;
  /// A preset (kMatrix is not storable).
  engine::ArrangementPreset base = engine::ArrangementPreset::kGeneral;
  engine::ArrangementPreset platform = engine::ArrangementPreset::kGeneral;
  /// Total joints of the legs: computed by the writer from the legs (the
  /// value given is ignored), filled by the reader.
  int joints = 0;

  int leg_count() const { return static_cast<int>(legs.size()); }
  engine::MechanismSummary& summary() { return *this; }
  const engine::MechanismSummary& summary() const { return *this; }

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
  /// Every leg is this one: its closed relation matrix as legs.matrix holds
  /// it (query --name: the legs of a literature mechanism).
  std::optional<std::string> leg_matrix;
  std::optional<engine::ArrangementPreset> base;      ///< a preset, not kMatrix
  std::optional<engine::ArrangementPreset> platform;  ///< a preset, not kMatrix
  /// Only the rows of the default listing (engine::MechanismSummary::Listing,
  /// the view column listed): mobile (finite DOF > 0), decided, regular, free
  /// of degenerate geometry. Decided when the row was written: one SQL term.
  bool listed_only = false;
  /// Only rows whose platform motion is a displacement subgroup.
  bool pure_only = false;
  /// Only rows with a valid actuation scheme ...
  bool actuated_any = false;
  /// ... whose best drives first joints only (motors on the base; a leg may
  /// have none where the DOF is below the leg count).
  bool actuated_base = false;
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
