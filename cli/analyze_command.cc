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

// The stored row against this analysis: the fields the catalogue keeps.
struct Reproduction {
  bool poc = false;      // dof, t, r, loops, overconstraints
  bool numeric = true;   // the numeric fields, where stored and run here
  bool actuation = true;  // the scheme count and the best scheme, where stored
};

Reproduction Compare(const catalog::CatalogueEntry& row, const engine::PocResult& poc,
                     const engine::NumericResult* numeric,
                     const engine::ActuationSchemes& schemes) {
  const catalog::MechanismRow& m = row.mechanism;
  std::vector<int> loops;
  for (const auto& loop : poc.loops) loops.push_back(loop.xi());
  Reproduction out;
  out.poc = m.dof == poc.dof && m.t == poc.t && m.r == poc.r && m.loop_xi == loops &&
            m.overconstraints() == poc.overconstraints &&
            static_cast<int>(m.status) == static_cast<int>(poc.status);
  if (m.numeric && numeric != nullptr) {
    out.numeric = m.numeric->dof == numeric->dof && m.numeric->t == numeric->t &&
                  m.numeric->r == numeric->r && m.numeric->full_cycle == numeric->full_cycle &&
                  m.numeric->agrees == engine::EnginesAgree(poc, *numeric) &&
                  static_cast<int>(m.numeric->status) == static_cast<int>(numeric->status);
  }
  if (m.actuation) {
    const std::uint64_t best = schemes.schemes.empty() ? 0 : engine::PackScheme(schemes.schemes.front());
    out.actuation = m.actuation->decided == schemes.decided &&
                    (!schemes.decided ||
                     (m.actuation->schemes == std::min(schemes.count, catalog::kMaxStoredSchemes) &&
                      m.actuation->best == best));
  }
  return out;
}

}  // namespace

int RunAnalyze(const AnalyzeOptions& options) {
  std::optional<catalog::CatalogueEntry> row;
  const engine::Mechanism mechanism(SpecFromOptions(options, row));
  // Bad driven joints are refused before any analysis runs.
  std::optional<engine::DrivenJoints> driven;
  if (!options.actuated.empty()) driven = engine::ParseDrivenJoints(options.actuated, mechanism);
  const engine::Realisation geometry = engine::RealiseGeometry(mechanism, engine::kDefaultPocSeed);
  const engine::PocResult poc = engine::AnalyzePoc(mechanism, geometry);
  const engine::ActuationAnalysis actuation(mechanism, geometry, poc);
  const engine::ActuationSchemes schemes = actuation.Schemes(kListedSchemesJson);
  std::optional<engine::ActuationVerdict> given;
  if (driven) given = actuation.Check(*driven);
  std::optional<engine::NumericResult> numeric;
  // A stored row that was checked numerically is compared with a new check.
  if (options.verify || (row && row->mechanism.numeric)) {
    numeric = engine::CheckNumerically(mechanism);
  }
  const engine::NumericResult* verified = numeric ? &*numeric : nullptr;
  const engine::DegenerateGeometry degenerate = engine::FindDegenerateGeometry(mechanism);
  std::optional<Reproduction> reproduced;
  if (row) reproduced = Compare(*row, poc, verified, schemes);
  if (options.json) {
    nlohmann::json out = ReportJson(mechanism, poc, verified);
    out["degenerate"] = DegenerateJson(degenerate);
    out["actuation"] = ActuationJson(mechanism, schemes, given);
    out["geometry"] = GeometryJson(mechanism, engine::DisplayRealisation(mechanism));
    if (row) {
      out["catalogue"] = {{"db", options.db},
                          {"id", row->mechanism.id},
                          {"notation", row->display_notation},
                          {"reproduced",
                           reproduced->poc && reproduced->numeric && reproduced->actuation}};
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
                        !reproduced->poc       ? "NOT reproduced (POC result differs)"
                        : !reproduced->numeric ? "NOT reproduced (numeric check differs)"
                        : !reproduced->actuation
                            ? "NOT reproduced (actuation schemes differ)"
                            : "reproduced");
  }
  std::cout << text;
  return 0;
}

}  // namespace pocsynth::cli
