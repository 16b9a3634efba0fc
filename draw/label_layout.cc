// Greedy label placement: labels in request order take the best free spot.
#include "draw/label_layout.h"

#include <algorithm>
#include <array>
#include <limits>

namespace pocsynth::draw {

namespace {

// Half size of the keep-out box around every joint (px): the joint glyphs
// (axis cylinders, balls) are drawn about this large.
constexpr double kJointKeepOut = 6.0;
// Gaps between a joint and its label (px), the near spot first.
constexpr std::array<double, 2> kDistances = {7.0, 22.0};

}  // namespace

double Box::Overlap(const Box& other) const {
  const double w = std::min(max.x(), other.max.x()) - std::max(min.x(), other.min.x());
  const double h = std::min(max.y(), other.max.y()) - std::max(min.y(), other.min.y());
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

std::vector<Box> PlaceLabels(const std::vector<LabelRequest>& labels,
                             const std::vector<Box>& obstacles, const Box& bounds) {
  std::vector<Box> keep_out = obstacles;
  for (const LabelRequest& label : labels) {
    const Point2 half(kJointKeepOut, kJointKeepOut);
    keep_out.push_back({label.anchor - half, label.anchor + half});
  }
  // Right, upper right, up, ... : unit offsets of the box's nearest corner.
  const std::array<Point2, 8> directions = {Point2(1, 0),  Point2(1, -1), Point2(0, -1),
                                            Point2(-1, -1), Point2(-1, 0), Point2(-1, 1),
                                            Point2(0, 1),  Point2(1, 1)};
  std::vector<Box> placed;
  for (const LabelRequest& label : labels) {
    Box best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (double distance : kDistances) {
      for (const Point2& d : directions) {
        // The box touches the spot at `distance` in direction d with the
        // corner or edge that faces the anchor.
        const Point2 spot = label.anchor + distance * d;
        Point2 min = spot;
        if (d.x() < 0) min.x() -= label.size.x();
        if (d.x() == 0) min.x() -= 0.5 * label.size.x();
        if (d.y() < 0) min.y() -= label.size.y();
        if (d.y() == 0) min.y() -= 0.5 * label.size.y();
        const Box box{min, min + label.size};
        double cost = 0.0;
        for (const Box& other : placed) cost += box.Overlap(other);
        for (const Box& other : keep_out) cost += box.Overlap(other);
        const double inside = box.Overlap(bounds);
        cost += 4.0 * (label.size.x() * label.size.y() - inside);  // outside the area
        cost += distance * 1e-3;                                   // nearer is better
        if (cost < best_cost) {
          best_cost = cost;
          best = box;
        }
      }
    }
    placed.push_back(best);
  }
  return placed;
}

}  // namespace pocsynth::draw
