// The pocsynth program: argument parsing and dispatch only.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/analyze_command.h"
#include "cli/bench_command.h"
#include "cli/draw_command.h"
#include "cli/export_command.h"
#include "cli/geometry_json.h"
#include "cli/enumerate_command.h"
#include "cli/merge_command.h"
#include "cli/program_version.h"
#include "cli/query_command.h"
#include "cli/report_command.h"
#include "engine/error.h"
#include "engine/topology.h"

namespace {

using namespace pocsynth;

// Every --help names each option's default (CLI11 prints the captured value)
// and ends with one example.
void Examples(CLI::App* app, const std::vector<std::string>& examples) {
  std::string footer = examples.size() == 1 ? "Example:" : "Examples:";
  for (const std::string& example : examples) footer += "\n  " + example;
  app->footer(footer);
}

void Example(CLI::App* app, const std::string& example) { Examples(app, {example}); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pocsynth: type synthesis of parallel mechanisms (POC equations, numeric screw "
               "check, SQLite catalogue)"};
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", cli::ProgramVersion());
  app.require_subcommand(1);
  Example(&app,
          "pocsynth analyze examples/tricept.json --verify   (see `pocsynth COMMAND --help`)");

  cli::AnalyzeOptions analyze;
  CLI::App* analyze_cmd = app.add_subcommand("analyze", "DOF and POC of one mechanism");
  analyze_cmd->option_defaults()->always_capture_default();
  analyze_cmd->add_option("file", analyze.file, "mechanism JSON file");
  // One value per occurrence, taken whole: CLI11 would otherwise read matrix
  // JSON ("[[8,2],[2,9]]") as a bracketed list and split it at the commas.
  analyze_cmd->add_option("--leg", analyze.legs, "a leg: chain notation or matrix JSON (repeatable)")
      ->allow_extra_args(false);
  CLI::Option* legs_option =
      analyze_cmd->add_option("--legs", analyze.leg_count, "number of copies of the one --leg");
  analyze_cmd->add_option("--base", analyze.base, "base arrangement: preset or matrix JSON");
  analyze_cmd->add_option("--platform", analyze.platform, "platform arrangement: preset or matrix JSON");
  analyze_cmd->add_option("--mechanism", analyze.mechanism,
                          "a mechanism in the notation `query` prints, e.g. "
                          "\"3-R||R||R||P, base coplanar\"");
  analyze_cmd->add_option("--db", analyze.db, "catalogue file, with --id");
  analyze_cmd->add_option("--id", analyze.id, "the catalogue row to analyse again");
  analyze_cmd->add_option("--name", analyze.name, "name echoed in the output");
  analyze_cmd->add_flag("--json", analyze.json, "print one JSON object");
  analyze_cmd->add_flag("--verify", analyze.verify,
                        "add the numeric screw-theory check (always run for a verified "
                        "catalogue row)");
  analyze_cmd->add_option("--actuated", analyze.actuated,
                          "driven joints to check: L1.J3,L2.J3,L3.J3 or the compact form 3/3/3 "
                          "(per leg the driven joint positions, '-' for none); valid when, "
                          "with them locked, the platform cannot move");
  Examples(analyze_cmd,
           {"pocsynth analyze --leg \"R||R||R||P\" --legs 3 --base coplanar --platform coplanar",
            "pocsynth analyze --leg U-P-S --legs 6 --actuated 3/3/3/3/3/3"});

  cli::EnumerateOptions enumerate;
  CLI::App* enumerate_cmd =
      app.add_subcommand("enumerate", "generate, analyse and catalogue mechanisms");
  enumerate_cmd->option_defaults()->always_capture_default();
  enumerate_cmd->add_option("--db", enumerate.db, "catalogue file (SQLite)");
  CLI::Option* enumerate_legs =
      enumerate_cmd->add_option("--legs", enumerate.legs,
                                fmt::format("leg count: N or N-M (1..{})", engine::kMaxLegs));
  CLI::Option* enumerate_joints = enumerate_cmd->add_option(
      "--max-joints", enumerate.max_joints,
      fmt::format("joints per leg, at most (1..{})", engine::kMaxLegJoints));
  enumerate_cmd->add_option("--target", enumerate.target,
                            "target-driven synthesis with mixed legs, e.g. 1T2R (empty: every "
                            "symmetric mechanism)");
  enumerate_cmd->add_option("--threads", enumerate.threads, "threads (0: every core)");
  enumerate_cmd->add_flag("--resume", enumerate.resume, "continue an interrupted run");
  enumerate_cmd->add_option("--verify", enumerate.verify,
                            "numeric check on: mobile, all, none");
  enumerate_cmd->add_option("--with-leg", enumerate.with_legs,
                            "add this leg (chain) to the generated ones (repeatable)")
      ->allow_extra_args(false);
  enumerate_cmd->add_option("--shard", enumerate.shard,
                            "i/N: only part i (0-based) of N balanced parts of the job "
                            "(empty: the whole job)");
  Example(enumerate_cmd, "pocsynth enumerate --db catalogue.db --legs 3 --max-joints 4");

  cli::QueryOptions query;
  CLI::App* query_cmd = app.add_subcommand("query", "list catalogued mechanisms, simplest first");
  query_cmd->option_defaults()->always_capture_default();
  query_cmd->add_option("--db", query.db, "catalogue file");
  query_cmd->add_option("--poc", query.poc, "platform motion, e.g. 3T, 1T2R (empty: any)");
  query_cmd->add_option("--dof", query.dof, "degrees of freedom (default: any)");
  query_cmd->add_option("--legs", query.legs, "number of legs (default: any)");
  query_cmd->add_option("--max-overconstraints", query.max_overconstraints,
                        "at most this many overconstraints (default: any)");
  query_cmd->add_option("--max-joints", query.max_joints,
                        "every leg has at most this many joints (default: any)");
  query_cmd->add_option("--max-prismatic", query.max_prismatic,
                        "every leg has at most this many prismatic joints (default: any)");
  query_cmd->add_option("--leg-type", query.leg_type,
                        "every leg's joint letters base to platform, e.g. RRPRR (C, U, S "
                        "read as RP, RR, RRR; empty: any)");
  query_cmd->add_option("--base", query.base, "base preset, e.g. coplanar (empty: any)");
  query_cmd->add_option("--platform", query.platform, "platform preset (empty: any)");
  query_cmd->add_flag("--all", query.all,
                      "every stored row (default: only mobile, regular rows free of degenerate "
                      "geometry)");
  query_cmd->add_flag("--pure", query.pure,
                      "only rows whose platform motion is a displacement subgroup (pure)");
  query_cmd->add_option("--actuated", query.actuated,
                        "base: only rows whose best actuation scheme drives first joints only "
                        "(motors on the base); any: only rows with a valid scheme");
  query_cmd->add_option("--group-by", query.group_by,
                        "type: one line per type with its count and first id (empty: rows)");
  query_cmd->add_option("--limit", query.limit, "at most this many rows or types (default: all)");
  auto* json_flag = query_cmd->add_flag("--json", query.json, "print a JSON array");
  query_cmd->add_flag("--csv", query.csv,
                      "print CSV (with --all, deterministic: a digest of the catalogue)")
      ->excludes(json_flag);
  Examples(query_cmd,
           {"pocsynth query --db catalogue.db --poc 1T2R --legs 3 --max-prismatic 1 --limit 10",
            "pocsynth query --db catalogue.db --actuated base --poc 3T --legs 3 --limit 5"});

  std::string merge_out;
  std::vector<std::string> merge_shards;
  CLI::App* merge_cmd = app.add_subcommand("merge", "combine shard catalogues into one");
  merge_cmd->add_option("out", merge_out, "the merged catalogue (a new file)")->required();
  merge_cmd->add_option("shards", merge_shards, "the shard catalogues")->required();
  Example(merge_cmd, "pocsynth merge all.db shard_0_of_2.db shard_1_of_2.db");

  cli::BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "time the enumeration stages on a fixed job");
  bench_cmd->option_defaults()->always_capture_default();
  bench_cmd->add_option("--threads", bench.threads, "threads (0: every core)");
  bench_cmd->add_flag("--json", bench.json, "print one JSON object");
  Example(bench_cmd, "pocsynth bench --threads 2 --json");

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
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pocsynth: %s\n", e.what());
    return 2;
  }
  try {
    analyze.leg_count_given = legs_option->count() > 0;
    enumerate.limits_given = enumerate_legs->count() > 0 && enumerate_joints->count() > 0;
    if (analyze_cmd->parsed()) return cli::RunAnalyze(analyze);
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
