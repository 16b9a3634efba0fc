// AnalyseMechanism: the one analysis sequence of a mechanism (realisation,
// POC rules with finite mobility, numeric check, actuation, degenerate
// geometry) and its summary, used by the enumerator and every command.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/analysis/mechanism_summary.h"
#include "engine/model/mechanism.h"
#include "engine/analysis/actuation.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "engine/analysis/degenerate_geometry.h"
#include "engine/analysis/realisation_vote.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// When a part of the analysis runs.
enum class RunWhen : std::uint8_t {
  kNever,
  /// The numeric check: mobile at first order (instantaneous DOF > 0, a
  /// shaky structure included). Degenerate geometry: finite DOF > 0.
  kIfMobile,
  kAlways,
};

struct AnalysisOptions {
  /// Name the POC's output directions for a person (a report), or leave them
  /// unnamed (an enumeration stores t and r only).
  bool name_directions = false;
  /// The finite-mobility analysis of the POC route: always on for results;
  /// off only where the benchmark measures its cost.
  bool finite_mobility = true;
  RunWhen numeric_check = RunWhen::kIfMobile;
  /// The actuation schemes run with the numeric check (kIfMobile: where it
  /// ran), kAlways, or kNever (the benchmark's cost split).
  RunWhen actuation = RunWhen::kIfMobile;
  /// Valid schemes kept in `schemes` (every candidate is counted anyway).
  int listed_schemes = 1;
  RunWhen degeneracy = RunWhen::kIfMobile;
  /// The first realisation of each route: the POC route's, and the numeric
  /// check's (tests vary them to show a result does not depend on them).
  std::uint64_t poc_seed = kDefaultPocSeed;
  std::uint64_t numeric_seed = kDefaultNumericSeed;
  /// Decide doubtful results by a vote over realisations (NeedsVote); off
  /// only where a test or benchmark measures the single realisation.
  bool vote = true;
};

/// Everything one analysis found: the parts a report prints, and the summary
/// a catalogue row stores (filled from them, never copied field by field
/// elsewhere).
struct MechanismAnalysis {
  /// Relations the legs and arrangements force together, added to the
  /// closure before the analysis (AddForcedRelations; their texts).
  std::vector<std::string> forced_relations;
  /// The POC route's realisation: at `poc_seed`, or the vote's kept one.
  Realisation geometry;
  PocResult poc;
  std::optional<NumericResult> numeric;
  /// How each route's result was decided (samples 1: on its first
  /// realisation, no vote ran).
  RealisationVote poc_vote;
  RealisationVote numeric_vote;
  std::optional<ActuationSchemes> schemes;
  std::optional<DegenerateGeometry> degenerate;
  MechanismSummary summary;
};

/// Runs the sequence on `mechanism`, with the relations its legs and
/// arrangements force added to its closure. Throws InvalidMechanism when no
/// geometry realises its relations.
MechanismAnalysis AnalyseMechanism(const Mechanism& mechanism, const AnalysisOptions& options);
/// The same where no geometry realising the relations is an expected outcome
/// (an enumeration): nullopt, with the message in `why` if given. Throws
/// InvalidMechanism only where a later realisation (the numeric check's own
/// seeds) finds none after the POC route's did.
std::optional<MechanismAnalysis> TryAnalyseMechanism(const Mechanism& mechanism,
                                                     const AnalysisOptions& options,
                                                     std::string* why = nullptr);

/// The summary of given parts (the stored form: scheme counts saturate at
/// kMaxStoredSchemes).
MechanismSummary SummaryOf(const PocResult& poc, const NumericResult* numeric,
                           const ActuationSchemes* schemes, const DegenerateGeometry* degenerate);

/// The parts of a summary, in the order a comparison checks them.
enum class SummaryPart : std::uint8_t {
  kPoc,         ///< dof, t, r, loops, status and the finite-mobility figures
  kNumeric,     ///< the numeric check
  kActuation,   ///< the scheme count and the best scheme ("actuation")
  kDegeneracy,  ///< the degenerate geometry found
};
/// "POC result", "numeric check", "actuation", "degenerate geometry".
const char* SummaryPartName(SummaryPart part);

/// The first part in which a fresh analysis does not reproduce a stored
/// summary; nullopt when it does. The POC part is always compared, the others
/// where both summaries have them.
std::optional<SummaryPart> FirstDifference(const MechanismSummary& fresh,
                                           const MechanismSummary& stored);

}  // namespace pocsynth::engine
