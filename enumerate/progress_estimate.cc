// The cost-weighted time left (progress_estimate.h).
#include "enumerate/progress_estimate.h"

#include <algorithm>

namespace pocsynth::enumerate {

ProgressEstimate::ProgressEstimate(const MechanismSource& source, std::uint64_t begin,
                                   std::uint64_t end, std::uint64_t from)
    : source_(source), from_(std::max(begin, from)), cursor_(0) {
  // One pass over the job's costs (a few ns an item: 0.1 s for the 2.2 M
  // candidates of a 4-leg, 5-joint job).
  for (std::uint64_t i = from_; i < end; ++i) total_cost_ += source.Cost(i);
}

double ProgressEstimate::SecondsLeft(std::uint64_t done, double seconds) {
  for (; cursor_ < done; ++cursor_) done_cost_ += source_.Cost(from_ + cursor_);
  if (done_cost_ == 0 || seconds <= 0) return 0.0;
  return seconds * static_cast<double>(total_cost_ - done_cost_) /
         static_cast<double>(done_cost_);
}

}  // namespace pocsynth::enumerate
