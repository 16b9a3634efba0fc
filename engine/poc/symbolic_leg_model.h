// The model leg of the symbolic POC route (symbolic_poc.h): a twist space
// of a leg of a given code (leg_poc_code.h) placed on realised end joints,
// generic except for what the code says of it.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "engine/numeric/subspace.h"
#include "engine/numeric/twist_space.h"
#include "engine/poc/leg_poc_code.h"
#include "engine/random.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// The arrangement's common point or plane at one end of the legs.
struct EndArrangement {
  std::optional<Eigen::Vector3d> point;   ///< concurrent: the legs' common point
  std::optional<Eigen::Vector3d> normal;  ///< coplanar: the plane's normal
};

/// A subspace of `code` on the end joints `first`, `last`: its line or
/// normal fixed where the bearings fix it, else random among those they
/// allow. nullopt where the end joints do not fit the code (a || b although
/// the leg has them apart).
std::optional<Subspace3> PlaceSubspace(const SubspaceCode& code, const Axis& first,
                                       const Axis& last, EndShape shape, Random& random);

/// A leg of `code` on the end joints `first`, `last`, with its pure
/// translations `t` and rotation directions `r` (placed by PlaceSubspace):
/// twists in general position, except for the twists every such leg has (its
/// end joints' own; its rotations about an end joint's common point, at the
/// arrangement's common point; the joints of an end joint's plane class in
/// the arrangement's plane) and, for a leg with a centre, every rotation
/// about one point. nullopt where no such leg fits the ends.
std::optional<TwistSpace> ModelLeg(const LegPocCode& code, const Subspace3& t,
                                   const Subspace3& r, const Axis& first, const Axis& last,
                                   const EndArrangement& base, const EndArrangement& platform,
                                   EndShape shape, Random& random);

}  // namespace pocsynth::engine
