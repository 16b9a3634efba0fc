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
#include "cli/enumerate_command.h"
#include "cli/export_command.h"
#include "cli/geometry_json.h"
#include "cli/merge_command.h"
#include "cli/program_version.h"
#include "cli/query_command.h"
#include "cli/report_command.h"
#include "engine/error.h"
#include "engine/model/topology.h"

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

// Every command's options and its CLI11 handles: filled by parsing, read by
// the dispatch in main.
struct Commands {
  cli::AnalyzeOptions analyze;
  CLI::App* analyze_cmd = nullptr;
  cli::EnumerateOptions enumerate;
  CLI::App* enumerate_cmd = nullptr;
  CLI::Option* enumerate_legs = nullptr;
  CLI::Option* enumerate_joints = nullptr;
  cli::QueryOptions query;
  CLI::App* query_cmd = nullptr;
  std::string merge_out;
  std::vector<std::string> merge_shards;
  CLI::App* merge_cmd = nullptr;
  cli::BenchOptions bench;
  CLI::App* bench_cmd = nullptr;
  cli::DrawOptions draw;
  CLI::App* draw_cmd = nullptr;
  cli::ExportOptions export_options;
  CLI::App* export_cmd = nullptr;
  cli::ReportOptions report;
  CLI::App* report_cmd = nullptr;
};

void AddAnalyze(CLI::App& app, Commands& c) {
  c.analyze_cmd = app.add_subcommand("analyze", "DOF and POC of one mechanism");
  c.analyze_cmd->option_defaults()->always_capture_default();
  cli::AddMechanismInputOptions(*c.analyze_cmd, c.analyze.input);
  // The same options as draw's and export's; two say what analyze does with them.
  c.analyze_cmd->get_option("--id")->description("the catalogue row to analyse again, with --db");
  c.analyze_cmd->get_option("--name")->description("name echoed in the output");
  c.analyze_cmd->add_flag("--json", c.analyze.json, "print one JSON object");
  c.analyze_cmd->add_flag("--verify", c.analyze.verify,
                        "add the numeric screw-theory check (always run for a verified "
                        "catalogue row)");
  c.analyze_cmd->add_option("--actuated", c.analyze.actuated,
                          "driven joints to check: L1.J3,L2.J3,L3.J3 or the compact form 3/3/3 "
                          "(per leg the driven joint positions, '-' for none); valid when, "
                          "with them locked, the platform cannot move");
  Examples(c.analyze_cmd,
           {"pocsynth analyze --leg \"R||R||R||P\" --legs 3 --base coplanar --platform coplanar",
            "pocsynth analyze --leg U-P-S --legs 6 --actuated 3/3/3/3/3/3"});

}

void AddEnumerate(CLI::App& app, Commands& c) {
  c.enumerate_cmd =
      app.add_subcommand("enumerate", "generate, analyse and catalogue mechanisms");
  c.enumerate_cmd->option_defaults()->always_capture_default();
  c.enumerate_cmd->add_option("--db", c.enumerate.db, "catalogue file (SQLite)");
  c.enumerate_legs =
      c.enumerate_cmd->add_option("--legs", c.enumerate.legs,
                                fmt::format("leg count: N or N-M (1..{})", engine::kMaxLegs));
  c.enumerate_joints = c.enumerate_cmd->add_option(
      "--max-joints", c.enumerate.max_joints,
      fmt::format("joints per leg, at most (1..{})", engine::kMaxLegJoints));
  c.enumerate_cmd->add_option("--target", c.enumerate.target,
                            "target-driven synthesis with mixed legs, e.g. 1T2R: only the "
                            "mechanisms whose platform motion is the target are stored (empty: "
                            "every symmetric mechanism)");
  c.enumerate_cmd->add_option("--threads", c.enumerate.threads, "threads (0: every core)");
  c.enumerate_cmd->add_flag("--resume", c.enumerate.resume, "continue an interrupted run");
  c.enumerate_cmd->add_option("--verify", c.enumerate.verify,
                            "numeric check on: mobile, all, none");
  c.enumerate_cmd->add_option("--with-leg", c.enumerate.with_legs,
                            "add this leg (chain) to the generated ones (repeatable)")
      ->allow_extra_args(false);
  c.enumerate_cmd->add_option("--shard", c.enumerate.shard,
                            "i/N: only part i (0-based) of N balanced parts of the job "
                            "(empty: the whole job)");
  c.enumerate_cmd->add_option(
      "--screen", c.enumerate.screen,
      "symbolic POC screen: on (with --target, drop before any realisation the candidates "
      "whose first-order POC, decided from the leg codes, has fewer translations or rotations "
      "than the target), off, or compare (analyse every candidate and compare the decided "
      "ones with the twist-space route)");
  Example(c.enumerate_cmd, "pocsynth enumerate --db catalogue.db --legs 3 --max-joints 4");

}

