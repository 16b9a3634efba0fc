// Label placement: crowded labels do not overlap each other or the joints.
#include "draw/label_layout.h"

#include <gtest/gtest.h>

namespace pocsynth::draw {
namespace {

TEST(LabelLayout, EightLabelsAroundOnePointDoNotOverlap) {
  std::vector<LabelRequest> labels(8, LabelRequest{Point2(200, 200), Point2(40, 15)});
  const Box bounds{Point2(0, 0), Point2(400, 400)};
  const std::vector<Box> boxes = PlaceLabels(labels, {}, bounds);
  ASSERT_EQ(boxes.size(), 8u);
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    EXPECT_EQ(boxes[a].Overlap(bounds), 40.0 * 15.0);  // inside
    for (std::size_t b = a + 1; b < boxes.size(); ++b) {
      EXPECT_EQ(boxes[a].Overlap(boxes[b]), 0.0) << a << " " << b;
    }
  }
}

TEST(LabelLayout, LabelAvoidsAnObstacleAndTheEdge) {
  // Right of the anchor is blocked, the top edge is near: the label goes
  // left or down.
  const Box obstacle{Point2(205, 150), Point2(300, 250)};
  const Box bounds{Point2(0, 190), Point2(400, 400)};
  const std::vector<Box> boxes =
      PlaceLabels({LabelRequest{Point2(200, 200), Point2(40, 15)}}, {obstacle}, bounds);
  EXPECT_EQ(boxes[0].Overlap(obstacle), 0.0);
  EXPECT_EQ(boxes[0].Overlap(bounds), 40.0 * 15.0);
}

}  // namespace
}  // namespace pocsynth::draw
