// The query command: a filter for the reader, then one of three printers.
#include "cli/query_command.h"

#include <algorithm>
#include <cctype>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "catalog/motion_label.h"
#include "cli/analysis_report.h"
#include "cli/count_text.h"
#include "cli/enumerate_command.h"
#include "engine/error.h"
#include "engine/analysis/actuation.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/numeric/finite_mobility.h"
#include "engine/analysis/degenerate_geometry.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/named_mechanisms.h"

namespace pocsynth::cli {

namespace {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

engine::Verdict VerdictOfRow(const catalog::NumericRow& numeric) {
  return engine::VerdictOf(numeric.compared, numeric.agrees);
}

// The row's actuation, decoded once for the text, JSON and CSV forms.
struct RowActuation {
  const char* status = "not checked";  // "decided", "undecided", "not checked"
  bool decided = false;
  int schemes = 0;
  std::string best;         // compact form, "1/1/1"; empty when none
  std::string best_joints;  // "L1.J1,L2.J1,L3.J1"
  bool base_mounted = false;
};

RowActuation RowActuationOf(const catalog::MechanismRow& m) {
  RowActuation out;
  if (!m.actuation) return out;
  if (!m.actuation->decided) {
    out.status = "undecided";
    return out;
  }
  out.status = "decided";
  out.decided = true;
  out.schemes = m.actuation->schemes;
  if (out.schemes > 0) {
    const engine::DrivenJoints best = engine::UnpackScheme(m.actuation->best, m.leg_count());
    out.best = engine::CompactScheme(best, m.leg_count());
    out.best_joints = engine::DrivenJointsText(best);
    out.base_mounted = engine::IsBaseMounted(m.actuation->best);
  }
  return out;
}

nlohmann::json ActuationJsonOf(const catalog::MechanismRow& m) {
  const RowActuation a = RowActuationOf(m);
  nlohmann::json out = {{"status", a.status}};
  if (!a.decided) return out;
  out["schemes"] = a.schemes;
  if (a.schemes > 0) {
    out["best"] = a.best;
    out["best_joints"] = a.best_joints;
    out["base_mounted"] = a.base_mounted;
  }
  return out;
}

// "motors 1/1/1 (27 schemes)": the best actuation scheme in compact form
// (per leg the driven joint positions, '-' for none) and how many are valid.
std::string ActuationText(const catalog::MechanismRow& m) {
  const RowActuation a = RowActuationOf(m);
  if (!m.actuation) return "actuation not checked";
  if (!a.decided) return "actuation undecided";
  if (a.schemes == 0) return "no valid motors";
  return fmt::format("motors {} ({}{} scheme{})", a.best, a.schemes,
                     a.schemes == catalog::kMaxStoredSchemes ? " or more" : "",
                     a.schemes == 1 ? "" : "s");
}

nlohmann::json EntryJson(const catalog::CatalogueEntry& entry) {
  const catalog::MechanismRow& m = entry.mechanism;
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& leg : entry.legs) {
    legs.push_back({{"chain", leg.chain}, {"matrix", nlohmann::json::parse(leg.matrix)}});
  }
  nlohmann::json out = {{"id", m.id},
                        {"dof", m.dof},
                        {"poc", {{"t", m.t}, {"r", m.r}, {"label", entry.label}}},
                        {"base", engine::PresetName(m.base)},
                        {"platform", engine::PresetName(m.platform)},
                        {"notation", entry.display_notation},
                        {"legs", legs},
                        {"loops", m.loop_xi},
                        {"overconstraints", m.overconstraints()},
                        {"joints", m.joints}};
  const catalog::MobilityRow& mobility = m.mobility;
  out["mobility"] = {
      {"class", engine::MobilityClassName(mobility.mobility_class)},
      {"instantaneous",
       {{"dof", mobility.instantaneous_dof},
        {"t", mobility.instantaneous_t},
        {"r", mobility.instantaneous_r},
        {"label", engine::MotionLabel(mobility.instantaneous_t, mobility.instantaneous_r)}}},
      {"internal_dof", mobility.internal_dof},
      {"pure", mobility.pure},
      {"decided", mobility.decided},
      {"keeps_relations", mobility.keeps_relations},
      {"leaves_mode", mobility.leaves_mode}};
  if (mobility.without_relations) {
    const auto& w = *mobility.without_relations;
    out["mobility"]["without_relations"] = WithoutRelationsJson(w.dof, w.t, w.r);
  }
  if (m.numeric) {
    const engine::Verdict verdict = VerdictOfRow(*m.numeric);
    out["numeric"] = {{"dof", m.numeric->dof},
                      {"t", m.numeric->t},
                      {"r", m.numeric->r},
                      {"full_cycle", m.numeric->full_cycle},
                      {"agrees", m.numeric->agrees},
                      {"compared", m.numeric->compared},
                      {"status", engine::NumericStatusName(m.numeric->status)},
                      {"verdict", engine::VerdictText(verdict)}};
  }
  out["actuation"] = ActuationJsonOf(m);
  const engine::HiddenReason listing = m.Listing();
  out["listed"] = listing == engine::HiddenReason::kListed;
  out["hidden_reason"] = listing == engine::HiddenReason::kListed
                               ? nlohmann::json(nullptr)
                               : nlohmann::json(engine::HiddenReasonName(listing));
  out["degeneracy"] = m.degeneracy ? nlohmann::json(engine::DegeneracyKindNames(m.degeneracy->kinds))
                                   : nlohmann::json(nullptr);
  return out;
}

// "; shaky: 3 instantaneous DOF 1T2R" where the row is not regular: the
// first-order figures, which differ from the finite result, named as such.
// An operation mode the mechanism can leave, or relations the motion does not
// keep, follow it.
std::string MobilityNote(const catalog::MobilityRow& mobility) {
  if (!mobility.decided) return "; finite mobility undecided: first-order figures";
  std::string note;
  if (mobility.mobility_class != catalog::MobilityClass::kRegular) {
    note = fmt::format("; {}: {} instantaneous DOF {}",
                       engine::MobilityClassName(mobility.mobility_class),
                       mobility.instantaneous_dof,
                       engine::MotionLabel(mobility.instantaneous_t, mobility.instantaneous_r));
  }
  if (!mobility.keeps_relations) note += "; no motion keeps the declared relations";
  if (mobility.leaves_mode) note += "; can leave the motion of its relations here";
  if (mobility.without_relations) {
    const auto& w = *mobility.without_relations;
    note += "; " + WithoutRelationsText(w.dof, w.t, w.r);
  }
  return note;
}

std::string NumericText(const catalog::MechanismRow& m) {
  if (!m.numeric) return "not verified";
  const engine::Verdict verdict = VerdictOfRow(*m.numeric);
  if (verdict == engine::Verdict::kNotCompared) {
    return fmt::format("{}: {}", engine::VerdictText(verdict),
                       engine::NotComparedReason(m.numeric->status));
  }
  return fmt::format("numeric DOF {} {}, {}", m.numeric->dof,
                     engine::MotionLabel(m.numeric->t, m.numeric->r),
                     engine::VerdictText(verdict));
}

std::optional<engine::ArrangementPreset> PresetOption(const std::string& text, const char* flag,
                                                      const std::string& command) {
  if (text.empty()) return std::nullopt;
  const auto preset = engine::PresetFromName(text);
  if (!preset) {
    throw Error(fmt::format("{}: {} '{}': expected general, parallel, coplanar, concurrent "
                            "or orthogonal",
                            command, flag, text));
  }
  return preset;
}


void PrintCsvHeader(bool types) {
  std::cout << (types ? "count," : "")
            << "id,legs,joints,dof,t,r,label,base,platform,notation,loops,numeric_dof,"
               "numeric_t,numeric_r,full_cycle,agrees,mobility_class,instantaneous_dof,"
               "instantaneous_t,instantaneous_r,internal_dof,pure,actuation_status,schemes,"
               "best_scheme,base_actuated,listed,hidden_reason,degeneracy,dof_without_relations,"
               "label_without_relations\n";
}

void PrintCsvRow(const catalog::CatalogueEntry& e) {
  const auto& m = e.mechanism;
  std::string loops;
  for (std::size_t j = 0; j < m.loop_xi.size(); ++j) {
    if (j > 0) loops += ' ';
    loops += std::to_string(m.loop_xi[j]);
  }
  std::cout << fmt::format("{},{},{},{},{},{},{},{},{},{},{},", m.id, m.leg_count(), m.joints,
                           m.dof, m.t, m.r, e.label, engine::PresetName(m.base),
                           engine::PresetName(m.platform), CsvField(e.display_notation), loops);
  if (m.numeric) {
    std::cout << fmt::format("{},{},{},{},{},", m.numeric->dof, m.numeric->t, m.numeric->r,
                             m.numeric->full_cycle ? 1 : 0, m.numeric->agrees ? 1 : 0);
  } else {
    std::cout << ",,,,,";
  }
  const catalog::MobilityRow& mobility = m.mobility;
  std::cout << fmt::format("{},{},{},{},{},{},", engine::MobilityClassName(mobility.mobility_class),
                           mobility.instantaneous_dof, mobility.instantaneous_t,
                           mobility.instantaneous_r, mobility.internal_dof, mobility.pure ? 1 : 0);
  const RowActuation a = RowActuationOf(m);
  std::cout << fmt::format("{},{},{},{},", a.status, a.decided ? std::to_string(a.schemes) : "",
                           a.best, a.schemes > 0 ? (a.base_mounted ? "1" : "0") : "");
  // The listing as the view's listed, hidden_reason and degeneracy write it.
  const engine::HiddenReason listing = m.Listing();
  const bool listed = listing == engine::HiddenReason::kListed;
  std::string degeneracy;
  if (m.degeneracy) {
    degeneracy = m.degeneracy->any()
                     ? fmt::format("{}", fmt::join(engine::DegeneracyKindNames(m.degeneracy->kinds), ", "))
                     : "none";
  }
  std::cout << fmt::format("{},{},{},", listed ? 1 : 0,
                           listed ? "" : engine::HiddenReasonName(listing), CsvField(degeneracy));
  // The closure's own motion where it differs (the view's columns of the
  // same names).
  if (mobility.without_relations) {
    const auto& w = *mobility.without_relations;
    std::cout << fmt::format("{},{}\n", w.dof, engine::MotionLabel(w.t, w.r));
  } else {
    std::cout << ",\n";
  }
}

std::string TextRow(const catalog::CatalogueEntry& e) {
  const auto& m = e.mechanism;
  return fmt::format("{:>8}  DOF {}  {:<5} {}  ({}{}; {})", m.id, m.dof, e.label,
                     e.display_notation, NumericText(m), MobilityNote(m.mobility), ActuationText(m));
}

int RunTypes(catalog::CatalogueReader& reader, const catalog::Filter& filter,
             const QueryOptions& options) {
  const std::vector<catalog::TypeEntry> types = reader.Types(filter);
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& type : types) {
      nlohmann::json element = EntryJson(type.representative);
      element["count"] = type.count;
      out.push_back(std::move(element));
    }
    std::cout << out.dump(2) << "\n";
  } else if (options.csv) {
    PrintCsvHeader(true);
    for (const auto& type : types) {
      std::cout << type.count << ",";
      PrintCsvRow(type.representative);
    }
  } else {
    std::int64_t rows = 0;
    for (const auto& type : types) {
      std::cout << fmt::format("{:>6} x {}\n", type.count, TextRow(type.representative));
      rows += type.count;
    }
    std::cout << fmt::format("{} ({}; the id is the first of each type)\n",
                             CountText(types.size(), "type"), CountText(rows, "mechanism"));
  }
  return 0;
}

}  // namespace

