// Wiring of report: the query's rows, a drawing per row, the page.
#include "cli/report_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "catalog/catalogue_reader.h"
#include "catalog/entry_mechanism.h"
#include "catalog/motion_label.h"
#include "cli/count_text.h"
#include "cli/draw_command.h"
#include "cli/enumerate_command.h"
#include "cli/mechanism_input.h"
#include "cli/query_command.h"
#include "draw/html_report.h"
#include "engine/error.h"

namespace pocsynth::cli {

namespace {

// The analyze command of a row, with --leg options (what analyze reads on
// every branch of the program).
std::string AnalyzeCommand(const catalog::CatalogueEntry& entry) {
  std::string command = "pocsynth analyze";
  const bool symmetric = std::all_of(entry.legs.begin(), entry.legs.end(), [&](const auto& leg) {
    return leg.id == entry.legs.front().id;
  });
  if (symmetric) {
    command += " --leg " + ShellQuoted(entry.legs.front().chain);
    if (entry.legs.size() > 1) command += fmt::format(" --legs {}", entry.legs.size());
  } else {
    for (const auto& leg : entry.legs) command += " --leg " + ShellQuoted(leg.chain);
  }
  if (entry.mechanism.base != engine::ArrangementPreset::kGeneral) {
    command += fmt::format(" --base {}", engine::PresetName(entry.mechanism.base));
  }
  if (entry.mechanism.platform != engine::ArrangementPreset::kGeneral) {
    command += fmt::format(" --platform {}", engine::PresetName(entry.mechanism.platform));
  }
  return command + " --verify";
}

}  // namespace

int RunReport(const ReportOptions& options) {
  if (options.out.empty()) throw InvalidMechanism("report: give -o FILE.html");
  const QueryOptions& query_options = options.query;
  if (!std::filesystem::exists(query_options.db)) {
    throw Error(fmt::format("report: {}: no such catalogue", query_options.db));
  }
  if (!query_options.group_by.empty()) throw Error("report: --group-by is query's alone");
  // query's filter, so that the page lists exactly query's rows.
  const catalog::Filter filter = FilterOf(query_options, "report");
  const engine::GeometryChoice geometry = GeometryChoiceOf(options.geometry, "report");
  const std::string query = QueryCommandText(query_options);
  catalog::CatalogueReader reader(query_options.db);
  std::vector<draw::ReportRow> rows;
  for (const catalog::CatalogueEntry& entry : reader.Query(filter)) {
    const catalog::MechanismRow& m = entry.mechanism;
    draw::ReportRow row;
    row.heading = fmt::format("#{}  {}", m.id, entry.notation);
    // Captioned with the row's notation, as `query` prints the row.
    engine::MechanismSpec spec = catalog::SpecOfEntry(entry);
    spec.name = entry.notation;
    row.svg = DrawSpec(spec, options.animate, geometry).svg;
    row.results.push_back(fmt::format("DOF {}, POC {}, loops xi {}, overconstraints {}", m.dof,
                                      entry.label, fmt::join(m.loop_xi, " "),
                                      m.overconstraints()));
    // The words `query` prints (README glossary).
    row.results.push_back(
        m.numeric ? fmt::format("{}, {}", RowNumericText(m),
                                m.numeric->full_cycle ? "full-cycle" : "not full-cycle")
                  : std::string("numeric check: not run"));
    row.results.push_back(RowActuationText(m));
    row.command = AnalyzeCommand(entry);
    rows.push_back(std::move(row));
  }
  std::ofstream file(options.out, std::ios::binary);
  file << draw::HtmlReport("pocsynth catalogue: " + query_options.db, query, rows);
  file.close();
  if (!file) throw Error(fmt::format("report: {}: cannot write the file", options.out));
  std::cout << fmt::format("{} -> {}\n", CountText(rows.size(), "mechanism"), options.out);
  return 0;
}

}  // namespace pocsynth::cli
