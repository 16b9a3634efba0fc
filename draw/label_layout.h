// Placement of joint labels beside their joints so that no two overlap and
// none covers a joint or leaves the drawing area (greedy, fixed candidates).
#pragma once

#include <vector>

#include "draw/svg_canvas.h"

namespace pocsynth::draw {

/// An axis-aligned box in SVG user units, min corner first.
struct Box {
  Point2 min = Point2::Zero();
  Point2 max = Point2::Zero();
  double Overlap(const Box& other) const;
};

/// One label: the point it names and the size of its text.
struct LabelRequest {
  Point2 anchor = Point2::Zero();
  Point2 size = Point2::Zero();  ///< width, height
};

/// The box of each label, in request order: the first of 16 candidate spots
/// around the anchor (8 directions, two distances) that overlaps no label
/// placed before, no anchor (joint) and no obstacle and stays inside
/// `bounds`; where every spot collides, the one with the least overlap.
std::vector<Box> PlaceLabels(const std::vector<LabelRequest>& labels,
                             const std::vector<Box>& obstacles, const Box& bounds);

}  // namespace pocsynth::draw
