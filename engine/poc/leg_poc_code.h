// A leg's POC as a code (issue 24; the seed paper's "digital model" of a
// leg): its pure translations and its rotation directions, each a subspace
// of R^3 written by how its line (dimension 1) or its normal (dimension 2)
// bears on the directions the leg's end joints fix (the first joint's a, the
// last's b, their common normal, ...). Only the end joints are related to other
// legs (by the base and platform arrangements), so two legs of one code
// give the same intersections with the same arrangements, whatever their
// middle joints (symbolic_poc.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "engine/model/closed_leg.h"
#include "engine/model/topology.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// How a direction bears on one reference direction.
enum class Bearing : std::uint8_t { kGeneric = 0, kParallel = 1, kPerpendicular = 2 };

/// The directions a leg's end joints fix: a, b, their common normal
/// n = a x b, and the directions a x n, b x n (in the plane of a and b,
/// normal to a, to b). Where a || b: a, and for two revolute end joints on
/// distinct lines the direction m from the first line to the last (normal
/// to a) and the normal a x m of their plane; else a alone.
inline constexpr int kReferenceCount = 5;

/// A direction by its bearings on the references, in that order; kGeneric
/// past the references there are.
struct DirectionCode {
  std::array<Bearing, kReferenceCount> to{};
  friend bool operator==(const DirectionCode&, const DirectionCode&) = default;
};

/// How a leg's end joints stand to each other, for EndReferences.
struct EndShape {
  bool parallel = false;     ///< a || b (or one joint)
  bool lines_apart = false;  ///< a || b on two distinct revolute lines
};

/// The references of the end joints `first`, `last` (unit directions), in
/// DirectionCode's order.
std::vector<Eigen::Vector3d> EndReferences(const Axis& first, const Axis& last, EndShape shape);

/// A subspace of R^3: dimension 0..3; for 1 its line, for 2 its normal.
struct SubspaceCode {
  int dim = 0;
  DirectionCode direction;
  friend bool operator==(const SubspaceCode&, const SubspaceCode&) = default;
};

/// Why a leg has no code (then its mechanisms are undecided by the codes).
enum class UncodedReason : std::uint8_t {
  kCoded,
  kNoGeneric,    ///< the leg's realisation is not generic
  kAmbiguous,    ///< a bearing is neither exact nor clearly generic
  kDegenerate,   ///< fewer independent outputs than joints
};

/// The relations of the first and the last joint to each other (the part of
/// the leg that the arrangements see), and whether each end joint shares a
/// coplanar class or a common point with other joints of the leg (a coplanar
/// or concurrent arrangement then merges that plane or point with the base's
/// or platform's, which relates middle joints across legs: outside what the
/// code describes).
struct EndCode {
  JointType first = JointType::kRevolute;
  JointType last = JointType::kRevolute;
  bool one_joint = false;  ///< first and last are the same joint
  bool parallel = false;
  bool coaxial = false;
  bool perpendicular = false;
  bool common_point = false;
  bool coplanar = false;
  bool first_in_plane = false;
  bool last_in_plane = false;
  bool first_in_point = false;
  bool last_in_point = false;
  /// A middle joint's direction is fixed by the end joints' (normal to
  /// both, say): where both arrangements share the end directions, such
  /// joints of all legs are parallel, which the closure does not derive
  /// (it does not know a and b apart) and the realisation forces.
  bool middle_fixed = false;
  /// The leg has a coplanar class (of two or more joints).
  bool has_plane = false;
  friend bool operator==(const EndCode&, const EndCode&) = default;
};

/// Whether the leg's rotations are all about one point modulo its pure
/// translations (a centre c: every twist of the leg is a translation of the
/// leg plus a rotation (w, c x w)), as a spherical wrist's are about its
/// centre, and whether that point can be the meeting point of the end joints.
enum class Centre : std::uint8_t {
  kNone,    ///< no such point: the rotations have pitch about every point
  kFree,    ///< one exists (a point fixed by middle joints, or any point)
  kAtMeet,  ///< the meeting point of the first and last joints is one
};

/// The twists of the joints in an end joint's coplanar class as the leg's
/// clauses state it (rotations about lines of that plane,
/// translations): the dimension of their rotation directions (0 where the
/// end joint shares no stated plane), whether they span the translation
/// normal to the plane, and their translations in the plane. A coplanar
/// arrangement puts those joints of every leg in its plane.
struct PlaneTwists {
  int rotations = 0;
  bool normal_translation = false;
  bool holds_other_end = false;  ///< the other end joint is in the class
  /// A member meets a joint outside the class, or a member other than an
  /// end joint has its direction related to one outside. The first joint
  /// then passes through a point of the arrangement plane and can join it
  /// (Closure's LinesThroughAPointOfAPlaneJoinIt) with what the code does
  /// not place (3-R#R*R||P; 1_|_3; 2_|_4, base coplanar); the second is not
  /// in general position in the plane (3-R-R||P-R||P; 2#4; 2#5, platform
  /// coplanar). The other members are placed in general position in the
  /// plane. Members the leg's closure derives (a line through a point of
  /// the plane, normal to its normal) are placed like the stated ones; on
  /// the 4- and 5-joint jobs every plane that has one is also tied outside,
  /// so that case is not yet put to the agreement test.
  bool tied_outside = false;
  SubspaceCode in_plane;
  friend bool operator==(const PlaneTwists&, const PlaneTwists&) = default;
};

struct LegPocCode {
  UncodedReason reason = UncodedReason::kCoded;
  EndCode ends;
  /// EndReferences' shape of this leg's end joints.
  EndShape Shape() const;
  int joints = 0;
  SubspaceCode translations;  ///< the leg's pure translations
  SubspaceCode rotations;     ///< its rotation directions
  Centre centre = Centre::kNone;
  /// Where an end joint meets other joints of the leg (EndCode::first_in_point,
  /// last_in_point): the directions of the leg's rotations about that point
  /// (twists (w, p x w) of the leg), and whether the point is a centre. A
  /// concurrent arrangement makes that point the legs' common one.
  SubspaceCode first_point_rotations;
  SubspaceCode last_point_rotations;
  bool centre_at_first_point = false;
  bool centre_at_last_point = false;
  PlaneTwists first_plane;
  PlaneTwists last_plane;
  bool coded() const { return reason == UncodedReason::kCoded; }
  friend bool operator==(const LegPocCode&, const LegPocCode&) = default;
};

/// The code of a closed leg, read on its generic realisation (seed `seed`):
/// the leg's twist space (ComputeLegPoc) there, its pure translations and
/// rotation directions, and their bearings on the end joints.
LegPocCode LegPocCodeOf(const ClosedLeg& leg, std::uint64_t seed);

/// The code in 128 bits, equal for equal codes (a table key).
using LegPocKey = std::array<std::uint64_t, 2>;
LegPocKey PackLegPocCode(const LegPocCode& code);

}  // namespace pocsynth::engine
