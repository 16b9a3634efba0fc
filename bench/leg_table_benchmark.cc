// The leg table of a job (enumerate/job_legs): built from the checked legs,
// with no leg closed or analysed again, against a table that analyses each
// leg again (per leg: its POC by AnalyzePoc of a one-leg mechanism,
// which closes and realises the leg again, and the canonical chain's
// closure). The ratio of the two rates is the gain of checking once.
#include <vector>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/parallel_for.h>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/poc/mobility.h"
#include "enumerate/item_analysis.h"
#include "enumerate/leg_generator.h"

namespace pocsynth::enumerate {
namespace {

const std::vector<GeneratedLeg>& Legs() {
  static const std::vector<GeneratedLeg> legs = GenerateLegs(4);
  return legs;
}

void BM_LegTableOfCheckedLegs(benchmark::State& state) {
  for (auto _ : state) {
    const LegTable table = LegTableOf(Legs());
    benchmark::DoNotOptimize(table.legs.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(Legs().size()));
}
BENCHMARK(BM_LegTableOfCheckedLegs)->Unit(benchmark::kMillisecond);

// The former per-leg work, in parallel as the table did it, on top of the
// same table.
void BM_LegTableReanalysingEachLeg(benchmark::State& state) {
  const std::vector<GeneratedLeg>& legs = Legs();
  std::vector<int> dimensions(legs.size());
  for (auto _ : state) {
    const LegTable table = LegTableOf(legs);
    tbb::parallel_for(std::size_t{0}, legs.size(), [&](std::size_t i) {
      engine::MechanismSpec single;
      single.legs.push_back(table.legs[i].spec);
      const engine::PocResult poc = engine::AnalyzePoc(engine::Mechanism(single));
      dimensions[i] = poc.t + poc.r + engine::CloseLeg(table.legs[i].spec).size();
    });
    benchmark::DoNotOptimize(dimensions.data());
    benchmark::DoNotOptimize(table.legs.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(Legs().size()));
}
BENCHMARK(BM_LegTableReanalysingEachLeg)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pocsynth::enumerate
