// Degenerate geometry of a mechanism: what its closure (and one generic
// realisation of it) says a designer would not build, flagged, never an
// error (a tier-3 outcome).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/model/topology.h"

namespace pocsynth::engine {

/// A joint rate below this (on a unit-norm basis vector of the closure-
/// Jacobian kernel) is zero. The kernel basis comes from an SVD of a
/// unit-scale matrix (unit directions, points in a box of size ~1): the rate
/// of a joint that cannot move is round-off (~1e-15), and a moving joint's
/// rate on some basis vector is of the order of 1/sqrt(sum f) >= 0.15.
inline constexpr double kIdleRateTolerance = 1e-8;

/// Seed of the realisation on which idle joints are found.
inline constexpr std::uint64_t kDefaultDegeneracySeed = 0xde9e;

/// The values are stored (a catalogue row's degeneracy bits, bit k = kind k):
/// append new kinds, never renumber.
enum class DegeneracyKind : std::uint8_t {
  /// Revolute joints of different legs on one line that no arrangement
  /// states coaxial: the relations made them so (`base parallel, platform
  /// concurrent` of R||R||R). A coaxiality the base or platform matrix states
  /// is topology (the Exechon's two base U axes).
  kCoaxialJoints = 0,
  /// S or U centres (two or three neighbouring revolute joints of one leg
  /// through one point, not the whole leg) of different legs at one point,
  /// where no arrangement states that point (a concurrent preset or matrix
  /// joining the centres' first or last joints does).
  kCoincidentCentres = 1,
  /// A leg whose every joint is prismatic.
  kPrismaticLeg = 2,
  /// Joints whose rate is zero in every motion of the mechanism.
  kIdleJoints = 3,
};
inline constexpr int kDegeneracyKinds = 4;
/// "coaxial-joints", "coincident-centres", "prismatic-leg", "idle-joints".
const char* DegeneracyKindName(DegeneracyKind kind);
/// The names of the kinds in a mask (bit k = kind k), in kind order:
/// {"coaxial-joints", "idle-joints"}; empty for 0.
std::vector<std::string> DegeneracyKindNames(std::uint8_t kinds);

struct Degeneracy {
  DegeneracyKind kind = DegeneracyKind::kCoaxialJoints;
  /// The joints concerned: the coaxial joints, the first joint of each
  /// coincident centre, the joints of the prismatic leg, the idle joints.
  std::vector<JointRef> joints;
  /// One line for a person: "L1.J3, L2.J3, L3.J3 coaxial".
  std::string text;
};

struct DegenerateGeometry {
  std::vector<Degeneracy> found;  ///< in the order of DegeneracyKind
  /// Whether idle joints were looked for: false when no realisation with a
  /// clear rank of the closure Jacobian was found (`idle_detail` says why).
  bool idle_checked = false;
  std::string idle_detail;
  bool any() const { return !found.empty(); }
};

/// Flags the degenerate geometry of `mechanism`: coincidences that nothing
/// states, and joints that never move. The first three kinds are read from
/// the closure and the arrangements. Idle joints are a first-order
/// criterion: a joint is idle when its rate is zero on every vector of the
/// kernel of the closure Jacobian with the declared relations' equations at a
/// generic realisation (the velocities that keep the loops closed and the
/// relations). A joint idle at first order is idle in every finite
/// motion; a joint that moves only instantaneously (a shaky mechanism) is
/// not flagged. Rigid mechanisms (an empty kernel) report no idle joints:
/// every joint is idle there, and DOF 0 says it. Does not throw for a
/// closed mechanism; deterministic for a given seed.
DegenerateGeometry FindDegenerateGeometry(const Mechanism& mechanism,
                                          std::uint64_t seed = kDefaultDegeneracySeed);

}  // namespace pocsynth::engine