// The filters of `query`, which `report` takes too (one listing: report
// shows exactly query's rows for the same arguments).
void AddQueryFilterOptions(CLI::App& command, cli::QueryOptions& query) {
  command.add_option("--db", query.db, "catalogue file");
  command.add_option("--poc", query.poc, "platform motion, e.g. 3T, 1T2R (empty: any)");
  command.add_option("--dof", query.dof, "degrees of freedom (default: any)");
  command.add_option("--legs", query.legs, "number of legs (default: any)");
  command.add_option("--max-overconstraints", query.max_overconstraints,
                        "at most this many overconstraints (default: any)");
  command.add_option("--max-joints", query.max_joints,
                        "every leg has at most this many joints (default: any)");
  command.add_option("--max-prismatic", query.max_prismatic,
                        "every leg has at most this many prismatic joints (default: any)");
  command.add_option("--leg-type", query.leg_type,
                        "every leg's joint letters base to platform, e.g. RRPRR (C, U, S "
                        "read as RP, RR, RRR; empty: any)");
  command.add_option("--name", query.name,
                        "the rows with the legs of a literature mechanism of examples/, in any "
                        "arrangement, e.g. 3-RPS, \"Tsai 3-UPU\" (equal legs only)");
  command.add_option("--base", query.base, "base preset, e.g. coplanar (empty: any)");
  command.add_option("--platform", query.platform, "platform preset (empty: any)");
  command.add_flag("--all", query.all,
                      "every stored row (default: the listed rows: their declared relations kept by a "
                      "motion, mobile, of a generic geometry, decided, regular, free of degenerate "
                      "geometry; query --csv and "
                      "--json say listed and hidden_reason per row)");
  command.add_flag("--pure", query.pure,
                      "only rows whose platform motion is a displacement subgroup (pure)");
  command.add_option("--actuated", query.actuated,
                        "base: only rows whose best actuation scheme drives first joints only "
                        "(motors on the base); any: only rows with a valid scheme");
}

void AddQuery(CLI::App& app, Commands& c) {
  c.query_cmd = app.add_subcommand("query", "list catalogued mechanisms, simplest first");
  c.query_cmd->option_defaults()->always_capture_default();
  AddQueryFilterOptions(*c.query_cmd, c.query);
  c.query_cmd->add_option("--group-by", c.query.group_by,
                        "type: one line per type with its count and first id (empty: rows)");
  c.query_cmd->add_option("--limit", c.query.limit, "at most this many rows or types (default: all)");
  auto* json_flag = c.query_cmd->add_flag("--json", c.query.json, "print a JSON array");
  c.query_cmd->add_flag("--csv", c.query.csv,
                      "print CSV (with --all, deterministic: a digest of the catalogue)")
      ->excludes(json_flag);
  Examples(c.query_cmd,
           {"pocsynth query --db catalogue.db --poc 1T2R --legs 3 --max-prismatic 1 --limit 10",
            "pocsynth query --db catalogue.db --actuated base --poc 3T --legs 3 --limit 5"});

}

// draw's, export's and report's --geometry.
void AddGeometryOption(CLI::App& command, std::string& geometry) {
  command
      .add_option("--geometry", geometry,
                  "presentation: equal legs at equal angles about z, platform above the base, "
                  "checked to move as the generic realisation does (else the generic one, "
                  "and the caption says why); generic: the numeric check's random realisation")
      ->capture_default_str();
}

