// The query command: a filter for the reader, then one of three printers.
#include "cli/query_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "cli/enumerate_command.h"
#include "engine/error.h"

namespace pocsynth::cli {

namespace {

const char* MobilityClassName(catalog::MobilityClass mobility_class) {
  switch (mobility_class) {
    case catalog::MobilityClass::kRegular: return "regular";
    case catalog::MobilityClass::kShaky: return "shaky";
    case catalog::MobilityClass::kSingular: return "singular";
  }
  return "?";
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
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
                        {"notation", entry.notation},
                        {"legs", legs},
                        {"loops", m.loop_xi},
                        {"overconstraints", m.overconstraints()},
                        {"joints", m.joints}};
  const catalog::MobilityRow& mobility = m.mobility;
  out["mobility"] = {
      {"class", MobilityClassName(mobility.mobility_class)},
      {"instantaneous",
       {{"dof", mobility.instantaneous_dof},
        {"t", mobility.instantaneous_t},
        {"r", mobility.instantaneous_r},
        {"label", engine::MotionLabel(mobility.instantaneous_t, mobility.instantaneous_r)}}},
      {"internal_dof", mobility.internal_dof},
      {"pure", mobility.pure}};
  if (m.numeric) {
    out["numeric"] = {{"dof", m.numeric->dof},
                      {"t", m.numeric->t},
                      {"r", m.numeric->r},
                      {"full_cycle", m.numeric->full_cycle},
                      {"agrees", m.numeric->agrees}};
  }
  return out;
}

// "; shaky: 3 instantaneous DOF 1T2R" where the row is not regular: the
// first-order figures, which differ from the finite result, named as such.
std::string MobilityNote(const catalog::MobilityRow& mobility) {
  if (mobility.mobility_class == catalog::MobilityClass::kRegular) return "";
  return fmt::format("; {}: {} instantaneous DOF {}", MobilityClassName(mobility.mobility_class),
                     mobility.instantaneous_dof,
                     engine::MotionLabel(mobility.instantaneous_t, mobility.instantaneous_r));
}

}  // namespace

int RunQuery(const QueryOptions& options) {
  if (!std::filesystem::exists(options.db)) {
    throw Error(fmt::format("query: {}: no such catalogue", options.db));
  }
  catalog::Filter filter;
  if (!options.poc.empty()) {
    const auto [t, r] = ParseMotionLabel(options.poc);
    filter.t = t;
    filter.r = r;
  }
  // SQLite reads a negative LIMIT as none: "--limit -5" would list everything.
  if (options.limit && *options.limit < 0) {
    throw Error(fmt::format("query: --limit {} must be 0 or more", *options.limit));
  }
  filter.dof = options.dof;
  filter.legs = options.legs;
  if (options.limit) filter.limit = *options.limit;
  catalog::CatalogueReader reader(options.db);
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    reader.ForEach(filter, [&out](const catalog::CatalogueEntry& e) { out.push_back(EntryJson(e)); });
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (options.csv) {
    std::cout << "id,legs,joints,dof,t,r,label,base,platform,notation,loops,numeric_dof,"
                 "numeric_t,numeric_r,full_cycle,agrees,mobility_class,instantaneous_dof,"
                 "instantaneous_t,instantaneous_r,internal_dof,pure\n";
    reader.ForEach(filter, [](const catalog::CatalogueEntry& e) {
      const auto& m = e.mechanism;
      std::string loops;
      for (std::size_t j = 0; j < m.loop_xi.size(); ++j) {
        loops += (j ? " " : "") + std::to_string(m.loop_xi[j]);
      }
      std::cout << fmt::format("{},{},{},{},{},{},{},{},{},{},{},", m.id, m.leg_count(), m.joints,
                               m.dof, m.t, m.r, e.label, engine::PresetName(m.base),
                               engine::PresetName(m.platform), CsvField(e.notation), loops);
      if (m.numeric) {
        std::cout << fmt::format("{},{},{},{},{},", m.numeric->dof, m.numeric->t, m.numeric->r,
                                 m.numeric->full_cycle ? 1 : 0, m.numeric->agrees ? 1 : 0);
      } else {
        std::cout << ",,,,,";
      }
      const catalog::MobilityRow& mobility = m.mobility;
      std::cout << fmt::format("{},{},{},{},{},{}\n", MobilityClassName(mobility.mobility_class),
                               mobility.instantaneous_dof, mobility.instantaneous_t,
                               mobility.instantaneous_r, mobility.internal_dof,
                               mobility.pure ? 1 : 0);
    });
    return 0;
  }
  std::int64_t count = 0;
  reader.ForEach(filter, [&count](const catalog::CatalogueEntry& e) {
    const auto& m = e.mechanism;
    std::string numeric = "not verified";
    if (m.numeric) {
      numeric = fmt::format("numeric DOF {} {}{}", m.numeric->dof,
                            engine::MotionLabel(m.numeric->t, m.numeric->r),
                            m.numeric->agrees ? ", agrees" : ", DISAGREES");
    }
    std::cout << fmt::format("{:>8}  DOF {}  {:<5} {}  ({}{})\n", m.id, m.dof, e.label,
                             e.notation, numeric, MobilityNote(m.mobility));
    ++count;
  });
  std::cout << fmt::format("{} mechanisms\n", count);
  return 0;
}

}  // namespace pocsynth::cli
