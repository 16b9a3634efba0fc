// Poses along a finite motion of a realised mechanism, for drawings and
// animations: a path from the reference configuration that follows one
// direction of the motion, each pose projected onto the loop closure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

struct MotionPath {
  /// The realisation's axes at each pose, the reference configuration first.
  std::vector<std::vector<Axis>> axes;
  /// Joint displacements of each pose from the reference (rad, unit length).
  std::vector<std::vector<double>> joints;
  /// False when the mechanism did not move (rigid, or no step converged);
  /// `axes` then holds the reference pose alone and `detail` says why.
  bool moved = false;
  std::string detail;
};

/// Up to `poses` poses after the reference one, `step` apart in joint space
/// (largest joint displacement per step), along a seeded random direction of
/// the closure kernel continued smoothly (each step keeps the direction of
/// the previous one, projected onto the current kernel). Stops early where
/// the motion ends (the kernel vanishes) or a projection fails.
MotionPath SampleFiniteMotion(const Mechanism& mechanism,
                              const Realisation& realisation,
                              int poses,
                              double step,
                              std::uint64_t seed);

}  // namespace pocsynth::engine