std::string RowNumericText(const catalog::MechanismRow& m) { return NumericText(m); }

std::string RowActuationText(const catalog::MechanismRow& m) { return ActuationText(m); }

int RunQuery(const QueryOptions& options) {
  if (!std::filesystem::exists(options.db)) {
    throw Error(fmt::format("query: {}: no such catalogue", options.db));
  }
  if (!options.group_by.empty() && options.group_by != "type") {
    throw Error(fmt::format("query: --group-by '{}': the only grouping is 'type'",
                            options.group_by));
  }
  const catalog::Filter filter = FilterOf(options, "query");
  catalog::CatalogueReader reader(options.db);
  if (options.group_by == "type") return RunTypes(reader, filter, options);
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    reader.ForEach(filter, [&out](const catalog::CatalogueEntry& e) { out.push_back(EntryJson(e)); });
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (options.csv) {
    PrintCsvHeader(false);
    reader.ForEach(filter, [](const catalog::CatalogueEntry& e) { PrintCsvRow(e); });
    return 0;
  }
  std::int64_t count = 0;
  reader.ForEach(filter, [&count](const catalog::CatalogueEntry& e) {
    std::cout << TextRow(e) << "\n";
    ++count;
  });
  std::cout << fmt::format("{}{}\n", CountText(count, "mechanism"),
                           options.all ? "" : " (mobile, regular, free of degenerate geometry; "
                                              "--all shows every stored row)");
  return 0;
}

