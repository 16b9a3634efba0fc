// The symbolic POC screen (enumerate/symbolic_screen): candidates screened
// per second once the job's table is filled (one lookup each), on 1 and 2
// threads, and the cost of filling the table (leg codes and one evaluation
// per leg count, preset pair and code). The workload is `pocsynth bench`'s:
// every symmetric 3-leg mechanism of the legs of up to 4 joints (80 600
// candidates), and the 5-joint job's (1 306 875).
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/poc/symbolic_poc.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/symbolic_screen.h"

namespace pocsynth::enumerate {
namespace {

struct Job {
  explicit Job(int max_joints)
      : legs(BuildJobLegs(max_joints)),
        screen(legs.table, 3, 3),
        source(legs.table.summaries, 3, 3) {}
  JobLegs legs;
  SymbolicScreen screen;
  SymmetricSource source;
};

const Job& JobOf(int max_joints) {
  static const Job four(4);
  if (max_joints == 4) return four;
  static const Job five(5);
  return five;
}

// Each thread screens the whole job: candidates from the source (At), then
// the lookup; the counted figure is candidates per second over all threads.
void BM_SymbolicScreen(benchmark::State& state) {
  const Job& job = JobOf(static_cast<int>(state.range(0)));
  const std::uint64_t n = job.source.size();
  std::uint64_t decided = 0;
  for (auto _ : state) {
    for (std::uint64_t i = 0; i < n; ++i) {
      const engine::SymbolicPoc* poc = job.screen.Find(job.source.At(i));
      decided += poc != nullptr && poc->decided();
    }
    benchmark::DoNotOptimize(decided);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  // Each thread's share, averaged over the threads (all the same).
  state.counters["decided_share"] = benchmark::Counter(
      static_cast<double>(decided) / static_cast<double>(state.iterations() * n),
      benchmark::Counter::kAvgThreads);
}
BENCHMARK(BM_SymbolicScreen)->Arg(4)->Arg(5)->Threads(1)->Threads(2)->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Filling the table of a job (its leg table given): arguments max joints,
// threads.
void BM_SymbolicScreenTable(benchmark::State& state) {
  const Job& job = JobOf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const SymbolicScreen screen(job.legs.table, 3, 3, static_cast<int>(state.range(1)));
    benchmark::DoNotOptimize(screen.code_count());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(job.source.size()));
}
BENCHMARK(BM_SymbolicScreenTable)->Args({4, 1})->Args({4, 2})->Args({5, 2})->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pocsynth::enumerate
