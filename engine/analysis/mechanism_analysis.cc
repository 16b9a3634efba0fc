// The analysis sequence, and the summary filled from its parts.
#include "engine/analysis/mechanism_analysis.h"

#include <algorithm>

#include "engine/analysis/engine_agreement.h"
#include "engine/analysis/realisation_vote.h"
#include "engine/error.h"
#include "engine/realisation/forced_relations.h"

namespace pocsynth::engine {

MechanismSummary SummaryOf(const PocResult& poc, const NumericResult* numeric,
                           const ActuationSchemes* schemes, const DegenerateGeometry* degenerate) {
  MechanismSummary out;
  out.dof = poc.dof;
  out.t = poc.t;
  out.r = poc.r;
  for (const LoopResult& loop : poc.loops) out.loop_xi.push_back(loop.xi());
  out.status = poc.status;
  const FiniteMobility& m = poc.mobility;
  out.mobility = {m.mobility_class, m.instantaneous_dof, m.instantaneous_t, m.instantaneous_r,
                  m.internal_dof, m.pure, m.decided, m.leaves_mode, m.keeps_relations,
                  std::nullopt};
  out.mobility.without_relations = m.without_relations;
  if (numeric != nullptr) {
    out.numeric = NumericSummary{numeric->dof,          numeric->t,
                                 numeric->r,            numeric->full_cycle,
                                 EnginesAgree(poc, *numeric), numeric->status,
                                 EnginesComparable(poc, *numeric)};
  }
  if (schemes != nullptr) {
    ActuationSummary actuation;
    actuation.decided = schemes->decided;
    if (schemes->decided) {
      actuation.schemes = std::min(schemes->count, kMaxStoredSchemes);
      if (!schemes->schemes.empty()) actuation.best = PackScheme(schemes->schemes.front());
    }
    out.actuation = actuation;
  }
  if (degenerate != nullptr) {
    DegeneracySummary degeneracy;
    for (const Degeneracy& found : degenerate->found) {
      degeneracy.kinds |= static_cast<std::uint8_t>(1u << static_cast<int>(found.kind));
    }
    out.degeneracy = degeneracy;
  }
  return out;
}

MechanismAnalysis AnalyseMechanism(const Mechanism& mechanism, const AnalysisOptions& options) {
  std::string why;
  std::optional<MechanismAnalysis> analysis = TryAnalyseMechanism(mechanism, options, &why);
  if (!analysis) throw InvalidMechanism(why);
  return std::move(*analysis);
}

std::optional<MechanismAnalysis> TryAnalyseMechanism(const Mechanism& mechanism,
                                                     const AnalysisOptions& options,
                                                     std::string* why) {
  std::optional<Realisation> geometry = TryRealiseGeometry(mechanism, options.poc_seed, why);
  if (!geometry) return std::nullopt;
  MechanismAnalysis out;
  // The mechanism-level closure: relations the legs and arrangements force
  // together join the closure before anything is analysed.
  std::optional<Mechanism> forced;
  if (!geometry->generic) {
    forced = mechanism;
    out.forced_relations = AddForcedRelations(*forced, *geometry, options.poc_seed);
  }
  const Mechanism& analysed = out.forced_relations.empty() ? mechanism : *forced;
  out.geometry = std::move(*geometry);
  out.poc = AnalyzePoc(analysed, out.geometry, options.name_directions, options.finite_mobility);
  const bool mobile_first_order = out.poc.mobility.instantaneous_dof > 0;
  const auto runs = [](RunWhen when, bool condition) {
    return when == RunWhen::kAlways || (when == RunWhen::kIfMobile && condition);
  };
  NumericOptions numeric_options;
  numeric_options.seed = options.numeric_seed;
  if (runs(options.numeric_check, mobile_first_order)) {
    out.numeric = CheckNumerically(analysed, numeric_options);
  }
  // A result the first realisations leave in doubt (the routes not agreeing,
  // or a motion at a non-regular reference configuration) is decided by a vote over
  // realisations on both routes (realisation_vote.h).
  const bool doubtful = out.numeric ? NeedsVote(out.poc, *out.numeric)
                                    : out.poc.dof > 0 && out.poc.mobility.mobility_class !=
                                                             MobilityClass::kRegular;
  if (doubtful && options.vote) {
    VotedPoc poc = VotePocRoute(analysed, std::move(out.geometry), std::move(out.poc),
                                options.name_directions, options.finite_mobility);
    out.geometry = std::move(poc.geometry);
    out.poc = std::move(poc.poc);
    out.poc_vote = poc.vote;
    if (out.numeric) {
      VotedNumeric numeric = VoteNumericRoute(analysed, std::move(*out.numeric), numeric_options);
      out.numeric = std::move(numeric.result);
      out.numeric_vote = numeric.vote;
    }
  }
  if (runs(options.actuation, out.numeric.has_value())) {
    out.schemes = ActuationAnalysis(analysed, out.geometry, out.poc).Schemes(
        options.listed_schemes);
  }
  if (runs(options.degeneracy, out.poc.dof > 0)) {
    out.degenerate = FindDegenerateGeometry(analysed);
  }
  out.summary = SummaryOf(out.poc, out.numeric ? &*out.numeric : nullptr,
                          out.schemes ? &*out.schemes : nullptr,
                          out.degenerate ? &*out.degenerate : nullptr);
  return out;
}

const char* SummaryPartName(SummaryPart part) {
  switch (part) {
    case SummaryPart::kPoc: return "POC result";
    case SummaryPart::kNumeric: return "numeric check";
    case SummaryPart::kActuation: return "actuation";
    case SummaryPart::kDegeneracy: return "degenerate geometry";
  }
  return "?";
}

std::optional<SummaryPart> FirstDifference(const MechanismSummary& fresh,
                                           const MechanismSummary& stored) {
  if (fresh.dof != stored.dof || fresh.t != stored.t || fresh.r != stored.r ||
      fresh.loop_xi != stored.loop_xi || fresh.status != stored.status ||
      fresh.mobility != stored.mobility) {
    return SummaryPart::kPoc;
  }
  const auto differ = [](const auto& a, const auto& b) { return a && b && *a != *b; };
  if (differ(fresh.numeric, stored.numeric)) return SummaryPart::kNumeric;
  if (differ(fresh.actuation, stored.actuation)) return SummaryPart::kActuation;
  if (differ(fresh.degeneracy, stored.degeneracy)) return SummaryPart::kDegeneracy;
  return std::nullopt;
}

}  // namespace pocsynth::engine
