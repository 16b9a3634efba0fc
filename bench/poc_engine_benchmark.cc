// Micro-benchmarks of the POC engine on the same mechanism as the screw-check
// benchmark (3 x U-P-S, general): the whole 9-step procedure, and its parts.
#include <random>

#include <benchmark/benchmark.h>

#include "bench/bench_mechanisms.h"

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/poc/leg_poc.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {
namespace {

using bench::ThreeUps;

// Steps 1-9 including the generic realisation the rules are evaluated on.
void BM_PocAnalysis(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzePoc(m, seed++));
}
BENCHMARK(BM_PocAnalysis);

// Step 2 alone: one leg's POC on a fixed realisation.
void BM_LegPoc(benchmark::State& state) {
  const Mechanism m = ThreeUps();
  const Realisation geometry = RealiseGeometry(m, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeLegPoc(m.closure(), 0, 6, geometry.axes));
  }
}
BENCHMARK(BM_LegPoc);

// Steps 4-9 alone: loops and intersection on three cached leg POC sets.
// 3 x U-P-S has six-DOF legs (every set is the whole space); Tsai's 3-UPU
// has five-DOF legs, whose sums and intersections are real work.
void BM_PocIntersectionWithCachedLegs(benchmark::State& state) {
  const Mechanism m = state.range(0) == 0 ? ThreeUps() : bench::TsaiThreeUpu();
  state.SetLabel(state.range(0) == 0 ? "3-UPS" : "3-UPU (Tsai)");
  const Realisation geometry = RealiseGeometry(m, 1);
  std::vector<TwistSpace> legs;
  for (int l = 0; l < 3; ++l) {
    legs.push_back(
        ComputeLegPoc(m.closure(), m.Global(l, 0), m.joint_count(l), geometry.axes).space);
  }
  for (auto _ : state) {
    TwistSpace platform = legs[0];
    int xi = 0;
    for (int l = 1; l < 3; ++l) {
      xi += TwistSpace::Sum(platform, legs[l]).dim();
      platform = TwistSpace::Intersect(platform, legs[l]);
    }
    benchmark::DoNotOptimize(xi);
    benchmark::DoNotOptimize(platform.xi_r());
  }
}
BENCHMARK(BM_PocIntersectionWithCachedLegs)->Arg(0)->Arg(1);

// The whole procedure on Tsai's 3-UPU (five-DOF legs).
void BM_PocAnalysisTsai(benchmark::State& state) {
  const Mechanism m = bench::TsaiThreeUpu();
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzePoc(m, seed++));
}
BENCHMARK(BM_PocAnalysisTsai);

}  // namespace
}  // namespace pocsynth::engine
