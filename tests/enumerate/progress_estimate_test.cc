// The cost-weighted time left (enumerate/progress_estimate.h): heavy items at
// the end of a job lengthen the estimate from the start, where a count-based
// one would be far too short.
#include "enumerate/progress_estimate.h"

#include <gtest/gtest.h>

namespace pocsynth::enumerate {
namespace {

// Items 0..9 cost 1, items 10..19 cost 9: the last half of the items is 90 %
// of the work.
class TwoWeights : public MechanismSource {
 public:
  std::uint64_t size() const override { return 20; }
  WorkItem At(std::uint64_t index) const override {
    WorkItem item;
    item.index = index;
    return item;
  }
  std::uint64_t Cost(std::uint64_t index) const override { return index < 10 ? 1 : 9; }
};

TEST(ProgressEstimate, WeighsTheItemsLeftByTheirCost) {
  const TwoWeights source;
  ProgressEstimate estimate(source, 0, 20, 0);
  EXPECT_EQ(estimate.total_cost(), 100u);
  EXPECT_EQ(estimate.SecondsLeft(0, 0.0), 0.0);
  // Half the items, a tenth of the cost, in 10 s: 90 s left (a count-based
  // estimate says 10 s).
  EXPECT_DOUBLE_EQ(estimate.SecondsLeft(10, 10.0), 90.0);
  // Then one heavy item more in another 9 s: 81 cost left at 19 s per 19.
  EXPECT_DOUBLE_EQ(estimate.SecondsLeft(11, 19.0), 81.0);
}

TEST(ProgressEstimate, AResumedRunTimesOnlyItsOwnItems) {
  const TwoWeights source;
  // Resumed at item 10: the 90 cost left is all of this run.
  ProgressEstimate estimate(source, 0, 20, 10);
  EXPECT_EQ(estimate.total_cost(), 90u);
  EXPECT_DOUBLE_EQ(estimate.SecondsLeft(5, 45.0), 45.0);
}

}  // namespace
}  // namespace pocsynth::enumerate
