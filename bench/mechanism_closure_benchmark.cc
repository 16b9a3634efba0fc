// Micro-benchmark of what the enumerator does per candidate before the POC
// rules: closing the mechanism (legs, base and platform).
#include <benchmark/benchmark.h>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

MechanismSpec ThreeRrc() {
  MechanismSpec spec;
  for (int i = 0; i < 3; ++i) spec.legs.push_back(ParseLegText("R||R||R||P", "leg"));
  spec.base = ParseArrangementText("coplanar", "base");
  spec.platform = ParseArrangementText("coplanar", "platform");
  return spec;
}

void BM_CloseMechanism(benchmark::State& state) {
  const MechanismSpec spec = ThreeRrc();
  for (auto _ : state) benchmark::DoNotOptimize(Mechanism(spec));
}
BENCHMARK(BM_CloseMechanism);

void BM_CloseAndAnalyse(benchmark::State& state) {
  const MechanismSpec spec = ThreeRrc();
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzePoc(Mechanism(spec)));
}
BENCHMARK(BM_CloseAndAnalyse);

}  // namespace
}  // namespace pocsynth::engine