// merge, bench, draw, export, report.
void AddOtherCommands(CLI::App& app, Commands& c) {
  c.merge_cmd = app.add_subcommand("merge", "combine shard catalogues into one");
  c.merge_cmd->add_option("out", c.merge_out, "the merged catalogue (a new file)")->required();
  c.merge_cmd->add_option("shards", c.merge_shards, "the shard catalogues")->required();
  Example(c.merge_cmd, "pocsynth merge all.db shard_0_of_2.db shard_1_of_2.db");

  c.bench_cmd = app.add_subcommand("bench", "time the enumeration stages on a fixed job");
  c.bench_cmd->option_defaults()->always_capture_default();
  c.bench_cmd->add_option("--threads", c.bench.threads, "threads (0: every core)");
  c.bench_cmd->add_flag("--json", c.bench.json, "print one JSON object");
  Example(c.bench_cmd, "pocsynth bench --threads 2 --json");

  c.draw_cmd = app.add_subcommand("draw", "an SVG picture of the mechanism's realisation");
  cli::AddMechanismInputOptions(*c.draw_cmd, c.draw.input);
  c.draw_cmd->add_option("-o,--output", c.draw.out, "the SVG file to write");
  c.draw_cmd->add_flag("--animate", c.draw.animate, "move the platform along its finite motion");
  AddGeometryOption(*c.draw_cmd, c.draw.geometry);
  Examples(c.draw_cmd, {"pocsynth draw --mechanism Tricept -o tricept.svg",
                        "pocsynth draw --db catalogue.db --id 8924 --animate -o row.svg"});

  c.export_cmd = app.add_subcommand("export", "a simulator model of the mechanism");
  cli::AddMechanismInputOptions(*c.export_cmd, c.export_options.input);
  c.export_cmd->add_option("-o,--output", c.export_options.out, "the model file to write");
  c.export_cmd->add_flag("--mjcf", c.export_options.mjcf, "MuJoCo MJCF XML");
  AddGeometryOption(*c.export_cmd, c.export_options.geometry);
  Example(c.export_cmd, "pocsynth export --mjcf examples/3-rps-hunt.json -o 3-rps.xml");

  c.report_cmd =
      app.add_subcommand("report", "an offline HTML page of a query's rows with drawings");
  c.report_cmd->option_defaults()->always_capture_default();
  AddQueryFilterOptions(*c.report_cmd, c.report.query);
  c.report_cmd->add_option("--limit", c.report.query.limit, "at most this many rows (default 20)");
  c.report_cmd->add_option("-o,--output", c.report.out, "the HTML file to write");
  c.report_cmd->add_flag("--animate", c.report.animate, "animated drawings");
  AddGeometryOption(*c.report_cmd, c.report.geometry);
  Example(c.report_cmd,
          "pocsynth report --db catalogue.db --poc 3T --legs 3 --limit 10 -o 3t.html");

}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pocsynth: type synthesis of parallel mechanisms (POC equations, numeric screw "
               "check, SQLite catalogue)"};
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", cli::ProgramVersion());
  app.require_subcommand(1);
  Example(&app,
          "pocsynth analyze examples/tricept.json --verify   (see `pocsynth COMMAND --help`)");

  Commands c;
  AddAnalyze(app, c);
  AddEnumerate(app, c);
  AddQuery(app, c);
  AddOtherCommands(app, c);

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
    c.enumerate.limits_given = c.enumerate_legs->count() > 0 && c.enumerate_joints->count() > 0;
    if (c.analyze_cmd->parsed()) return cli::RunAnalyze(c.analyze);
    if (c.enumerate_cmd->parsed()) return cli::RunEnumerate(c.enumerate);
    if (c.query_cmd->parsed()) return cli::RunQuery(c.query);
    if (c.merge_cmd->parsed()) return cli::RunMerge(c.merge_out, c.merge_shards);
    if (c.bench_cmd->parsed()) return cli::RunBench(c.bench);
    if (c.draw_cmd->parsed()) return cli::RunDraw(c.draw);
    if (c.export_cmd->parsed()) return cli::RunExport(c.export_options);
    if (c.report_cmd->parsed()) return cli::RunReport(c.report);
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