namespace {

// --name: every leg is the named mechanism's leg, and as many legs. A
// catalogue of equal legs holds only mechanisms whose legs are all the same.
void NameFilter(const std::string& name, const std::string& command, catalog::Filter& filter) {
  const std::vector<const engine::NamedMechanism*> found = engine::FindNamedMechanisms(name);
  if (found.size() != 1) {
    std::vector<std::string> names;
    for (const engine::NamedMechanism* named : found) names.push_back(named->name);
    throw Error(found.empty()
                    ? fmt::format("{}: --name '{}': no mechanism of examples/ has that name "
                                  "(e.g. 3-RPS, Tsai 3-UPU, Agile Eye, Gough-Stewart)",
                                  command, name)
                    : fmt::format("{}: --name '{}' names {} mechanisms of examples/: {}; give "
                                  "one of these names",
                                  command, name, found.size(), fmt::join(names, "; ")));
  }
  const engine::Mechanism mechanism(found.front()->spec);
  std::vector<std::string> matrices;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    matrices.push_back(
        catalog::LegMatrixText(engine::ClosedMatrix(engine::CloseLeg(mechanism.leg(l)))));
  }
  if (std::adjacent_find(matrices.begin(), matrices.end(), std::not_equal_to<>()) !=
      matrices.end()) {
    throw Error(fmt::format("{}: --name '{}': {} has legs that differ; a catalogue of equal "
                            "legs holds none of its kind",
                            command, name, found.front()->name));
  }
  filter.leg_matrix = matrices.front();
  if (filter.legs && *filter.legs != mechanism.leg_count()) {
    throw Error(fmt::format("{}: --name '{}' has {} legs, --legs says {}", command, name,
                            mechanism.leg_count(), *filter.legs));
  }
  filter.legs = mechanism.leg_count();
}

}  // namespace

