// Fuzzing oracle shared by the targets: a closed leg must survive its printed
// chain and its closed matrix unchanged.
#pragma once

#include "engine/model/closure.h"

namespace pocsynth::fuzz {

/// Legs longer than this are not closed by the targets: Mechanism rejects
/// them before closing, so the program never closes one from user input.
inline constexpr int kMaxClosedJoints = 6;

/// Prints `leg` in both operator styles and reads each back, and reads its
/// closed matrix back (with the coplanarities its codes hide, where those
/// matter); every one must close to the same matrix. Aborts (a finding)
/// otherwise, or if any step throws: the printed forms of a valid leg are
/// valid.
void CheckLegRoundTrips(const engine::Closure& leg);

}  // namespace pocsynth::fuzz
