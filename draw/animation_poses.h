// The poses of an animation: the placed joints along a finite motion
// (SampleFiniteMotion), cut where a declared relation would be lost, there
// and back so that the loop has no jump.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "draw/mechanism_geometry.h"

namespace pocsynth::draw {

/// Poses of an animation and the largest joint step between two (rad, or
/// realisation length units): up to about 1.2 rad or 1.2 box sizes in all on
/// the fastest joint, a clearly visible motion that stays near the generic
/// pose.
inline constexpr int kAnimationPoses = 24;
inline constexpr double kAnimationStep = 0.05;

struct AnimationPoses {
  /// The placed joints per frame: the reference pose, the path out, and back
  /// (without repeating its ends); one frame when nothing moved.
  std::vector<MechanismGeometry> frames;
  int path_poses = 1;  ///< distinct poses of the path, the reference included
  /// The closure Jacobian has no kernel: nothing can move.
  bool rigid = false;
  /// Why the path is shorter than asked, or why nothing moved.
  std::string detail;
};

/// Samples `poses` steps of the finite motion of a display realisation
/// (engine/numeric/finite_motion.h), keeps the poses up to the first at which a
/// relation of the closure no longer holds (kWalkRelationTolerance: the
/// motion would leave the declared operation mode), and places the joints at
/// each. Deterministic for a given seed.
AnimationPoses SampleAnimation(const Mechanism& mechanism, const Realisation& display, int poses,
                               double step, std::uint64_t seed);

}  // namespace pocsynth::draw
