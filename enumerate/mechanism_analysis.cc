// One candidate: closure, POC engine, numeric check; errors become outcomes.
#include "enumerate/mechanism_analysis.h"

#include <optional>

#include <oneapi/tbb/parallel_for.h>

#include "engine/actuation.h"
#include "engine/engine_agreement.h"
#include "engine/error.h"
#include "engine/mechanism.h"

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

engine::Mechanism MechanismOf(const WorkItem& item, const LegTable& table) {
  std::vector<const engine::ClosedLeg*> legs;
  for (int l = 0; l < item.leg_count; ++l) legs.push_back(&table.legs[item.legs[l]]);
  return engine::Mechanism(legs, {item.base, {}, "base"}, {item.platform, {}, "platform"});
}

AnalysedItem AnalyseItem(const WorkItem& item, const LegTable& table,
                         const AnalysisOptions& options) {
  AnalysedItem out;
  out.item = item;
  if (item.leg_count == 0) return out;
  try {
    const engine::Mechanism mechanism = MechanismOf(item, table);
    out.closure_signature = ClosureSignature(mechanism);
    const engine::Realisation geometry =
        engine::RealiseGeometry(mechanism, engine::kDefaultPocSeed);
    const engine::PocResult poc =
        engine::AnalyzePoc(mechanism, geometry, /*name_directions=*/false, options.finite_mobility);
    out.outcome = Outcome::kAnalysed;
    out.dof = poc.dof;
    out.t = poc.t;
    out.r = poc.r;
    out.loop_count = static_cast<int>(poc.loops.size());
    for (std::size_t j = 0; j < poc.loops.size(); ++j) {
      out.xi[j] = static_cast<std::uint8_t>(poc.loops[j].xi());
    }
    out.overconstraints = poc.overconstraints;
    out.status = poc.status;
    out.mobility_class = poc.mobility.mobility_class;
    out.instantaneous_dof = poc.mobility.instantaneous_dof;
    out.instantaneous_t = poc.mobility.instantaneous_t;
    out.instantaneous_r = poc.mobility.instantaneous_r;
    out.internal_dof = poc.mobility.internal_dof;
    out.pure = poc.mobility.pure;
    out.finite_decided = poc.mobility.decided;
    out.leaves_mode = poc.mobility.leaves_mode;
    out.keeps_relations = poc.mobility.keeps_relations;
    // Mobile at first order: a shaky structure is checked as well.
    if (options.verify_all || (options.verify_mobile && poc.mobility.instantaneous_dof > 0)) {
      const engine::NumericResult numeric = engine::CheckNumerically(mechanism);
      out.numeric_run = true;
      out.numeric_dof = numeric.dof;
      out.numeric_t = numeric.t;
      out.numeric_r = numeric.r;
      out.full_cycle = numeric.full_cycle;
      out.numeric_status = numeric.status;
      out.agrees = engine::EnginesAgree(poc, numeric);
      out.compared = engine::EnginesComparable(poc, numeric);
      // Which joints can drive it: the count and the best scheme only.
      if (!options.actuation) return out;
      const engine::ActuationSchemes schemes =
          engine::ActuationAnalysis(mechanism, geometry, poc).Schemes(1);
      out.actuation_run = true;
      out.actuation_decided = schemes.decided;
      out.schemes = schemes.count;
      if (!schemes.schemes.empty()) out.best_scheme = engine::PackScheme(schemes.schemes.front());
    }
  } catch (const InvalidMechanism&) {
    out.outcome = Outcome::kInvalid;
  }
  return out;
}

}  // namespace pocsynth::enumerate
