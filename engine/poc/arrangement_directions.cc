// Base and platform planes from the closure's coplanar classes.
#include "engine/poc/arrangement_directions.h"

#include <optional>

namespace pocsynth::engine {

namespace {

/// Parallelism of unit vectors, as the joint-direction naming tests it: the
/// realisation keeps unrelated directions far from parallel.
constexpr double kParallelTolerance = 1e-6;

// The unit normal of the plane holding joint `last ? f-1 : 0` of every leg.
std::optional<Eigen::Vector3d> EndPlaneNormal(const Mechanism& mechanism,
                                              const Realisation& realisation, bool last) {
  if (mechanism.leg_count() < 2) return std::nullopt;
  const Closure& closure = mechanism.closure();
  int plane = -1;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    const int g = mechanism.Global(l, last ? mechanism.joint_count(l) - 1 : 0);
    const int joint_plane = closure.PlaneClass(g);
    if (joint_plane < 0 || (plane >= 0 && joint_plane != plane)) return std::nullopt;
    plane = joint_plane;
  }
  return realisation.node_direction[closure.PlaneNormalNode(plane)].normalized();
}

}  // namespace

std::string NameByArrangement(const Subspace3& space, const Mechanism& mechanism,
                              const Realisation& realisation) {
  if (space.dim() != 1 && space.dim() != 2) return "";
  for (const bool last : {false, true}) {
    const std::optional<Eigen::Vector3d> normal = EndPlaneNormal(mechanism, realisation, last);
    if (!normal) continue;
    const std::string plane = last ? "platform plane" : "base plane";
    if (space.dim() == 1 && space.Contains(*normal)) return "\u22a5" + plane;
    if (space.dim() == 2 && space.Normal().cross(*normal).norm() < kParallelTolerance) {
      return plane;
    }
  }
  return "";
}

}  // namespace pocsynth::engine
