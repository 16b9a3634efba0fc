// The symbolic POC screen: leg codes and their evaluations, filled in
// parallel, looked up per candidate.
#include "enumerate/symbolic_screen.h"

#include <thread>
#include <map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include "engine/check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::enumerate {

SymbolicScreen::SymbolicScreen(const LegTable& table, int min_legs, int max_legs, int threads)
    : min_legs_(min_legs), max_legs_(max_legs) {
  POCSYNTH_CHECK(min_legs >= 1 && min_legs <= max_legs && max_legs <= kMaxLegs);
  static_assert(kPresets.size() == kPresetCount);
  // Find indexes by preset value, the table is filled by kPresets position.
  for (int i = 0; i < kPresetCount; ++i) POCSYNTH_CHECK(static_cast<int>(kPresets[i]) == i);
  const int workers =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(workers);
  const std::size_t n = table.legs.size();
  std::vector<engine::LegPocCode> leg_codes(n);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
      leg_codes[i] = engine::LegPocCodeOf(table.legs[i], engine::kDefaultPocSeed);
    });
  });
  // Code ids in the order of first appearance: the same for any threads.
  std::map<engine::LegPocKey, std::uint32_t> ids;
  leg_code_.reserve(n);
  for (const engine::LegPocCode& code : leg_codes) {
    const auto [it, fresh] =
        ids.emplace(engine::PackLegPocCode(code), static_cast<std::uint32_t>(codes_of_.size()));
    if (fresh) codes_of_.push_back(code);
    leg_code_.push_back(it->second);
  }
  codes_ = static_cast<int>(codes_of_.size());
  entries_.resize(static_cast<std::size_t>(max_legs - min_legs + 1) * kPresetCount *
                  kPresetCount * codes_);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, entries_.size(), [&](std::size_t index) {
      const std::size_t code = index % codes_;
      const std::size_t rest = index / codes_;
      const int platform = static_cast<int>(rest % kPresetCount);
      const int base = static_cast<int>((rest / kPresetCount) % kPresetCount);
      const int legs = min_legs_ + static_cast<int>(rest / (kPresetCount * kPresetCount));
      entries_[index] = engine::EvaluateSymbolicPoc(
          legs, kPresets[base], kPresets[platform], codes_of_[code], engine::kDefaultPocSeed);
    });
  });
}

namespace {

void Add(ScreenTally& into, const ScreenTally& part) {
  into.candidates += part.candidates;
  into.not_covered += part.not_covered;
  for (std::size_t i = 0; i < into.by_status.size(); ++i) into.by_status[i] += part.by_status[i];
  for (std::size_t i = 0; i < into.decided_by_motion.size(); ++i) {
    into.decided_by_motion[i] += part.decided_by_motion[i];
  }
}

}  // namespace

ScreenTally TallyScreen(const MechanismSource& source, std::uint64_t begin, std::uint64_t end,
                        const SymbolicScreen& screen, int threads) {
  const int workers =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(workers);
  return arena.execute([&] {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(begin, end, 4096), ScreenTally{},
        [&](const tbb::blocked_range<std::uint64_t>& range, ScreenTally tally) {
          for (std::uint64_t i = range.begin(); i != range.end(); ++i) {
            const WorkItem item = source.At(i);
            if (item.leg_count == 0) continue;
            ++tally.candidates;
            const engine::SymbolicPoc* poc = screen.Find(item);
            if (poc == nullptr) {
              ++tally.not_covered;
              continue;
            }
            ++tally.by_status[static_cast<int>(poc->status)];
            if (poc->decided()) ++tally.decided_by_motion[4 * poc->t + poc->r];
          }
          return tally;
        },
        [](ScreenTally a, const ScreenTally& b) {
          Add(a, b);
          return a;
        });
  });
}

}  // namespace pocsynth::enumerate
