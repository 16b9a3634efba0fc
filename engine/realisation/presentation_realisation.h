// A realisation laid out as a textbook draws the mechanism: equal legs at
// equal angles about the base's axis (z), the platform above the base and
// smaller, joints spread along each leg at one scale; every relation of the
// closure kept and none added. For pictures, models and the naming of
// parasitic motions in a frame a designer reads (z up, base in z = 0).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Radius of the circle of the base attachments, of the platform
/// attachments, and the platform's height above the base (realisation
/// units: the generic realisation's box is of size ~1).
inline constexpr double kPresentationBaseRadius = 1.0;
inline constexpr double kPresentationPlatformRadius = 0.5;
inline constexpr double kPresentationHeight = 1.0;

/// Where a leg stands: its base and platform attachments (the intended
/// points of its first and last joints) and its angle about z.
struct LegStation {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d platform = Eigen::Vector3d::Zero();
  double angle = 0.0;  ///< radians about z; 0 for a leg on the axis
  bool central = false;  ///< on the axis (the one odd leg of a Tricept)
  int group = 0;          ///< legs of one group are equal
};

/// The legs' groups of equal legs (same joints, same relations inside the
/// leg), numbered by first appearance.
std::vector<int> EqualLegGroups(const Mechanism& mechanism);

/// The stations: the largest group at equal angles on the circles; a single
/// other leg beside a group of three or more on the axis; other legs in the
/// gaps between the largest group's legs (the Exechon's SPR between its two
/// UPR), or, where there are more of them than gaps, every leg at equal
/// angles in leg order.
std::vector<LegStation> LegStations(const Mechanism& mechanism);

/// Lays the mechanism out on its stations: a start axis per joint (a
/// revolute axis tangent to the circle, a prismatic one along the leg,
/// points spread along the leg with an elbow to the side), the same for
/// every leg of a group turned to its station, then projected onto the
/// closure's relations (directions by Newton steps of minimum norm, then
/// points, which are linear). Projections of minimum norm commute with the
/// symmetry up to round-off, which the system's conditioning can amplify to
/// ~1e-8, so every step is made symmetric again: equal legs are exact turned
/// copies of each other. A start that
/// shows a relation the closure does not imply has the later joint's start
/// turned off its role direction (the same for every leg of the group), and
/// is tried again. nullopt, with the reason in `why`, when no layout holds
/// every relation without an unstated one. Deterministic.
std::optional<Realisation> TryRealisePresentation(const Mechanism& mechanism,
                                                  std::string* why = nullptr);

}  // namespace pocsynth::engine