catalog::Filter FilterOf(const QueryOptions& options, const std::string& command) {
  catalog::Filter filter;
  if (!options.poc.empty()) {
    const auto [t, r] = catalog::ParseMotionLabel(options.poc);
    filter.t = t;
    filter.r = r;
  }
  // SQLite reads a negative LIMIT as none: "--limit -5" would list everything.
  if (options.limit && *options.limit < 0) {
    throw Error(fmt::format("{}: --limit {} must be 0 or more", command, *options.limit));
  }
  const auto non_negative = [&command](const std::optional<int>& value, const char* flag) {
    if (value && *value < 0) {
      throw Error(fmt::format("{}: {} {} must be 0 or more", command, flag, *value));
    }
  };
  non_negative(options.max_joints, "--max-joints");
  non_negative(options.max_prismatic, "--max-prismatic");
  filter.dof = options.dof;
  filter.legs = options.legs;
  filter.max_overconstraints = options.max_overconstraints;
  filter.max_leg_joints = options.max_joints;
  filter.max_leg_prismatic = options.max_prismatic;
  if (!options.leg_type.empty()) {
    try {
      filter.leg_type = catalog::NormalizeLegType(options.leg_type);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: --leg-type: {}", command, e.what()));
    }
  }
  if (!options.name.empty()) NameFilter(options.name, command, filter);
  filter.base = PresetOption(options.base, "--base", command);
  filter.platform = PresetOption(options.platform, "--platform", command);
  filter.listed_only = !options.all;
  filter.pure_only = options.pure;
  if (!options.actuated.empty()) {
    if (options.actuated != "base" && options.actuated != "any") {
      throw Error(fmt::format(
          "{}: --actuated '{}': expected base (the best scheme's motors all on the base) or "
          "any (some valid scheme)",
          command, options.actuated));
    }
    filter.actuated_base = options.actuated == "base";
    filter.actuated_any = true;
  }
  if (options.limit) filter.limit = *options.limit;
  return filter;
}

std::string ShellQuoted(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || std::string_view("._/+-").find(c) !=
                                                                   std::string_view::npos;
  });
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string QueryCommandText(const QueryOptions& options) {
  std::string text = "pocsynth query --db " + ShellQuoted(options.db);
  const auto add = [&text](const char* flag, const std::string& value) {
    if (!value.empty()) text += fmt::format(" {} {}", flag, ShellQuoted(value));
  };
  const auto add_number = [&text](const char* flag, const auto& value) {
    if (value) text += fmt::format(" {} {}", flag, *value);
  };
  add("--poc", options.poc);
  add_number("--dof", options.dof);
  add_number("--legs", options.legs);
  add_number("--max-overconstraints", options.max_overconstraints);
  add_number("--max-joints", options.max_joints);
  add_number("--max-prismatic", options.max_prismatic);
  add("--leg-type", options.leg_type);
  add("--name", options.name);
  add("--base", options.base);
  add("--platform", options.platform);
  if (options.all) text += " --all";
  if (options.pure) text += " --pure";
  add("--actuated", options.actuated);
  add_number("--limit", options.limit);
  return text;
}

}  // namespace pocsynth::cli
