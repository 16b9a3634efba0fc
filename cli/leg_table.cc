// Leg POCs once per leg: the enumeration reuses them for every mechanism.
#include "cli/leg_table.h"

#include <set>

#include <fmt/format.h>

#include "engine/chain_notation.h"
#include "engine/error.h"
#include "engine/leg_closure.h"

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
  std::vector<engine::LegSpec> specs;
  specs.reserve(job.generated.size());
  for (const auto& leg : job.generated) specs.push_back(leg.spec);
  job.table = enumerate::LegTableOf(std::move(specs));
  return job;
}

}  // namespace pocsynth::cli
