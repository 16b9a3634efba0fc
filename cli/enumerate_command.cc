// The enumerate command: wires the leg table, a mechanism source, the TBB
// pipeline and the catalogue writer; handles Ctrl-C, progress and resume.
#include "cli/enumerate_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <regex>
#include <memory>
#include <optional>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "catalog/catalogue_writer.h"
#include "catalog/enumeration_sink.h"
#include "catalog/motion_label.h"
#include "catalog/sqlite_error.h"
#include "cli/program_version.h"
#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/topology.h"
#include "engine/notation/chain_notation.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/progress_estimate.h"
#include "enumerate/pipeline.h"
#include "enumerate/shard_plan.h"

namespace pocsynth::cli {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) { g_interrupted.store(true); }

// Count, rate and ETA on stderr when it is a terminal, at most twice a second;
// the job's size first. The ETA weighs the items by their cost
// (enumerate::ProgressEstimate), not their count.
class Progress {
 public:
  Progress(const enumerate::MechanismSource& source, std::uint64_t begin, std::uint64_t end,
           std::uint64_t from)
      : total_(end - begin), already_(std::max(from, begin) - begin),
        terminal_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()),
        estimate_(terminal_ ? std::optional<enumerate::ProgressEstimate>(
                                  std::in_place, source, begin, end, from)
                            : std::nullopt) {
    if (terminal_) {
      std::fprintf(stderr, "job: %llu candidates (%llu left)\n",
                   static_cast<unsigned long long>(total_),
                   static_cast<unsigned long long>(total_ - already_));
    }
  }
  void Update(std::uint64_t done) {
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500) && already_ + done < total_) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
    std::fprintf(stderr, "\r%llu / %llu candidates  %.0f/s  ETA %.0f s   ",
                 static_cast<unsigned long long>(already_ + done),
                 static_cast<unsigned long long>(total_), rate,
                 estimate_->SecondsLeft(done, seconds));
    std::fflush(stderr);
  }
  void Finish() {
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  std::uint64_t total_;
  std::uint64_t already_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  std::optional<enumerate::ProgressEstimate> estimate_;  // on a terminal only
};

}  // namespace

std::pair<int, int> ParseLegRange(const std::string& text) {
  int low = 0, high = 0;
  char dash = 0;
  char extra = 0;
  const int fields = std::sscanf(text.c_str(), "%d%c%d%c", &low, &dash, &high, &extra);
  if (fields == 1) {
    high = low;
  } else if (fields != 3 || dash != '-') {
    throw Error(fmt::format("enumerate: --legs '{}': expected N or N-M", text));
  }
  if (low < 1 || high > engine::kMaxLegs || low > high) {
    throw Error(fmt::format("enumerate: --legs '{}': leg counts must be within 1..{}", text,
                            engine::kMaxLegs));
  }
  return {low, high};
}

std::pair<int, int> ParseShard(const std::string& text) {
  static const std::regex kShard("^([0-9]{1,4})/([0-9]{1,4})$");
  std::smatch match;
  if (!std::regex_match(text, match, kShard)) {
    throw Error(fmt::format("enumerate: --shard '{}': expected i/N, e.g. 0/4", text));
  }
  const int index = std::stoi(match[1]);
  const int count = std::stoi(match[2]);
  if (count < 1 || index >= count) {
    throw Error(fmt::format("enumerate: --shard '{}': need 0 <= i < N", text));
  }
  return {index, count};
}

