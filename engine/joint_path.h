// A finite motion of a mechanism as joint values per pose, for animation: a
// smooth walk along the closure kernel with Newton projection onto the loop
// closure. (A local stand-in for the finite-motion sampler planned in
// engine/finite_motion.h; it keeps joint values, which forward kinematics
// turns into every moved point, including platform points.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/geometric_realisation.h"
#include "engine/mechanism.h"

namespace pocsynth::engine {

/// Closure residual (stacked rotation vectors and translations of
/// g_1 g_l^-1, unit scale) at which a pose counts as closed: far below what
/// a picture shows, and above round-off after a few joint compositions.
inline constexpr double kPathClosureTolerance = 1e-10;

/// Poses of an animation and the largest joint step between two (rad, or
/// realisation length units): up to about 1.2 rad or 1.2 box sizes in all on
/// the fastest joint, a clearly visible motion that stays near the generic
/// pose.
inline constexpr int kAnimationPoses = 24;
inline constexpr double kAnimationStep = 0.05;

struct JointPath {
  /// Joint values per pose, one per global joint; poses[0] is all zero (the
  /// realisation's own pose). Every pose closes the loops to
  /// kPathClosureTolerance and keeps every relation of the closure.
  std::vector<Eigen::VectorXd> poses;
  /// At least one pose beyond the first.
  bool moved = false;
  /// The closure Jacobian has no kernel at the first pose: nothing can move.
  bool rigid = false;
  /// Why the walk stopped early or did not move (empty when it took every
  /// pose asked for).
  std::string detail;
};

/// Walks `poses` steps from the realisation's pose: the first step along a
/// random closure-kernel direction (seeded), each later one along the
/// previous direction projected onto the current kernel, so that the path is
/// smooth; the largest joint displacement of a step is `step`. Stops early
/// when the projection fails, pulls back (instantaneous mobility), or a
/// relation of the closure is lost (another operation mode). A rigid
/// mechanism gives one pose. Deterministic for a given seed.
JointPath SampleJointPath(const Mechanism& mechanism, const Realisation& realisation, int poses,
                          double step, std::uint64_t seed);

}  // namespace pocsynth::engine
