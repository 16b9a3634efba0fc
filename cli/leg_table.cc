// Leg POCs once per leg: the enumeration reuses them for every mechanism.
#include "cli/leg_table.h"

#include <optional>
#include <set>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include "engine/chain_notation.h"
#include "engine/error.h"
#include "engine/leg_closure.h"
#include "engine/mechanism.h"

namespace pocsynth::cli {

JobLegs BuildJobLegs(int max_joints, const std::vector<std::string>& extra_chains) {
  JobLegs job;
  job.generated = enumerate::GenerateLegs(max_joints);
  std::set<engine::TopologyMatrix> known;
  for (const auto& leg : job.generated) known.insert(leg.matrix);
  for (std::size_t i = 0; i < extra_chains.size(); ++i) {
    const std::string label = fmt::format("--with-leg {}", i + 1);
    const engine::Closure closed = engine::CloseLeg(engine::ParseChain(extra_chains[i], label));
    enumerate::GeneratedLeg leg;
    leg.matrix = engine::ClosedMatrix(closed);
    if (!known.insert(leg.matrix).second) continue;
    leg.spec = engine::LegFromMatrix(leg.matrix, label);
    leg.chain = engine::PrintChain(closed);
    leg.joint_count = closed.size();
    bool leg_invariant = true;
    if (!enumerate::IsValidLeg(leg.matrix, &leg_invariant)) {
      throw InvalidMechanism(fmt::format(
          "{}: '{}' is not a valid leg for enumeration ({})", label, extra_chains[i],
          enumerate::CheckLeg(leg.matrix).detail));
    }
    leg.leg_invariant = leg_invariant;
    job.generated.push_back(std::move(leg));
  }
  const std::size_t n = job.generated.size();
  job.table.specs.resize(n);
  job.table.summaries.resize(n);
  std::vector<std::optional<engine::Closure>> closures(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    job.table.specs[i] = job.generated[i].spec;
    job.table.summaries[i] = enumerate::SummariseLeg(job.generated[i].spec);
    closures[i].emplace(engine::LegClauseClosure(job.generated[i].spec));
  });
  job.table.closures.reserve(n);
  for (auto& closure : closures) job.table.closures.push_back(std::move(*closure));
  return job;
}

}  // namespace pocsynth::cli
