// The legs of a job, checked once each (enumerate/job_legs.h).
#include "enumerate/job_legs.h"

#include <optional>
#include <set>

#include <oneapi/tbb/global_control.h>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::enumerate {

GeneratedLeg LegOfChain(const std::string& chain, const std::string& label) {
  const engine::Closure closed = engine::CloseLeg(engine::ParseChain(chain, label));
  GeneratedLeg leg;
  leg.matrix = engine::ClosedMatrix(closed);
  const LegCheck check = CheckLeg(leg.matrix);
  if (check.status != LegStatus::kValid) {
    throw InvalidMechanism(fmt::format("{}: '{}' is not a valid leg for enumeration ({})", label,
                                       chain, check.detail));
  }
  leg.label = label;
  leg.chain = engine::PrintChain(closed);
  leg.joint_count = closed.size();
  leg.leg_invariant = check.leg_invariant;
  leg.t = check.t;
  leg.r = check.r;
  return leg;
}

JobLegs BuildJobLegs(int max_joints, const std::vector<std::string>& extra_chains,
                     int threads) {
  // The table is built in parallel (LegTableOf): within the job's thread
  // limit, as the pipeline runs after it.
  std::optional<tbb::global_control> parallelism;
  if (threads > 0) {
    parallelism.emplace(tbb::global_control::max_allowed_parallelism,
                        static_cast<std::size_t>(threads));
  }
  JobLegs job;
  job.generated = GenerateLegs(max_joints);
  std::set<engine::TopologyMatrix> known;
  for (const auto& leg : job.generated) known.insert(leg.matrix);
  for (std::size_t i = 0; i < extra_chains.size(); ++i) {
    GeneratedLeg leg = LegOfChain(extra_chains[i], fmt::format("--with-leg {}", i + 1));
    if (known.insert(leg.matrix).second) job.generated.push_back(std::move(leg));
  }
  job.table = LegTableOf(job.generated);
  return job;
}

}  // namespace pocsynth::enumerate
