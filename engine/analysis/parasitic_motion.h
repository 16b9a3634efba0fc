// The parasitic motion of a platform spelled out: which of its six
// coordinates (x, y, z of its centre, rx, ry, rz of its rotation vector, in
// the base frame) the mechanism drives, which follow them, and on which they
// depend, from the finite motion near the reference configuration.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Coordinates, in this order: translation of the platform centre along x,
/// y, z, then the rotation vector's x, y, z components.
inline constexpr int kPlatformCoordinates = 6;
/// "x", "y", "z", "rx", "ry", "rz".
const char* CoordinateName(int coordinate);

/// Step along the motion at which dependence is looked for (rad, or
/// realisation length units: the layout is of size ~1): a coupling of second
/// order with a coefficient of 0.01 still moves a coordinate by 2.5e-5,
/// far above kParasiticTolerance.
inline constexpr double kParasiticStep = 0.05;
/// Change of a coordinate below which it counts as not moving: the
/// projections onto the loop closure converge to ~1e-12.
inline constexpr double kParasiticTolerance = 1e-8;

struct FollowingCoordinate {
  int coordinate = 0;
  std::vector<int> on;  ///< the driving coordinates it depends on, ascending
};

struct ParasiticMotion {
  /// False where the motion could not be followed (not regular at the
  /// reference configuration, or a projection failed): `why` says so.
  bool decided = false;
  std::string why;
  /// The point whose translation x, y, z measure: the mean of the legs'
  /// platform attachments (a revolute last joint's point, or its S centre),
  /// of all legs' last joints where none is revolute.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// t + r coordinates that parametrise the motion: the r rotation
  /// components and the t translation components on which the motion's
  /// rotations and its pure translations project best.
  std::vector<int> driving;
  /// The other coordinates that move, each a function of the driving ones.
  std::vector<FollowingCoordinate> following;
  /// Coordinates that stay at zero along the motion.
  std::vector<int> fixed;
};

/// Follows the motion of `realisation` from its reference configuration: a
/// step of kParasiticStep in each driving coordinate alone and in each pair
/// together (the others held at zero, by Newton projection onto the loop
/// closure); a coordinate follows the driving coordinates whose step moves
/// it, alone or only together with another (a product term such as x ~
/// rx ry). Decided only where the reference configuration's ranks are clear.
ParasiticMotion AnalyseParasiticMotion(const Mechanism& mechanism, const Realisation& realisation);

/// "x and y follow z, rx and ry; rz follows rx and ry" (the Tricept): the followers grouped
/// by what they follow, in coordinate order; "none" when nothing follows.
std::string FollowingText(const ParasiticMotion& motion);
/// "z, rx and ry".
std::string CoordinateList(const std::vector<int>& coordinates);

}  // namespace pocsynth::engine
