// The analyze command: picks the mechanism's source, runs the engines, and
// prints their report, the degenerate geometry and, for a catalogue row,
// whether the stored result is reproduced.
#include "cli/analyze_command.h"

#include "cli/geometry_json.h"
#include "draw/mechanism_geometry.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "cli/actuation_report.h"
#include "cli/analysis_report.h"
#include "cli/drawing_caption.h"
#include "cli/degenerate_report.h"
#include "cli/mechanism_input.h"
#include "engine/analysis/mechanism_analysis.h"
#include "engine/error.h"
#include "engine/notation/mechanism_json.h"
#include "engine/notation/mechanism_notation.h"
#include "engine/analysis/actuation.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/analysis/motor_choice.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "engine/analysis/degenerate_geometry.h"

namespace pocsynth::cli {
namespace {

// How the realisations decided the result (engine/analysis/realisation_vote.h).
nlohmann::json VoteJson(const engine::RealisationVote& vote) {
  return {{"samples", vote.samples}, {"agreeing", vote.agreeing}};
}

std::string VoteText(const engine::MechanismAnalysis& analysis) {
  if (!analysis.poc_vote.ran()) return "";
  std::string numeric;
  if (analysis.numeric_vote.ran()) {
    numeric = fmt::format("; numeric check: {} of {}", analysis.numeric_vote.agreeing,
                          analysis.numeric_vote.samples);
  }
  return fmt::format(
      "Realisations: the first ones left the result in doubt, a vote over {} decided it "
      "(realisations finding the kept DOF, t and r: POC route {} of {}{})\n",
      analysis.poc_vote.samples, analysis.poc_vote.agreeing, analysis.poc_vote.samples, numeric);
}

}  // namespace

int RunAnalyze(const AnalyzeOptions& options) {
  ResolvedMechanism resolved = ResolveMechanism(options.input, "analyze");
  const std::optional<catalog::CatalogueEntry>& row = resolved.row;
  const engine::NamedMechanism* resolved_named = resolved.named;
  const engine::Mechanism mechanism(std::move(resolved.spec));
  // Bad driven joints are refused before any analysis runs.
  std::optional<engine::DrivenJoints> driven;
  if (!options.actuated.empty()) driven = engine::ParseDrivenJoints(options.actuated, mechanism);
  // A stored row that was checked numerically is compared with a new check.
  engine::AnalysisOptions analysis_options;
  analysis_options.name_directions = true;
  analysis_options.numeric_check = options.verify || (row && row->mechanism.numeric)
                                       ? engine::RunWhen::kAlways
                                       : engine::RunWhen::kNever;
  analysis_options.actuation = engine::RunWhen::kAlways;
  analysis_options.listed_schemes = kListedSchemesJson;
  analysis_options.degeneracy = engine::RunWhen::kAlways;
  const engine::MechanismAnalysis analysis = engine::AnalyseMechanism(mechanism, analysis_options);
  const engine::PocResult& poc = analysis.poc;
  const engine::ActuationSchemes& schemes = *analysis.schemes;
  const engine::DegenerateGeometry& degenerate = *analysis.degenerate;
  const engine::ActuationAnalysis actuation(mechanism, analysis.geometry, poc);
  std::optional<engine::ActuationVerdict> given;
  if (driven) given = actuation.Check(*driven);
  MotorFigures motors;
  motors.choice = engine::ChooseMotors(mechanism, actuation);
  for (const engine::DrivenJoints& scheme : schemes.schemes) {
    motors.conditioning.push_back(actuation.Conditioning(scheme));
  }
  const engine::NumericResult* verified = analysis.numeric ? &*analysis.numeric : nullptr;
  const std::optional<ParasiticReport> parasitic = ParasiticOf(mechanism, poc);
  std::optional<engine::SummaryPart> differs;
  if (row) differs = engine::FirstDifference(analysis.summary, row->mechanism.summary());
  if (options.json) {
    nlohmann::json out = ReportJson(mechanism, poc, verified);
    out["forced_relations"] = analysis.forced_relations;
    out["parasitic"] = parasitic ? ParasiticJson(*parasitic) : nlohmann::json();
    if (resolved_named != nullptr) {
      out["named"] = {{"name", resolved_named->name},
                      {"literature_notation", resolved_named->literature_notation},
                      {"file", "examples/" + resolved_named->file}};
    }
    out["realisation_vote"] = {
        {"poc", VoteJson(analysis.poc_vote)},
        {"numeric", analysis.numeric ? VoteJson(analysis.numeric_vote) : nlohmann::json()}};
    out["degenerate"] = DegenerateJson(degenerate);
    out["actuation"] = ActuationJson(mechanism, schemes, given, motors);
    out["geometry"] = GeometryJson(mechanism, draw::DisplayRealisation(mechanism));
    if (row) {
      out["catalogue"] = {{"db", options.input.db},
                          {"id", row->mechanism.id},
                          {"notation", row->display_notation},
                          {"reproduced", !differs.has_value()}};
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::string text;
  if (resolved_named != nullptr) {
    text += fmt::format("Literature notation: {}; ours: {} (examples/{})\n",
                        resolved_named->literature_notation, NotationOf(mechanism),
                        resolved_named->file);
  }
  text += ReportText(mechanism, poc, verified, parasitic ? &*parasitic : nullptr);
  if (!analysis.forced_relations.empty()) {
    text += fmt::format(
        "Forced relations (the legs and arrangements together; analysed with them): {}\n",
        fmt::join(analysis.forced_relations, "; "));
  }
  text += VoteText(analysis);
  text += ActuationText(mechanism, schemes, given, motors);
  text += DegenerateText(degenerate);
  if (row) {
    text += fmt::format("Catalogue {} row {}: {}; stored result {}\n", options.input.db,
                        row->mechanism.id, row->display_notation,
                        differs ? fmt::format("NOT reproduced ({} differs)",
                                              engine::SummaryPartName(*differs))
                                : std::string("reproduced"));
  }
  std::cout << text;
  return 0;
}

}  // namespace pocsynth::cli
