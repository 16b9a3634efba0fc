// The parallel stage of an enumeration: one candidate through the analysis
// sequence (engine::AnalyseMechanism). Pure: same item, same result.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/analysis/mechanism_analysis.h"
#include "engine/analysis/mechanism_summary.h"
#include "engine/model/closed_leg.h"
#include "engine/model/mechanism.h"
#include "engine/model/topology.h"
#include "engine/poc/symbolic_poc.h"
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

/// The enumerator's analysis of each item: engine::AnalyseMechanism's
/// options (numeric check on mobile rows by default, `--verify`).
using engine::AnalysisOptions;

enum class Outcome : std::uint8_t {
  kAnalysed,
  kInvalid,  ///< the presets contradict the legs, or no geometry exists
  kEmpty,    ///< the index holds no candidate
  /// Dropped by the symbolic screen before any realisation: its first-order
  /// POC decided with fewer translations or rotations than the target
  /// (pipeline.h, ScreenUse::kDrop).
  kScreened,
};

struct AnalysedItem {
  WorkItem item;
  Outcome outcome = Outcome::kEmpty;
  /// Hash of the mechanism's full closure (every pair's display code): equal
  /// within a group means the same mechanism.
  std::uint64_t closure_signature = 0;
  /// What the row stores (kAnalysed only).
  engine::MechanismSummary summary;
  /// The screen's decided result, kept for the comparison of
  /// ScreenUse::kCompare; nullptr otherwise.
  const engine::SymbolicPoc* symbolic = nullptr;
};

/// The mechanism of an item: references to its legs in the table (which
/// must outlive it), and its presets; nullopt where the presets contradict
/// the legs.
std::optional<engine::Mechanism> MechanismOf(const WorkItem& item, const LegTable& table);

AnalysedItem AnalyseItem(const WorkItem& item, const LegTable& table,
                         const AnalysisOptions& options);

}  // namespace pocsynth::enumerate
