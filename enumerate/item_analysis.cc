// One candidate: its mechanism, the analysis sequence; errors become outcomes.
#include "enumerate/item_analysis.h"

#include <optional>

#include <oneapi/tbb/parallel_for.h>

#include "engine/error.h"
#include "engine/model/mechanism.h"

namespace pocsynth::enumerate {

namespace {

std::uint64_t ClosureSignature(const engine::Mechanism& mechanism) {
  // FNV-1a over joint types and every pair's display code.
  std::uint64_t hash = 1469598103934665603ULL;
  auto mix = [&hash](std::uint64_t value) {
    hash ^= value;
    hash *= 1099511628211ULL;
  };
  const engine::Closure& closure = mechanism.closure();
  mix(static_cast<std::uint64_t>(mechanism.leg_count()));
  for (int l = 0; l < mechanism.leg_count(); ++l) mix(mechanism.joint_count(l));
  for (int a = 0; a < closure.size(); ++a) {
    mix(static_cast<std::uint64_t>(closure.type(a)));
    for (int b = a + 1; b < closure.size(); ++b) {
      mix(static_cast<std::uint64_t>(closure.DisplayCode(a, b)));
    }
  }
  return hash;
}


}  // namespace

LegTable LegTableOf(const std::vector<GeneratedLeg>& legs) {
  LegTable table;
  const std::size_t n = legs.size();
  // Clause closures only: a mechanism closes them together with its
  // arrangements (Closure::DisjointUnion).
  std::vector<std::optional<engine::ClosedLeg>> closed(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    closed[i].emplace(engine::CloseLegOnce(legs[i].matrix, legs[i].label, legs[i].t, legs[i].r));
  });
  table.legs.reserve(n);
  table.summaries.reserve(n);
  for (auto& leg : closed) {
    table.summaries.push_back(SummaryOf(*leg));
    table.legs.push_back(std::move(*leg));
  }
  return table;
}

std::optional<engine::Mechanism> MechanismOf(const WorkItem& item, const LegTable& table) {
  std::vector<const engine::ClosedLeg*> legs;
  for (int l = 0; l < item.leg_count; ++l) legs.push_back(&table.legs[item.legs[l]]);
  return engine::Mechanism::TryOf(legs, {item.base, {}, "base"}, {item.platform, {}, "platform"});
}

AnalysedItem AnalyseItem(const WorkItem& item, const LegTable& table,
                         const AnalysisOptions& options) {
  AnalysedItem out;
  out.item = item;
  if (item.leg_count == 0) return out;
  // Presets that contradict the legs, and relations that no geometry
  // satisfies, are expected outcomes (a quarter of the 5-joint candidates):
  // values on this path, never formatted messages or exceptions.
  out.outcome = Outcome::kInvalid;
  try {
    const std::optional<engine::Mechanism> mechanism = MechanismOf(item, table);
    if (!mechanism) return out;
    std::optional<engine::MechanismAnalysis> analysis =
        engine::TryAnalyseMechanism(*mechanism, options);
    if (!analysis) return out;
    out.closure_signature = ClosureSignature(*mechanism);
    out.summary = std::move(analysis->summary);
    out.outcome = Outcome::kAnalysed;
  } catch (const InvalidMechanism&) {
    // Only where a later realisation (the numeric check's own seeds) finds
    // no geometry after the POC route's did, or a leg count or size the
    // table never holds.
    out.outcome = Outcome::kInvalid;
  }
  return out;
}

}  // namespace pocsynth::enumerate
