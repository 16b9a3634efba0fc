// The time left of a run, from the cost of the items done (MechanismSource::
// Cost, the measure shards are balanced by) rather than their count: the
// items of a job get heavier towards its end (legs of more joints come
// later), so a count-based ETA doubled within 90 s on a 4-leg, 5-joint job.
#pragma once

#include <cstdint>

#include "enumerate/mechanism_source.h"

namespace pocsynth::enumerate {

class ProgressEstimate {
 public:
  /// The items [begin, end) of `source`, of which the run starts at `from`
  /// (a resumed run: the ones before are done and not timed).
  ProgressEstimate(const MechanismSource& source, std::uint64_t begin, std::uint64_t end,
                   std::uint64_t from);
  /// `done` items of this run finished after `seconds`: the seconds left,
  /// at the run's rate per unit of cost so far (0 before anything is done).
  double SecondsLeft(std::uint64_t done, double seconds);
  std::uint64_t total_cost() const { return total_cost_; }

 private:
  const MechanismSource& source_;
  std::uint64_t from_;
  std::uint64_t cursor_;  // items of this run whose cost is summed
  std::uint64_t total_cost_ = 0;   // of the items from `from` to `end`
  std::uint64_t done_cost_ = 0;
};

}  // namespace pocsynth::enumerate
