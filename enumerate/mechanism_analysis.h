// The parallel stage of an enumeration: one candidate through the POC engine
// and, where asked, the numeric screw check. Pure: same item, same result.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/closed_leg.h"
#include "engine/mechanism.h"
#include "engine/mobility.h"
#include "engine/screw_check.h"
#include "engine/topology.h"
#include "enumerate/leg_generator.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/work_item.h"

namespace pocsynth::enumerate {

/// The legs of a job, each closed once (engine::ClosedLeg: a mechanism is
/// built from references to them and closes only its arrangements), with
/// their summaries for the sources. Shared read-only by every thread.
struct LegTable {
  std::vector<engine::ClosedLeg> legs;
  std::vector<LegSummary> summaries;
};

/// The table of checked legs: each closed once (engine::CloseLegOnce, in
/// parallel) with the own POC its check found (no leg is analysed again).
LegTable LegTableOf(const std::vector<GeneratedLeg>& legs);

struct AnalysisOptions {
  /// Run the numeric check on every mobile mechanism (DOF > 0) ...
  bool verify_mobile = true;
  /// ... or on every valid one.
  bool verify_all = false;
  /// The finite-mobility analysis of the POC route (always on for results;
  /// off only to measure its cost in the benchmark).
  bool finite_mobility = true;
  /// The actuation schemes, with the numeric check (always on for results;
  /// off only to measure their cost in the benchmark).
  bool actuation = true;
};

enum class Outcome : std::uint8_t {
  kAnalysed,
  kInvalid,  ///< the presets contradict the legs, or no geometry exists
  kEmpty,    ///< the index holds no candidate
};

struct AnalysedItem {
  WorkItem item;
  Outcome outcome = Outcome::kEmpty;
  /// Hash of the mechanism's full closure (every pair's display code): equal
  /// within a group means the same mechanism.
  std::uint64_t closure_signature = 0;
  int dof = 0;
  int t = 0;
  int r = 0;
  int loop_count = 0;
  std::array<std::uint8_t, kMaxLegs - 1> xi{};
  int overconstraints = 0;
  engine::PocStatus status = engine::PocStatus::kDecided;
  /// Finite mobility of the POC route (dof, t, r above are finite).
  engine::MobilityClass mobility_class = engine::MobilityClass::kRegular;
  int instantaneous_dof = 0;
  int instantaneous_t = 0;
  int instantaneous_r = 0;
  int internal_dof = 0;
  bool pure = false;
  bool finite_decided = true;  ///< engine::FiniteMobility::decided
  bool leaves_mode = false;    ///< engine::FiniteMobility::leaves_mode
  bool keeps_relations = true;  ///< engine::FiniteMobility::keeps_relations
  bool numeric_run = false;
  int numeric_dof = 0;
  int numeric_t = 0;
  int numeric_r = 0;
  bool full_cycle = false;
  bool agrees = false;
  bool compared = false;  ///< engine::EnginesComparable
  engine::NumericStatus numeric_status = engine::NumericStatus::kOk;
  /// Actuation, checked with the numeric check (engine/actuation.h) on the
  /// POC route's realisation: decided, the valid schemes and the best one
  /// (engine::PackScheme; 0 when none).
  bool actuation_run = false;
  bool actuation_decided = false;
  int schemes = 0;
  std::uint64_t best_scheme = 0;
};

/// The mechanism of an item: references to its legs in the table (which
/// must outlive it), and its presets.
engine::Mechanism MechanismOf(const WorkItem& item, const LegTable& table);

AnalysedItem AnalyseItem(const WorkItem& item, const LegTable& table,
                         const AnalysisOptions& options);

}  // namespace pocsynth::enumerate
