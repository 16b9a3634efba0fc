// The bench command: the enumerate job's own stages, timed, on a fixed job.
#include "cli/bench_command.h"

#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_writer.h"
#include "catalog/enumeration_sink.h"
#include "cli/program_version.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/pipeline.h"
#include "enumerate/symbolic_screen.h"
#include "catalog/motion_label.h"

namespace pocsynth::cli {

namespace {

constexpr int kLegs = 3;
constexpr int kMaxJoints = 4;

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Only counts what reaches the writer stage (the analysis-only run).
class CountingSink : public enumerate::BatchSink {
 public:
  void WriteBatch(const std::vector<enumerate::AnalysedItem>& items, std::uint64_t,
                  std::uint64_t) override {
    rows += items.size();
  }
  std::uint64_t rows = 0;
};

long PeakRssBytes() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024L;  // kilobytes on Linux
}

}  // namespace

namespace {

// The bench's five runs of the one workload, and the catalogue sizes.
struct Measured {
  std::size_t legs = 0;
  double legs_seconds = 0;
  std::uint64_t mechanisms = 0;
  double analyse_seconds = 0, store_seconds = 0, first_order_seconds = 0, verify_seconds = 0,
         unactuated_seconds = 0;
  enumerate::PipelineSummary stored, verified;
  std::uintmax_t legs_bytes = 0, bytes = 0, verified_bytes = 0;
  // The symbolic screen: its table's fill, one pass over the job, its tally.
  double screen_table_seconds = 0, screen_seconds = 0;
  int screen_codes = 0;
  enumerate::ScreenTally screen;
};

// The first-order motions the screen's drop shares are reported for.
constexpr std::array<std::pair<int, int>, 4> kScreenTargets = {
    {{3, 0}, {2, 1}, {1, 2}, {0, 3}}};

Measured Measure(int threads) {
  Measured m;
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("pocsynth_bench_{}", static_cast<long>(::getpid()));
  std::filesystem::create_directories(dir);

  auto start = std::chrono::steady_clock::now();
  const enumerate::JobLegs legs = enumerate::BuildJobLegs(kMaxJoints);
  m.legs_seconds = Since(start);
  m.legs = legs.generated.size();
  const enumerate::SymmetricSource source(legs.table.summaries, kLegs, kLegs);
  m.mechanisms = source.size();

  // The screen: the table once, then passes over the job until 0.2 s have
  // gone (one pass takes about a millisecond).
  start = std::chrono::steady_clock::now();
  const enumerate::SymbolicScreen screen(legs.table, kLegs, kLegs, threads);
  m.screen_table_seconds = Since(start);
  m.screen_codes = screen.code_count();
  int passes = 0;
  start = std::chrono::steady_clock::now();
  do {
    m.screen = enumerate::TallyScreen(source, 0, source.size(), screen, threads);
    ++passes;
  } while (Since(start) < 0.2);
  m.screen_seconds = Since(start) / passes;

  auto run = [&](bool verify, bool store, const std::string& name, bool finite = true,
                 bool actuation = true) {
    std::unique_ptr<catalog::CatalogueWriter> writer;
    std::vector<std::int64_t> ids;
    std::unique_ptr<enumerate::BatchSink> sink = std::make_unique<CountingSink>();
    if (store) {
      catalog::WriterOptions writer_options;
      writer_options.program_version = ProgramVersion();
      writer = std::make_unique<catalog::CatalogueWriter>((dir / (name + ".db")).string(),
                                                          writer_options);
      ids = catalog::AddJobLegs(*writer, legs);
      writer->CommitBatch(0);
      sink = std::make_unique<catalog::CatalogueSink>(*writer, ids, 0);
    }
    enumerate::PipelineOptions pipeline;
    pipeline.threads = threads;
    pipeline.end = source.size();
    using engine::RunWhen;
    pipeline.analysis.numeric_check = verify ? RunWhen::kIfMobile : RunWhen::kNever;
    pipeline.analysis.finite_mobility = finite;
    pipeline.analysis.actuation = actuation ? RunWhen::kIfMobile : RunWhen::kNever;
    const auto t0 = std::chrono::steady_clock::now();
    const auto summary = enumerate::RunPipeline(source, legs.table, *sink, pipeline);
    if (writer) {
      static_cast<catalog::CatalogueSink&>(*sink).Flush();
      writer->FinishRun();
    }
    return std::pair(Since(t0), summary);
  };
  // The same catalogue with the legs and no mechanism: what the rows add to
  // it is the per-row size (the leg table is fixed, whatever the run's size).
  {
    catalog::WriterOptions writer_options;
    writer_options.program_version = ProgramVersion();
    catalog::CatalogueWriter writer((dir / "legs.db").string(), writer_options);
    catalog::AddJobLegs(writer, legs);
    writer.CommitBatch(0);
    writer.FinishRun();
  }
  m.legs_bytes = std::filesystem::file_size(dir / "legs.db");
  m.analyse_seconds = run(false, false, "analyse").first;
  std::tie(m.store_seconds, m.stored) = run(false, true, "store");
  m.first_order_seconds = run(false, true, "first_order", false).first;
  std::tie(m.verify_seconds, m.verified) = run(true, true, "verify");
  m.unactuated_seconds = run(true, true, "verify_unactuated", true, false).first;
  m.bytes = std::filesystem::file_size(dir / "store.db");
  // The default enumeration (numeric check and actuation on mobile rows).
  m.verified_bytes = std::filesystem::file_size(dir / "verify.db");
  std::filesystem::remove_all(dir);
  return m;
}

// The symbolic screen's figures: rate, table, decided share, the undecided
// by class, and per target the share of candidates `enumerate --target`'s
// screen drops (decided with fewer translations or rotations than the
// target at first order: the finite motion cannot be the target).
nlohmann::json ScreenJson(const Measured& m) {
  const double candidates = static_cast<double>(std::max<std::uint64_t>(m.screen.candidates, 1));
  nlohmann::json undecided = nlohmann::json::object();
  for (int s = 1; s < engine::kSymbolicStatusCount; ++s) {
    undecided[engine::SymbolicStatusName(static_cast<engine::SymbolicStatus>(s))] =
        m.screen.by_status[s];
  }
  undecided["mixed-legs"] = m.screen.not_covered;
  nlohmann::json dropped = nlohmann::json::object();
  for (const auto& [target_t, target_r] : kScreenTargets) {
    std::uint64_t count = 0;
    for (int t = 0; t <= 3; ++t) {
      for (int r = 0; r <= 3; ++r) {
        if (t < target_t || r < target_r) count += m.screen.decided_by_motion[4 * t + r];
      }
    }
    dropped[catalog::FormatMotionLabel(target_t, target_r)] =
        static_cast<double>(count) / candidates;
  }
  return {{"per_second", static_cast<double>(m.mechanisms) / m.screen_seconds},
          {"pass_seconds", m.screen_seconds},
          {"table_seconds", m.screen_table_seconds},
          {"codes", m.screen_codes},
          {"decided_share", static_cast<double>(m.screen.by_status[0]) / candidates},
          {"undecided", undecided},
          {"dropped_share", dropped}};
}

nlohmann::json BenchJson(const Measured& m, int threads) {
  const double candidates = static_cast<double>(m.mechanisms);
  const auto per_row = [&m](std::uintmax_t bytes, std::uint64_t rows) {
    return static_cast<double>(bytes - std::min(bytes, m.legs_bytes)) /
           static_cast<double>(std::max<std::uint64_t>(rows, 1));
  };
  return {
      {"workload", fmt::format("symmetric {}-legged mechanisms, legs of up to {} joints", kLegs,
                               kMaxJoints)},
      {"threads", threads},
      {"legs", m.legs},
      {"legs_seconds", m.legs_seconds},
      {"mechanisms", m.mechanisms},
      {"stored", m.stored.stored},
      {"analysis_seconds", m.analyse_seconds},
      {"analysis_per_second", candidates / m.analyse_seconds},
      {"seconds", m.store_seconds},
      {"mechanisms_per_second", candidates / m.store_seconds},
      {"first_order_seconds", m.first_order_seconds},
      {"first_order_mechanisms_per_second", candidates / m.first_order_seconds},
      {"finite_to_first_order_ratio", m.first_order_seconds / m.store_seconds},
      {"non_regular", m.stored.by_class[1] + m.stored.by_class[2]},
      {"verified", m.verified.verified},
      {"verified_seconds", m.verify_seconds},
      {"verified_per_second", static_cast<double>(m.verified.verified) / m.verify_seconds},
      {"verified_without_actuation_seconds", m.unactuated_seconds},
      {"actuation_to_without_ratio", m.unactuated_seconds / m.verify_seconds},
      {"catalogue_bytes", m.bytes},
      {"catalogue_bytes_per_row", per_row(m.bytes, m.stored.stored)},
      {"verified_catalogue_bytes_per_row", per_row(m.verified_bytes, m.verified.stored)},
      {"peak_rss_bytes", PeakRssBytes()},
      {"screen", ScreenJson(m)}};
}

void PrintHuman(const Measured& m, const nlohmann::json& out, int threads) {
  const double candidates = static_cast<double>(m.mechanisms);
  std::printf("workload: %s, %llu candidates, %d threads\n", out["workload"].get<std::string>().c_str(),
              static_cast<unsigned long long>(m.mechanisms), threads);
  std::printf("  leg generation + leg POCs: %zu legs in %.2f s\n", m.legs, m.legs_seconds);
  std::printf("  analysis (POC engine):     %.0f mechanisms/s\n", candidates / m.analyse_seconds);
  std::printf("  end to end with storage:   %.0f mechanisms/s, finite mobility included (%.2f s, %llu rows, %.1f bytes/row)\n",
              candidates / m.store_seconds, m.store_seconds,
              static_cast<unsigned long long>(m.stored.stored),
              out["catalogue_bytes_per_row"].get<double>());
  std::printf("  first order only:          %.0f mechanisms/s end to end without the finite "
              "analysis (finite/first-order rate %.2f; %llu rows not regular)\n",
              candidates / m.first_order_seconds, m.first_order_seconds / m.store_seconds,
              static_cast<unsigned long long>(m.stored.by_class[1] + m.stored.by_class[2]));
  std::printf("  with the numeric check:    %.0f mechanisms/s end to end, %.0f verified/s, "
              "actuation schemes included (rate with/without them %.2f; %.1f bytes/row)\n",
              candidates / m.verify_seconds, out["verified_per_second"].get<double>(),
              m.unactuated_seconds / m.verify_seconds,
              out["verified_catalogue_bytes_per_row"].get<double>());
  const nlohmann::json& screen = out["screen"];
  std::printf("  symbolic screen:           %.1f M mechanisms/s (one lookup each; its table of %d "
              "leg codes filled once in %.2f s); decided %.1f%% of the candidates, the rest "
              "left to the analysis",
              screen["per_second"].get<double>() / 1e6, m.screen_codes, m.screen_table_seconds,
              100 * screen["decided_share"].get<double>());
  bool first = true;
  for (const auto& [name, count] : screen["undecided"].items()) {
    std::printf("%s%s %llu", first ? " (" : ", ", name.c_str(),
                static_cast<unsigned long long>(count.get<std::uint64_t>()));
    first = false;
  }
  std::printf(")\n  dropped by the screen for a target (decided with fewer translations or "
              "rotations than the target at first order):");
  for (const auto& [name, share] : screen["dropped_share"].items()) {
    std::printf(" %s %.1f%%", name.c_str(), 100 * share.get<double>());
  }
  std::printf(" of the candidates\n");
  std::printf("  peak RSS: %.1f MiB\n", static_cast<double>(PeakRssBytes()) / (1 << 20));
}

}  // namespace

int RunBench(const BenchOptions& options) {
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Measured measured = Measure(threads);
  const nlohmann::json out = BenchJson(measured, threads);
  if (options.json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    PrintHuman(measured, out, threads);
  }
  return 0;
}

}  // namespace pocsynth::cli
