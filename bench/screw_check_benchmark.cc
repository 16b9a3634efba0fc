// Micro-benchmarks of the numeric screw check on a 3-leg, 6-joint-per-leg
// mechanism (3 x U-P-S, general): reference pose and full cycle.
#include <benchmark/benchmark.h>

#include "bench/bench_mechanisms.h"

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {
namespace {

using bench::ThreeUps;

// Realisation plus the rank analysis at the reference pose.
void BM_ReferencePoseCheck(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  NumericOptions options;
  options.full_cycle = false;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    options.seed = seed++;
    benchmark::DoNotOptimize(CheckNumerically(m, options));
  }
}
BENCHMARK(BM_ReferencePoseCheck);

// The rank analysis alone, on a fixed realisation.
void BM_ReferencePoseRanks(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  const Realisation realisation = RealiseGeometry(m, 1);
  NumericOptions options;
  options.full_cycle = false;
  for (auto _ : state) benchmark::DoNotOptimize(CheckRealisation(m, realisation, options));
}
BENCHMARK(BM_ReferencePoseRanks);

void BM_RealiseGeometry(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(RealiseGeometry(m, seed++));
}
BENCHMARK(BM_RealiseGeometry);

// Realisation, reference pose and the walk (5 poses with Newton projection).
void BM_FullCycleCheck(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  NumericOptions options;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    options.seed = seed++;
    benchmark::DoNotOptimize(CheckNumerically(m, options));
  }
}
BENCHMARK(BM_FullCycleCheck);

}  // namespace
}  // namespace pocsynth::engine
