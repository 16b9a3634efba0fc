// The symbolic POC screen of a job (issue 24): each leg's code computed once
// (engine/poc/leg_poc_code.h), each distinct code evaluated once per leg
// count and preset pair (engine/poc/symbolic_poc.h), so that a symmetric
// candidate costs one table lookup instead of a realisation and the
// twist-space analysis.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/poc/leg_poc_code.h"
#include "engine/poc/symbolic_poc.h"
#include "enumerate/item_analysis.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/work_item.h"

namespace pocsynth::enumerate {

class SymbolicScreen {
 public:
  /// The codes of `table`'s legs and the evaluations for min_legs..max_legs
  /// legs and every preset pair, on at most `threads` threads (0: every
  /// core). Deterministic: the same for any thread count.
  SymbolicScreen(const LegTable& table, int min_legs, int max_legs, int threads = 0);

  /// The symbolic first-order result of `item`; nullptr for an empty item,
  /// one whose legs differ (codes describe equal legs and their presets),
  /// or a leg count outside the screen's.
  const engine::SymbolicPoc* Find(const WorkItem& item) const {
    if (item.leg_count < min_legs_ || item.leg_count > max_legs_) return nullptr;
    const std::uint32_t leg = item.legs[0];
    for (int l = 1; l < item.leg_count; ++l) {
      if (item.legs[l] != leg) return nullptr;
    }
    return &entries_[Index(item.leg_count, static_cast<int>(item.base),
                           static_cast<int>(item.platform), leg_code_[leg])];
  }

  /// Distinct codes among the table's legs.
  int code_count() const { return codes_; }
  /// The code of leg `leg` of the table.
  const engine::LegPocCode& CodeOf(std::uint32_t leg) const { return codes_of_[leg_code_[leg]]; }

 private:
  static constexpr int kPresetCount = 5;
  std::size_t Index(int legs, int base, int platform, std::uint32_t code) const {
    return ((static_cast<std::size_t>(legs - min_legs_) * kPresetCount + base) * kPresetCount +
            platform) * codes_ + code;
  }

  int min_legs_ = 1;
  int max_legs_ = 1;
  int codes_ = 0;
  std::vector<std::uint32_t> leg_code_;  // per leg of the table: its code's id
  std::vector<engine::LegPocCode> codes_of_;
  std::vector<engine::SymbolicPoc> entries_;
};

/// What the screen says of a range of a job's candidates.
struct ScreenTally {
  std::uint64_t candidates = 0;  ///< items with a candidate
  std::uint64_t not_covered = 0;  ///< legs that differ (no entry)
  std::array<std::uint64_t, engine::kSymbolicStatusCount> by_status{};
  /// Decided candidates by first-order (t, r): index 4 * t + r.
  std::array<std::uint64_t, 16> decided_by_motion{};
};

/// The tally of items [begin, end) of `source`, on at most `threads`
/// threads (0: every core): the screen's own pass, candidates from the
/// source and one lookup each.
ScreenTally TallyScreen(const MechanismSource& source, std::uint64_t begin, std::uint64_t end,
                        const SymbolicScreen& screen, int threads = 0);

}  // namespace pocsynth::enumerate
