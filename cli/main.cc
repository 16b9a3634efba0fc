// The pocsynth program: argument parsing and dispatch only.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/analysis_report.h"
#include "cli/bench_command.h"
#include "cli/draw_command.h"
#include "cli/export_command.h"
#include "cli/geometry_json.h"
#include "cli/enumerate_command.h"
#include "cli/merge_command.h"
#include "cli/query_command.h"
#include "cli/report_command.h"
#include "engine/error.h"
#include "engine/mechanism_geometry.h"
#include "engine/mechanism_json.h"
#include "engine/mobility.h"
#include "engine/screw_check.h"

namespace {

using namespace pocsynth;

struct AnalyzeOptions {
  std::string file;
  std::vector<std::string> legs;
  int leg_count = 0;
  bool leg_count_given = false;
  std::string base = "general";
  std::string platform = "general";
  std::string name;
  bool json = false;
  bool verify = false;
};

engine::MechanismSpec SpecFromOptions(const AnalyzeOptions& options) {
  if (!options.file.empty()) {
    if (!options.legs.empty()) {
      throw InvalidMechanism("analyze: give either FILE or --leg, not both");
    }
    return engine::ReadMechanismFile(options.file);
  }
  if (options.legs.empty()) throw InvalidMechanism("analyze: give FILE or at least one --leg");
  std::vector<std::string> chains = options.legs;
  if (options.leg_count_given) {
    if (options.leg_count < 1 || options.leg_count > 6) {
      throw InvalidMechanism("analyze: --legs must be 1..6");
    }
    if (chains.size() != 1) {
      throw InvalidMechanism("analyze: --legs N repeats one --leg; with several --leg, omit it");
    }
    chains.assign(options.leg_count, chains[0]);
  }
  return engine::SpecFromTexts(chains, options.base, options.platform, options.name);
}

int RunAnalyze(const AnalyzeOptions& options) {
  const engine::Mechanism mechanism(SpecFromOptions(options));
  const engine::PocResult poc = engine::AnalyzePoc(mechanism);
  std::optional<engine::NumericResult> numeric;
  if (options.verify) numeric = engine::CheckNumerically(mechanism);
  const engine::NumericResult* verified = numeric ? &*numeric : nullptr;
  if (options.json) {
    nlohmann::json report = cli::ReportJson(mechanism, poc, verified);
    report["geometry"] = cli::GeometryJson(mechanism, engine::DisplayRealisation(mechanism));
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << cli::ReportText(mechanism, poc, verified);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pocsynth: type synthesis of parallel mechanisms"};
  app.require_subcommand(1);
  AnalyzeOptions analyze;
  CLI::App* analyze_cmd = app.add_subcommand("analyze", "DOF and POC of one mechanism");
  analyze_cmd->add_option("file", analyze.file, "mechanism JSON file");
  // One value per occurrence, taken whole: CLI11 would otherwise read matrix
  // JSON ("[[8,2],[2,9]]") as a bracketed list and split it at the commas.
  analyze_cmd->add_option("--leg", analyze.legs, "a leg: chain notation or matrix JSON (repeatable)")
      ->allow_extra_args(false);
  CLI::Option* legs_option =
      analyze_cmd->add_option("--legs", analyze.leg_count, "number of copies of the one --leg");
  analyze_cmd->add_option("--base", analyze.base, "base arrangement: preset or matrix JSON");
  analyze_cmd->add_option("--platform", analyze.platform, "platform arrangement: preset or matrix JSON");
  analyze_cmd->add_option("--name", analyze.name, "name echoed in the output");
  analyze_cmd->add_flag("--json", analyze.json, "print one JSON object");
  analyze_cmd->add_flag("--verify", analyze.verify, "add the numeric screw-theory check");

  cli::EnumerateOptions enumerate;
  CLI::App* enumerate_cmd =
      app.add_subcommand("enumerate", "generate, analyse and catalogue mechanisms");
  enumerate_cmd->add_option("--db", enumerate.db, "catalogue file (SQLite)");
  enumerate_cmd->add_option("--legs", enumerate.legs, "leg count: N or N-M (1..6)");
  enumerate_cmd->add_option("--max-joints", enumerate.max_joints, "joints per leg, at most (1..6)");
  enumerate_cmd->add_option("--target", enumerate.target,
                            "target-driven synthesis with mixed legs, e.g. 1T2R");
  enumerate_cmd->add_option("--threads", enumerate.threads, "threads (default: every core)");
  enumerate_cmd->add_flag("--resume", enumerate.resume, "continue an interrupted run");
  enumerate_cmd->add_option("--verify", enumerate.verify,
                            "numeric check on: mobile (default), all, none");
  enumerate_cmd->add_option("--with-leg", enumerate.with_legs,
                            "add this leg (chain) to the generated ones (repeatable)")
      ->allow_extra_args(false);
  enumerate_cmd->add_option("--shard", enumerate.shard,
                            "i/N: only part i (0-based) of N balanced parts of the job");

  cli::QueryOptions query;
  CLI::App* query_cmd = app.add_subcommand("query", "list catalogued mechanisms, simplest first");
  query_cmd->add_option("--db", query.db, "catalogue file");
  query_cmd->add_option("--poc", query.poc, "platform motion, e.g. 3T, 1T2R");
  query_cmd->add_option("--dof", query.dof, "degrees of freedom");
  query_cmd->add_option("--legs", query.legs, "number of legs");
  query_cmd->add_option("--limit", query.limit, "at most this many rows");
  auto* json_flag = query_cmd->add_flag("--json", query.json, "print a JSON array");
  query_cmd->add_flag("--csv", query.csv, "print CSV (deterministic: a digest of the catalogue)")
      ->excludes(json_flag);

  std::string merge_out;
  std::vector<std::string> merge_shards;
  CLI::App* merge_cmd = app.add_subcommand("merge", "combine shard catalogues into one");
  merge_cmd->add_option("out", merge_out, "the merged catalogue (a new file)")->required();
  merge_cmd->add_option("shards", merge_shards, "the shard catalogues")->required();

  cli::BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "time the enumeration stages on a fixed job");
  bench_cmd->add_option("--threads", bench.threads, "threads (default: every core)");
  bench_cmd->add_flag("--json", bench.json, "print one JSON object");

  cli::DrawOptions draw;
  CLI::App* draw_cmd = app.add_subcommand("draw", "an SVG picture of the mechanism's realisation");
  cli::AddMechanismInputOptions(*draw_cmd, draw.input);
  draw_cmd->add_option("-o,--output", draw.out, "the SVG file to write");
  draw_cmd->add_flag("--animate", draw.animate, "move the platform along its finite motion");

  cli::ExportOptions export_options;
  CLI::App* export_cmd = app.add_subcommand("export", "a simulator model of the mechanism");
  cli::AddMechanismInputOptions(*export_cmd, export_options.input);
  export_cmd->add_option("-o,--output", export_options.out, "the model file to write");
  export_cmd->add_flag("--mjcf", export_options.mjcf, "MuJoCo MJCF XML");

  cli::ReportOptions report;
  CLI::App* report_cmd =
      app.add_subcommand("report", "an offline HTML page of a query's rows with drawings");
  report_cmd->add_option("--db", report.db, "catalogue file");
  report_cmd->add_option("--poc", report.poc, "platform motion, e.g. 1T2R");
  report_cmd->add_option("--dof", report.dof, "degrees of freedom");
  report_cmd->add_option("--legs", report.legs, "number of legs");
  report_cmd->add_option("--limit", report.limit, "at most this many rows (default 20)");
  report_cmd->add_option("-o,--output", report.out, "the HTML file to write");
  report_cmd->add_flag("--animate", report.animate, "animated drawings");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pocsynth: %s\n", e.what());
    return 2;
  }
  try {
    analyze.leg_count_given = legs_option->count() > 0;
    if (analyze_cmd->parsed()) return RunAnalyze(analyze);
    if (enumerate_cmd->parsed()) return cli::RunEnumerate(enumerate);
    if (query_cmd->parsed()) return cli::RunQuery(query);
    if (merge_cmd->parsed()) return cli::RunMerge(merge_out, merge_shards);
    if (bench_cmd->parsed()) return cli::RunBench(bench);
    if (draw_cmd->parsed()) return cli::RunDraw(draw);
    if (export_cmd->parsed()) return cli::RunExport(export_options);
    if (report_cmd->parsed()) return cli::RunReport(report);
  } catch (const InvalidMechanism& e) {
    std::fprintf(stderr, "pocsynth: %s\n", e.what());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "pocsynth: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pocsynth: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
