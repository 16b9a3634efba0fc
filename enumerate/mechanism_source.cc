// Mixed-radix decoding of item indices.
#include "enumerate/mechanism_source.h"

#include "engine/check.h"
#include "engine/model/topology.h"

namespace pocsynth::enumerate {

LegSummary SummaryOf(const engine::ClosedLeg& leg) {
  LegSummary summary;
  summary.joints = leg.joints();
  summary.t = leg.t;
  summary.r = leg.r;
  summary.first_revolute = leg.first_revolute();
  summary.last_revolute = leg.last_revolute();
  return summary;
}

std::uint64_t MechanismSource::Cost(std::uint64_t index) const {
  const WorkItem item = At(index);
  return item.leg_count;
}

SymmetricSource::SymmetricSource(const std::vector<LegSummary>& legs, int min_legs, int max_legs)
    : legs_(legs), min_legs_(min_legs), max_legs_(max_legs) {
  POCSYNTH_CHECK(min_legs >= 1 && max_legs <= kMaxLegs && min_legs <= max_legs);
}

std::uint64_t SymmetricSource::size() const {
  return legs_.size() * static_cast<std::uint64_t>(max_legs_ - min_legs_ + 1) * kPresetPairs;
}

// index = ((leg * K + (k - min)) * 5 + base) * 5 + platform: all presets of
// one (leg, k) are neighbours, so the group dedup sees them together.
WorkItem SymmetricSource::At(std::uint64_t index) const {
  POCSYNTH_CHECK(index < size());
  WorkItem item;
  item.index = index;
  const std::uint64_t leg_counts = max_legs_ - min_legs_ + 1;
  item.platform = kPresets[index % kPresets.size()];
  item.base = kPresets[(index / kPresets.size()) % kPresets.size()];
  const std::uint64_t group = index / kPresetPairs;
  item.group = group;
  item.leg_count = static_cast<std::uint8_t>(min_legs_ + group % leg_counts);
  const auto leg = static_cast<std::uint32_t>(group / leg_counts);
  for (int l = 0; l < item.leg_count; ++l) item.legs[l] = leg;
  return item;
}

std::uint64_t SymmetricSource::Cost(std::uint64_t index) const {
  const WorkItem item = At(index);
  const LegSummary& leg = legs_[item.legs[0]];
  // Candidates that fail at once (a common point with a prismatic end joint,
  // more than three mutually perpendicular directions) cost next to nothing;
  // the rest grows with the joints to close and analyse.
  if ((item.base == engine::ArrangementPreset::kConcurrent && !leg.first_revolute) ||
      (item.platform == engine::ArrangementPreset::kConcurrent && !leg.last_revolute) ||
      (item.leg_count > 3 && (item.base == engine::ArrangementPreset::kOrthogonal ||
                              item.platform == engine::ArrangementPreset::kOrthogonal))) {
    return 1;
  }
  const std::uint64_t joints = static_cast<std::uint64_t>(item.leg_count) * leg.joints;
  return joints * joints;
}

TargetSource::TargetSource(const std::vector<LegSummary>& legs, int min_legs, int max_legs,
                           int target_t, int target_r)
    : min_legs_(min_legs), max_legs_(max_legs) {
  POCSYNTH_CHECK(min_legs >= 1 && max_legs <= kMaxLegs && min_legs <= max_legs);
  for (std::uint32_t i = 0; i < legs.size(); ++i) {
    if (legs[i].t >= target_t && legs[i].r >= target_r) {
      containing_.push_back(i);
      if (legs[i].t == target_t && legs[i].r == target_r) exact_.push_back(i);
      if (legs[i].t == 3 && legs[i].r == 3) unconstrained_.push_back(i);
    }
  }
  symmetric_per_k_ = containing_.size() * kPresetPairs;
  // Padded so that every k segment, and so every preset group, starts at a
  // multiple of the preset-pair count (the pipeline's group alignment).
  const std::uint64_t mixed = unconstrained_.size() * exact_.size();
  mixed_per_k_ = (mixed + kPresetPairs - 1) / kPresetPairs * kPresetPairs;
}

std::uint64_t TargetSource::size() const {
  return static_cast<std::uint64_t>(max_legs_ - min_legs_ + 1) * (symmetric_per_k_ + mixed_per_k_);
}

WorkItem TargetSource::At(std::uint64_t index) const {
  POCSYNTH_CHECK(index < size());
  WorkItem item;
  item.index = index;
  const std::uint64_t per_k = symmetric_per_k_ + mixed_per_k_;
  item.leg_count = static_cast<std::uint8_t>(min_legs_ + index / per_k);
  std::uint64_t rest = index % per_k;
  if (rest < symmetric_per_k_) {
    item.platform = kPresets[rest % kPresets.size()];
    item.base = kPresets[(rest / kPresets.size()) % kPresets.size()];
    const std::uint32_t leg = containing_[rest / kPresetPairs];
    for (int l = 0; l < item.leg_count; ++l) item.legs[l] = leg;
    item.group = index / kPresetPairs;  // one group per (k, leg), aligned
    return item;
  }
  rest -= symmetric_per_k_;
  if (rest >= unconstrained_.size() * exact_.size()) {  // padding
    item.leg_count = 0;
    return item;
  }
  const std::uint32_t x = unconstrained_[rest / exact_.size()];
  const std::uint32_t y = exact_[rest % exact_.size()];
  if (x == y) {
    item.leg_count = 0;  // the symmetric part already has k copies of it
    return item;
  }
  for (int l = 0; l + 1 < item.leg_count; ++l) item.legs[l] = x;
  item.legs[item.leg_count - 1] = y;
  item.group = (std::uint64_t{1} << 62) | index;  // a group of its own
  return item;
}

}  // namespace pocsynth::enumerate
