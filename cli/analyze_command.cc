// The analyze command: picks the mechanism's source, runs the engines, and
// prints their report, the degenerate geometry and, for a catalogue row,
// whether the stored result is reproduced.
#include "cli/analyze_command.h"

#include "cli/geometry_json.h"
#include "engine/mechanism_geometry.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "catalog/entry_mechanism.h"
#include "cli/actuation_report.h"
#include "cli/analysis_report.h"
#include "cli/degenerate_report.h"
#include "engine/actuation.h"
#include "engine/degenerate_geometry.h"
#include "engine/engine_agreement.h"
#include "engine/mechanism_analysis.h"
#include "engine/error.h"
#include "engine/mechanism_json.h"
#include "engine/mechanism_notation.h"
#include "engine/mobility.h"
#include "engine/screw_check.h"

namespace pocsynth::cli {

namespace {

int SourceCount(const AnalyzeOptions& options) {
  return (options.file.empty() ? 0 : 1) + (options.legs.empty() ? 0 : 1) +
         (options.mechanism.empty() ? 0 : 1) + (options.db.empty() && !options.id ? 0 : 1);
}

engine::MechanismSpec SpecFromOptions(const AnalyzeOptions& options,
                                      std::optional<catalog::CatalogueEntry>& row) {
  if (SourceCount(options) > 1) {
    throw InvalidMechanism(
        "analyze: give one of FILE, --leg, --mechanism or --db with --id, not several");
  }
  if (!options.file.empty()) return engine::ReadMechanismFile(options.file);
  if (!options.mechanism.empty()) {
    engine::MechanismSpec spec = engine::ParseMechanismNotation(options.mechanism);
    spec.name = options.name;
    return spec;
  }
  if (!options.db.empty() || options.id) {
    if (options.db.empty() || !options.id) {
      throw InvalidMechanism("analyze: --db and --id go together (a catalogue and a row id)");
    }
    if (!std::filesystem::exists(options.db)) {
      throw Error(fmt::format("analyze: {}: no such catalogue", options.db));
    }
    catalog::CatalogueReader reader(options.db);
    row = reader.Entry(*options.id);
    if (!row) throw Error(fmt::format("analyze: {}: no mechanism with id {}", options.db, *options.id));
    return catalog::SpecOfEntry(*row);
  }
  if (options.legs.empty()) {
    throw InvalidMechanism("analyze: give FILE, --leg, --mechanism or --db with --id");
  }
  // A query row pasted into --leg (cli-contract.md: "pasted into analyze
  // --leg"): a leg count, '+' or a ", base"/", platform" part make it a
  // mechanism notation; a chain starts with a letter and a matrix with '['.
  const std::string& first = options.legs.front();
  const bool notation = options.legs.size() == 1 && !first.empty() && first.front() != '[' &&
                        (std::isdigit(static_cast<unsigned char>(first.front())) ||
                         first.find_first_of(",+") != std::string::npos);
  if (notation) {
    if (options.leg_count_given || options.base != "general" || options.platform != "general") {
      throw InvalidMechanism(
          "analyze: --leg holds a whole mechanism notation; give its legs and presets there, "
          "without --legs, --base or --platform");
    }
    engine::MechanismSpec spec = engine::ParseMechanismNotation(first);
    spec.name = options.name;
    return spec;
  }
  std::vector<std::string> chains = options.legs;
  if (options.leg_count_given) {
    if (options.leg_count < 1 || options.leg_count > engine::kMaxLegs) {
      throw InvalidMechanism(fmt::format("analyze: --legs must be 1..{}", engine::kMaxLegs));
    }
    if (chains.size() != 1) {
      throw InvalidMechanism("analyze: --legs N repeats one --leg; with several --leg, omit it");
    }
    chains.assign(options.leg_count, chains[0]);
  }
  return engine::SpecFromTexts(chains, options.base, options.platform, options.name);
}

}  // namespace

int RunAnalyze(const AnalyzeOptions& options) {
  std::optional<catalog::CatalogueEntry> row;
  const engine::Mechanism mechanism(SpecFromOptions(options, row));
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
  std::optional<engine::ActuationVerdict> given;
  if (driven) {
    given = engine::ActuationAnalysis(mechanism, analysis.geometry, poc).Check(*driven);
  }
  const engine::NumericResult* verified = analysis.numeric ? &*analysis.numeric : nullptr;
  std::optional<engine::SummaryPart> differs;
  if (row) differs = engine::FirstDifference(analysis.summary, row->mechanism.summary());
  if (options.json) {
    nlohmann::json out = ReportJson(mechanism, poc, verified);
    out["degenerate"] = DegenerateJson(degenerate);
    out["actuation"] = ActuationJson(mechanism, schemes, given);
    out["geometry"] = GeometryJson(mechanism, engine::DisplayRealisation(mechanism));
    if (row) {
      out["catalogue"] = {{"db", options.db},
                          {"id", row->mechanism.id},
                          {"notation", row->display_notation},
                          {"reproduced", !differs.has_value()}};
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::string text = ReportText(mechanism, poc, verified);
  text += ActuationText(mechanism, schemes, given);
  text += DegenerateText(degenerate);
  if (row) {
    text += fmt::format("Catalogue {} row {}: {}; stored result {}\n", options.db,
                        row->mechanism.id, row->display_notation,
                        differs ? fmt::format("NOT reproduced ({} differs)",
                                              engine::SummaryPartName(*differs))
                                : std::string("reproduced"));
  }
  std::cout << text;
  return 0;
}

}  // namespace pocsynth::cli
