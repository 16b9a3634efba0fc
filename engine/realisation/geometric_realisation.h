// A generic geometric realisation of a closed mechanism: one axis (unit
// direction, point on the line) per joint, honouring every relation of the
// closure and no relation that the closure does not imply. Seeded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/model/closure.h"
#include "engine/model/mechanism.h"

namespace pocsynth::engine {

/// Residual below which a realised relation counts as exact: construction is
/// exact up to round-off (~1e-15 at unit scale), and 1e-9 stays far below
/// kGenericDistance and kGenericAngleTolerance, so a relation that holds and
/// one that does not can never be confused.
inline constexpr double kRealisationTolerance = 1e-9;

/// Smallest distance between two lines (or between a line and a point) that
/// the closure does not make meet or coincide. Points are drawn in a unit
/// box, where the distance of two random lines is roughly uniform near 0, so
/// a pair falls below 1e-4 with probability ~1e-4 (a 36-joint mechanism has
/// 630 pairs: a resample in a few percent of the draws); the genuine small
/// singular values this leaves are ~1e-4, far above the rank tolerance.
inline constexpr double kGenericDistance = 1e-4;

/// One joint axis in the base frame. `point` lies on the line of a revolute
/// joint; a prismatic joint has only a direction and its `point` carries no
/// meaning (it is the origin in a fresh realisation).
struct Axis {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit vector
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct Realisation {
  /// One axis per joint, indexed like the closure (Mechanism::Global).
  std::vector<Axis> axes;
  /// Unit vector per direction node of the closure (joints, then plane
  /// normals); the normal of coplanar class p is node PlaneNormalNode(p).
  std::vector<Eigen::Vector3d> node_direction;
  /// The seed that reproduces this realisation with RealiseGeometry.
  std::uint64_t seed = 0;
  /// False when every sample showed a relation that the closure does not
  /// imply (the closure misses a relation that all its geometries share, or
  /// the relations leave a choice the closure cannot express); `non_generic`
  /// then names the relation seen in the last sample.
  bool generic = true;
  std::string non_generic;
};

/// Realises the mechanism's closure with random geometry at unit scale
/// (points in a box of size ~1): a unit direction per direction class (from
/// RealiseDirections), then, the directions fixed, the positional relations
/// (coaxial, common point, coplanar) are linear and a random start is
/// projected onto their solution set. Every relation is verified to
/// kRealisationTolerance, and a sample in which two axes are related when
/// the closure does not say so (parallel, perpendicular, coaxial,
/// intersecting, or a third axis through the meeting point of two) is drawn
/// again. Reproducible for a given seed. Throws InvalidMechanism when no
/// sample satisfies the closure (no geometry exists).
Realisation RealiseGeometry(const Mechanism& mechanism, std::uint64_t seed);
/// The same without an exception where no geometry exists (an expected
/// outcome of an enumeration): nullopt, with RealiseGeometry's message in
/// `why` if given (formatted only then).
std::optional<Realisation> TryRealiseGeometry(const Mechanism& mechanism, std::uint64_t seed,
                                              std::string* why = nullptr);

/// Residual below which a declared relation still holds after the walk: the
/// moved axes carry the closure residual (1e-12) amplified by a few joint
/// compositions; a lost relation shows an error of the order of the step
/// (1e-2).
inline constexpr double kWalkRelationTolerance = 1e-7;
/// The first relation of the closure that `axes` violate by more than
/// `tolerance` (parallel, perpendicular, coaxial, common point, coplanar, the
/// required non-parallel pairs of a coplanar preset), as a one-line
/// description; empty when all hold. Plane normals are fitted from the
/// members' axes, so this works on moved axes too.
std::string FindViolatedRelation(const Closure& closure, const std::vector<Axis>& axes,
                                 double tolerance);

/// Midpoint of the common perpendicular of two non-parallel lines (their
/// meeting point when they intersect).
Eigen::Vector3d MeetingPoint(const Axis& a, const Axis& b);

/// A relation that holds in a realisation although the closure does not
/// imply it: `relation` between joints a and b, and where a third axis c
/// passes through the point where a and b meet, common point between a and c
/// too (c >= 0). `text` says it: "L1.J2 and L2.J2 are parallel".
struct UnimpliedRelation {
  int a = 0;
  int b = 0;
  int c = -1;
  Relation relation = Relation::kArbitrary;
  std::string text;
};

/// The first relation between axes that holds in `realisation` although the
/// closure does not imply it (see RealiseGeometry); nullopt when none.
std::optional<UnimpliedRelation> FindUnimplied(const Closure& closure,
                                               const Realisation& realisation);
/// Its text; empty when none.
std::string FindUnimpliedRelation(const Closure& closure, const Realisation& realisation);

/// The realisation moved by a rigid transform of the base frame.
Realisation Transformed(const Realisation& realisation, const Eigen::Isometry3d& motion);

/// A random rigid motion (uniform rotation, translation in [-1, 1]^3), seeded.
Eigen::Isometry3d RandomRigidMotion(std::uint64_t seed);

/// Distance between the lines through `a` and `b` (revolute axes).
double LineDistance(const Axis& a, const Axis& b);

/// A seed derived from `seed` and `salt` (SplitMix64), for resampling and for
/// independent random streams of one check.
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t salt);

}  // namespace pocsynth::engine
