// One candidate mechanism of an enumeration, as compact indices: which legs
// (rows of the leg table), how many, and the base/platform presets.
#pragma once

#include <array>
#include <cstdint>

#include "engine/model/topology.h"

namespace pocsynth::enumerate {

using engine::kMaxLegs;

struct WorkItem {
  /// Position in the job's deterministic sequence (resume and shard key).
  std::uint64_t index = 0;
  /// Leg-table indices (0-based), `leg_count` of them, in leg order;
  /// leg_count 0 marks an index that holds no candidate.
  std::array<std::uint32_t, kMaxLegs> legs{};
  std::uint8_t leg_count = 0;
  engine::ArrangementPreset base = engine::ArrangementPreset::kGeneral;
  engine::ArrangementPreset platform = engine::ArrangementPreset::kGeneral;
  /// Items of one group differ only in their presets; a mechanism whose
  /// closure equals an earlier one of its group is the same mechanism and
  /// is stored once (mechanism-format.md section 2).
  std::uint64_t group = 0;
};

/// The presets an enumeration tries, in this fixed order.
inline constexpr std::array<engine::ArrangementPreset, 5> kPresets = {
    engine::ArrangementPreset::kGeneral, engine::ArrangementPreset::kParallel,
    engine::ArrangementPreset::kCoplanar, engine::ArrangementPreset::kConcurrent,
    engine::ArrangementPreset::kOrthogonal};
/// The (base, platform) pairs of kPresets: the items of one group.
inline constexpr std::uint64_t kPresetPairs = kPresets.size() * kPresets.size();

}  // namespace pocsynth::enumerate
