// The screen's table (enumerate/symbolic_screen): one entry per symmetric
// candidate, none for legs that differ, the same for any thread count, and
// a tally that counts what the lookups say.
#include "enumerate/symbolic_screen.h"

#include <gtest/gtest.h>

#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"

namespace pocsynth::enumerate {
namespace {

TEST(SymbolicScreen, CoversEqualLegsOnlyAndIsTheSameOnAnyThreads) {
  const JobLegs legs = BuildJobLegs(3, {}, 2);
  const SymbolicScreen one(legs.table, 2, 3, 1);
  const SymbolicScreen two(legs.table, 2, 3, 2);
  EXPECT_EQ(one.code_count(), two.code_count());
  EXPECT_LT(one.code_count(), static_cast<int>(legs.table.legs.size()));
  const SymmetricSource source(legs.table.summaries, 2, 3);
  for (std::uint64_t i = 0; i < source.size(); ++i) {
    const WorkItem item = source.At(i);
    if (item.leg_count == 0) continue;
    const engine::SymbolicPoc* a = one.Find(item);
    const engine::SymbolicPoc* b = two.Find(item);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(a->status, b->status);
    EXPECT_EQ(a->dof, b->dof);
    EXPECT_EQ(a->t, b->t);
    EXPECT_EQ(a->r, b->r);
  }
  WorkItem mixed = source.At(0);
  mixed.legs[1] = mixed.legs[0] + 1;
  EXPECT_EQ(one.Find(mixed), nullptr);
  WorkItem four = source.At(0);
  four.leg_count = 4;
  EXPECT_EQ(one.Find(four), nullptr);  // outside the screen's leg counts

  const ScreenTally tally = TallyScreen(source, 0, source.size(), one, 2);
  std::uint64_t by_status = 0;
  for (std::uint64_t count : tally.by_status) by_status += count;
  EXPECT_EQ(by_status + tally.not_covered, tally.candidates);
  std::uint64_t by_motion = 0;
  for (std::uint64_t count : tally.decided_by_motion) by_motion += count;
  EXPECT_EQ(by_motion, tally.by_status[0]);
  EXPECT_GT(tally.by_status[0], 0u);
}

}  // namespace
}  // namespace pocsynth::enumerate