namespace {

// The job the options describe, every value checked before the catalogue
// file is created or touched.
struct Job {
  int min_legs = 0;
  int max_legs = 0;
  std::optional<std::pair<int, int>> target;  // t, r
  std::optional<std::pair<int, int>> shard;   // i, N
  int threads = 1;
};

Job CheckedJob(const EnumerateOptions& options) {
  Job job;
  std::tie(job.min_legs, job.max_legs) = ParseLegRange(options.legs);
  if (options.max_joints < 1 || options.max_joints > engine::kMaxLegJoints) {
    throw Error(fmt::format("enumerate: --max-joints {} must be within 1..{}", options.max_joints,
                            engine::kMaxLegJoints));
  }
  if (options.verify != "mobile" && options.verify != "all" && options.verify != "none") {
    throw Error(fmt::format("enumerate: --verify '{}': expected mobile, all or none", options.verify));
  }
  if (options.screen != "on" && options.screen != "off" && options.screen != "compare") {
    throw Error(fmt::format("enumerate: --screen '{}': expected on, off or compare",
                            options.screen));
  }
  if (options.threads < 0) {
    throw Error(fmt::format("enumerate: --threads {} must be 1 or more (0: every core)",
                            options.threads));
  }
  if (!options.target.empty()) {
    try {
      const catalog::MotionType motion = catalog::ParseMotionLabel(options.target);
      job.target = std::pair(motion.t, motion.r);
    } catch (const Error& e) {
      throw Error(fmt::format("enumerate: --target: {}", e.what()));
    }
  }
  if (!options.shard.empty()) job.shard = ParseShard(options.shard);
  job.threads = options.threads > 0
                    ? options.threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (std::size_t i = 0; i < options.with_legs.size(); ++i) {
    engine::ParseChain(options.with_legs[i], fmt::format("--with-leg {}", i + 1));
  }
  return job;
}

// The parameters that define the catalogue's content (not the threads).
std::string ParametersJson(const EnumerateOptions& options, const Job& job) {
  nlohmann::json parameters = {{"legs", {job.min_legs, job.max_legs}},
                               {"max_joints", options.max_joints},
                               {"target", options.target},
                               {"verify", options.verify}};
  if (job.shard) parameters["shard"] = {job.shard->first, job.shard->second};
  // A target catalogue holds only the target's rows (earlier versions stored
  // every candidate): the key keeps such a catalogue from being resumed.
  if (job.target) parameters["stored"] = "target motion";
  if (!options.with_legs.empty()) parameters["with_legs"] = options.with_legs;
  return parameters.dump();
}

// The final summary: counts, rows by finite-mobility class and by
// actuation, and mechanisms by POC label.
void PrintSummary(const EnumerateOptions& options, const Job& job, const enumerate::JobLegs& legs,
                  const enumerate::PipelineSummary& summary, double seconds,
                  catalog::CatalogueWriter& writer) {
  std::map<int, int> legs_by_joints;
  for (const auto& leg : legs.generated) ++legs_by_joints[leg.joint_count];
  std::printf("catalogue %s: %zu legs (", options.db.c_str(), legs.generated.size());
  bool first = true;
  for (const auto& [joints, count] : legs_by_joints) {
    std::printf("%s%d joints: %d", first ? "" : ", ", joints, count);
    first = false;
  }
  std::printf(")\n");
  std::printf("this run: %llu candidates, %llu stored, %llu duplicates, %llu invalid, %llu "
              "numerically verified, %.2f s on %d threads\n",
              static_cast<unsigned long long>(summary.items),
              static_cast<unsigned long long>(summary.stored),
              static_cast<unsigned long long>(summary.duplicates),
              static_cast<unsigned long long>(summary.invalid),
              static_cast<unsigned long long>(summary.verified), seconds, job.threads);
  if (job.target) {
    const std::string target = catalog::FormatMotionLabel(job.target->first, job.target->second);
    std::printf("this run by the target %s: %llu stored (their platform motion is %s), %llu of "
                "another motion not stored, %llu dropped by the symbolic screen before any "
                "realisation (their first-order POC, decided from the leg codes, has fewer "
                "translations or rotations than %s)\n",
                target.c_str(), static_cast<unsigned long long>(summary.stored), target.c_str(),
                static_cast<unsigned long long>(summary.other_motion),
                static_cast<unsigned long long>(summary.screened), target.c_str());
  }
  if (options.screen == "compare") {
    std::printf("symbolic screen compared: %llu analysed mechanisms decided from the leg codes, "
                "%llu whose first-order DOF, t, r, loop xi or overconstraints differ from the "
                "twist-space route%s\n",
                static_cast<unsigned long long>(summary.screen_compared),
                static_cast<unsigned long long>(summary.screen_disagreements),
                summary.first_disagreement
                    ? fmt::format(" (the first: candidate {})", *summary.first_disagreement).c_str()
                    : "");
  }
  std::printf("this run by finite mobility: %llu mobile (finite DOF > 0); reference "
              "configuration %llu regular, %llu shaky, %llu singular; %llu undecided geometry "
              "(the relations fix no generic geometry); %llu whose declared relations no "
              "motion keeps\n",
              static_cast<unsigned long long>(summary.mobile),
              static_cast<unsigned long long>(summary.by_class[0]),
              static_cast<unsigned long long>(summary.by_class[1]),
              static_cast<unsigned long long>(summary.by_class[2]),
              static_cast<unsigned long long>(summary.undecided_geometry),
              static_cast<unsigned long long>(summary.relations_not_kept));
  std::printf("this run by the default listing: %llu listed (their declared relations kept by "
              "a motion, mobile, of a generic geometry, decided, regular, free of degenerate "
              "geometry)\n",
              static_cast<unsigned long long>(summary.listed));
  std::printf("this run by actuation: %llu with a valid scheme of motors, %llu of them with "
              "the best on the base, %llu undecided (a shaky or singular configuration, or an "
              "undecided result)%s\n",
              static_cast<unsigned long long>(summary.actuated),
              static_cast<unsigned long long>(summary.base_actuated),
              static_cast<unsigned long long>(summary.actuation_undecided),
              options.verify == "none" ? "; not checked: --verify none" : "");
  // Count through the writer's own connection (small page cache, no memory
  // map): peak memory must not grow with the size of the catalogue.
  catalog::CatalogueReader reader(writer.database());
  std::printf("mechanisms by POC label (finite motion):\n");
  for (const auto& count : reader.CountByLabel()) {
    std::printf("  %-6s %lld\n", count.label.c_str(), static_cast<long long>(count.count));
  }
}

std::unique_ptr<enumerate::MechanismSource> SourceOf(const Job& job,
                                                     const enumerate::JobLegs& legs) {
  if (job.target) {
    return std::make_unique<enumerate::TargetSource>(legs.table.summaries, job.min_legs,
                                                     job.max_legs, job.target->first,
                                                     job.target->second);
  }
  return std::make_unique<enumerate::SymmetricSource>(legs.table.summaries, job.min_legs,
                                                      job.max_legs);
}

int Enumerate(const EnumerateOptions& options) {
  const Job job = CheckedJob(options);
  catalog::WriterOptions writer_options;
  writer_options.parameters = ParametersJson(options, job);
  writer_options.program_version = ProgramVersion();
  writer_options.resume = options.resume;
  catalog::CatalogueWriter writer(options.db, writer_options);

  const auto started = std::chrono::steady_clock::now();
  const enumerate::JobLegs legs =
      enumerate::BuildJobLegs(options.max_joints, options.with_legs, job.threads);
  const std::vector<std::int64_t> leg_ids = catalog::AddJobLegs(writer, legs);
  writer.CommitBatch(writer.resume_point());
  const std::unique_ptr<enumerate::MechanismSource> source = SourceOf(job, legs);
  enumerate::ShardRange range{0, source->size()};
  if (job.shard) range = enumerate::PlanShard(*source, job.shard->first, job.shard->second);
  if (!options.limits_given) {
    // A bare `enumerate` runs a job of minutes on the defaults: say which.
    std::printf("pocsynth enumerate: --legs %s --max-joints %d%s: %zu legs of 1..%d joints, "
                "%llu candidates, numeric check: %s, into %s (Ctrl-C stops; --resume "
                "continues)\n",
                options.legs.c_str(), options.max_joints,
                options.target.empty() ? "" : (" --target " + options.target).c_str(),
                legs.generated.size(), options.max_joints,
                static_cast<unsigned long long>(range.end - range.begin), options.verify.c_str(),
                options.db.c_str());
    std::fflush(stdout);
  }
  enumerate::PipelineOptions pipeline;
  pipeline.threads = job.threads;
  // The resume point is an absolute item index (of the whole job).
  pipeline.begin = std::max(range.begin, static_cast<std::uint64_t>(writer.resume_point()));
  pipeline.end = range.end;
  using engine::RunWhen;
  pipeline.analysis.numeric_check = options.verify == "all"      ? RunWhen::kAlways
                                    : options.verify == "mobile" ? RunWhen::kIfMobile
                                                                 : RunWhen::kNever;
  pipeline.stop = &g_interrupted;
  if (job.target) pipeline.target = enumerate::MotionTarget{job.target->first, job.target->second};
  // The screen's table (codes of every leg, one evaluation per code, leg
  // count and preset pair) takes well under a second of a job of minutes.
  std::optional<enumerate::SymbolicScreen> screen;
  if ((job.target && options.screen == "on") || options.screen == "compare") {
    screen.emplace(legs.table, job.min_legs, job.max_legs, job.threads);
    pipeline.screen = &*screen;
    pipeline.screen_use =
        options.screen == "compare" ? enumerate::ScreenUse::kCompare : enumerate::ScreenUse::kDrop;
  }
  Progress progress(*source, range.begin, range.end, pipeline.begin);
  pipeline.progress = [&progress](std::uint64_t done) { progress.Update(done); };

  g_interrupted.store(false);
  auto previous_int = std::signal(SIGINT, OnInterrupt);
  auto previous_term = std::signal(SIGTERM, OnInterrupt);
  catalog::CatalogueSink sink(writer, leg_ids, pipeline.begin);
  const enumerate::PipelineSummary summary =
      enumerate::RunPipeline(*source, legs.table, sink, pipeline);
  sink.Flush();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  progress.Finish();

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (g_interrupted.load()) {
    writer.FinishRun(catalog::RunStatus::kInterrupted);
    std::fprintf(stderr,
                 "pocsynth: interrupted after %llu of %llu candidates; continue with "
                 "`pocsynth enumerate --resume` and the same parameters\n",
                 static_cast<unsigned long long>(pipeline.begin - range.begin + summary.items),
                 static_cast<unsigned long long>(range.end - range.begin));
    return 130;
  }
  writer.FinishRun(catalog::RunStatus::kFinished);
  PrintSummary(options, job, legs, summary, seconds, writer);
  return 0;
}

}  // namespace

int RunEnumerate(const EnumerateOptions& options) {
  try {
    return Enumerate(options);
  } catch (const catalog::SqliteError& e) {
    if (!e.disk_full()) throw;
    // SQLite's message names the failing statement (an INSERT of 64 rows);
    // the user needs what happened, that nothing committed is lost (the
    // writer rolled back the open batch), and how to go on.
    throw Error(fmt::format(
        "{}: disk full ({}, SQLITE_FULL); the catalogue keeps every committed batch: free "
        "space, then continue with `pocsynth enumerate --resume` and the same parameters",
        options.db, e.sqlite_message()));
  }
}

}  // namespace pocsynth::cli
