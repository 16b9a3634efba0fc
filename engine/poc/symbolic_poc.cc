// The symbolic POC route: the code's subspaces placed on realised end
// joints, intersected leg by leg as the POC procedure does.
#include "engine/poc/symbolic_poc.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "engine/check.h"
#include "engine/error.h"
#include "engine/model/closed_leg.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/numeric/rank.h"
#include "engine/numeric/subspace.h"
#include "engine/numeric/twist_space.h"
#include "engine/random.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

const char* SymbolicStatusName(SymbolicStatus status) {
  switch (status) {
    case SymbolicStatus::kDecided: return "decided";
    case SymbolicStatus::kUncodedLeg: return "uncoded-leg";
    case SymbolicStatus::kSharedPlane: return "shared-plane";
    case SymbolicStatus::kSharedPoint: return "shared-point";
    case SymbolicStatus::kForcedAcrossLegs: return "forced-across-legs";
    case SymbolicStatus::kEndsUnfit: return "ends-unfit";
  }
  return "?";
}

namespace {

// Realised relations hold to ~1e-12; unrelated directions of a generic
// realisation stay 1e-3 apart (kGenericAngleTolerance).
constexpr double kExact = 1e-9;
constexpr double kApart = 1e-4;

Eigen::Vector3d RandomUnit(Random& random) {
  Eigen::Vector3d v;
  do {
    v = {random.Normal(), random.Normal(), random.Normal()};
  } while (v.norm() < 1e-3);
  return v.normalized();
}

bool Holds(const Eigen::Vector3d& d, const Eigen::Vector3d& reference, Bearing bearing) {
  const double sine = d.cross(reference).norm();
  const double cosine = std::abs(d.dot(reference));
  switch (bearing) {
    case Bearing::kParallel: return sine < kExact;
    case Bearing::kPerpendicular: return cosine < kExact;
    case Bearing::kGeneric: return sine > kApart && cosine > kApart;
  }
  return false;
}

// A direction of `code` on the end directions a, b of one leg: fixed where
// the bearings fix it, else a random one of those they allow. nullopt where
// the realised a, b do not fit the code (a || b although the leg has them
// apart).
std::optional<Eigen::Vector3d> Place(const DirectionCode& code, const Axis& first,
                                     const Axis& last, EndShape shape, Random& random) {
  if (!shape.parallel && first.direction.cross(last.direction).norm() < kApart) {
    return std::nullopt;
  }
  const std::vector<Eigen::Vector3d> directions = EndReferences(first, last, shape);
  std::vector<std::pair<Eigen::Vector3d, Bearing>> references;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    if (!directions[i].allFinite()) return std::nullopt;
    references.push_back({directions[i], code.to[i]});
  }
  std::vector<Eigen::Vector3d> normal_to;
  std::optional<Eigen::Vector3d> d;
  for (const auto& [reference, bearing] : references) {
    if (bearing == Bearing::kParallel) d = reference;
    if (bearing == Bearing::kPerpendicular) normal_to.push_back(reference);
  }
  for (std::size_t i = 0; !d && i < normal_to.size(); ++i) {
    for (std::size_t j = i + 1; !d && j < normal_to.size(); ++j) {
      const Eigen::Vector3d cross = normal_to[i].cross(normal_to[j]);
      if (cross.norm() > kApart) d = cross.normalized();
    }
  }
  if (!d) {
    Eigen::Vector3d v = RandomUnit(random);
    // Normal to one reference (several, all parallel: the same one).
    if (!normal_to.empty()) v -= v.dot(normal_to[0]) * normal_to[0];
    if (v.norm() < 1e-3) return std::nullopt;
    d = v.normalized();
  }
  for (const auto& [reference, bearing] : references) {
    if (!Holds(*d, reference, bearing)) return std::nullopt;
  }
  return d;
}

std::optional<Subspace3> PlaceSubspace(const SubspaceCode& code, const Axis& first,
                                       const Axis& last, EndShape shape, Random& random) {
  if (code.dim == 0) return Subspace3();
  if (code.dim == 3) return Subspace3::Full();
  const std::optional<Eigen::Vector3d> d = Place(code.direction, first, last, shape, random);
  if (!d) return std::nullopt;
  if (code.dim == 1) return Subspace3::Span(std::vector<Eigen::Vector3d>{*d});
  // The plane normal to d.
  const Eigen::Vector3d u = d->unitOrthogonal();
  return Subspace3::Span(std::vector<Eigen::Vector3d>{u, d->cross(u)});
}

Eigen::Matrix3d Cross(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

Eigen::Matrix<double, 6, 1> Twist(const Eigen::Vector3d& w, const Eigen::Vector3d& v) {
  Eigen::Matrix<double, 6, 1> twist;
  twist << w, v;
  return twist;
}

// The twist of an end joint: a rotation about its line, or a translation.
Eigen::Matrix<double, 6, 1> JointTwist(JointType type, const Axis& axis) {
  if (type == JointType::kPrismatic) return Twist(Eigen::Vector3d::Zero(), axis.direction);
  return Twist(axis.direction, axis.point.cross(axis.direction));
}

// A leg of `code` on the end joints `first`, `last`: its pure translations
// `t` and rotation directions `r` placed there, and twists in general
// position otherwise, except for the twists every such leg has: the end
// joints' own, and where an arrangement makes the legs' end joints meet at
// one point (`base_point`, `platform_point`) and the end joint meets other
// joints of its leg there, the leg's rotations about that point. A leg with
// a centre rotates about one point: that common point where it is the
// centre, the end joints' meeting point where that is, else a point in
// general position where the known twists allow. nullopt where no such leg
// fits the ends.
// The arrangement's common point or plane at one end of the legs.
struct EndArrangement {
  std::optional<Eigen::Vector3d> point;   ///< concurrent: the legs' common point
  std::optional<Eigen::Vector3d> normal;  ///< coplanar: the plane's normal
};

// The twists of an end joint's coplanar class (PlaneTwists) in the
// arrangement plane of normal `normal` through the end joint `end` (and
// `other`, the other end joint, where it is in the class): lines of the
// plane in general position, parallel to the end joint for a normal
// translation with one rotation direction, and the coded translations in
// the plane. nullopt where they do not come out as coded.
std::optional<std::vector<Eigen::Matrix<double, 6, 1>>> PlaneMembers(
    const PlaneTwists& plane, const Axis& end, const Axis* other, const Eigen::Vector3d& normal,
    const Axis* first_axis, const Axis* last_axis, EndShape shape, Random& random) {
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  auto in_plane = [&] { return Eigen::Vector3d(random.Normal() * u + random.Normal() * v); };
  auto line = [&](const Eigen::Vector3d& direction) {
    const Eigen::Vector3d point = end.point + in_plane();
    return Twist(direction.normalized(), point.cross(direction.normalized()));
  };
  std::vector<Eigen::Matrix<double, 6, 1>> members = {
      Twist(end.direction, end.point.cross(end.direction))};
  if (other != nullptr) members.push_back(Twist(other->direction, other->point.cross(other->direction)));
  auto span = [&] {
    Matrix6X matrix(6, members.size());
    for (std::size_t i = 0; i < members.size(); ++i) matrix.col(i) = members[i];
    return TwistSpace::Span(matrix);
  };
  for (int attempt = 0; attempt < 3 && span().Rotations().dim() < plane.rotations; ++attempt) {
    members.push_back(line(in_plane()));
  }
  if (plane.normal_translation && !span().Translations().Contains(normal)) {
    members.push_back(line(plane.rotations == 1 ? end.direction : in_plane()));
  }
  if (plane.in_plane.dim == 2) {
    members.push_back(Twist(Eigen::Vector3d::Zero(), u));
    members.push_back(Twist(Eigen::Vector3d::Zero(), v));
  } else if (plane.in_plane.dim == 1) {
    // The coded direction, which the plane's normal fixes with the end
    // joint's where the code leaves it free in the plane.
    const std::optional<Eigen::Vector3d> placed =
        Place(plane.in_plane.direction, *first_axis, *last_axis, shape, random);
    if (!placed) return std::nullopt;
    Eigen::Vector3d direction = *placed - placed->dot(normal) * normal;
    if (direction.norm() < 1e-6) return std::nullopt;
    members.push_back(Twist(Eigen::Vector3d::Zero(), direction.normalized()));
  }
  const TwistSpace made = span();
  const Subspace3 translations = made.Translations();
  const Subspace3 in_plane_translations = Subspace3::Intersect(
      translations, Subspace3::Span(std::vector<Eigen::Vector3d>{u, v}));
  if (made.Rotations().dim() != plane.rotations ||
      translations.Contains(normal) != plane.normal_translation ||
      in_plane_translations.dim() != plane.in_plane.dim) {
    return std::nullopt;
  }
  return members;
}

std::optional<TwistSpace> ModelLeg(const LegPocCode& code, const Subspace3& t,
                                   const Subspace3& r, const Axis& first, const Axis& last,
                                   const EndArrangement& base, const EndArrangement& platform,
                                   EndShape shape, Random& random) {
  const EndCode& ends = code.ends;
  const std::optional<Eigen::Vector3d>& base_point = base.point;
  const std::optional<Eigen::Vector3d>& platform_point = platform.point;
  // Known rotations: (point, direction).
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> known;
  if (ends.first == JointType::kRevolute) known.push_back({first.point, first.direction});
  if (!ends.one_joint && ends.last == JointType::kRevolute) {
    known.push_back({last.point, last.direction});
  }
  // The joints of an end joint's plane class in a coplanar arrangement's
  // plane: their rotations are known, their translations kept aside.
  std::vector<Eigen::Matrix<double, 6, 1>> plane_twists;
  const std::pair<const PlaneTwists*, std::pair<const Axis*, const EndArrangement*>> planes[] = {
      {&code.first_plane, {&first, &base}}, {&code.last_plane, {&last, &platform}}};
  for (const auto& [plane, where] : planes) {
    const auto& [end, arrangement] = where;
    if (plane->rotations == 0 || !arrangement->normal) continue;
    const Axis* other = plane->holds_other_end ? (end == &first ? &last : &first) : nullptr;
    const auto members =
        PlaneMembers(*plane, *end, other, *arrangement->normal, &first, &last, shape, random);
    if (!members) return std::nullopt;
    for (const auto& twist : *members) {
      if (twist.head<3>().norm() > 0.5) {
        known.push_back({twist.head<3>().cross(twist.tail<3>()), twist.head<3>()});
      } else {
        plane_twists.push_back(twist);
      }
    }
  }
  const std::pair<const std::optional<Eigen::Vector3d>*, const SubspaceCode*> about[] = {
      {ends.first_in_point ? &base_point : nullptr, &code.first_point_rotations},
      {ends.last_in_point ? &platform_point : nullptr, &code.last_point_rotations}};
  for (const auto& [point, rotations] : about) {
    if (point == nullptr || !point->has_value()) continue;
    const std::optional<Subspace3> directions =
        PlaceSubspace(*rotations, first, last, shape, random);
    if (!directions) return std::nullopt;
    for (int k = 0; k < directions->dim(); ++k) {
      known.push_back({**point, directions->basis().col(k)});
    }
  }

  std::vector<Eigen::Matrix<double, 6, 1>> twists = plane_twists;
  for (int k = 0; k < t.dim(); ++k) twists.push_back(Twist(Eigen::Vector3d::Zero(), t.basis().col(k)));
  for (const auto& [point, direction] : known) twists.push_back(Twist(direction, point.cross(direction)));
  if (ends.first == JointType::kPrismatic) twists.push_back(JointTwist(ends.first, first));
  if (!ends.one_joint && ends.last == JointType::kPrismatic) {
    twists.push_back(JointTwist(ends.last, last));
  }
  if (code.centre != Centre::kNone && r.dim() > 0) {
    const Eigen::Matrix3d q = Eigen::Matrix3d::Identity() - t.basis() * t.basis().transpose();
    Eigen::Vector3d c;
    if (code.centre_at_first_point && ends.first_in_point && base_point) {
      c = *base_point;
    } else if (code.centre_at_last_point && ends.last_in_point && platform_point) {
      c = *platform_point;
    } else if (code.centre == Centre::kAtMeet) {
      c = MeetingPoint(first, last);
    } else {
      // c with Q((c - p) x u) = 0 for each known rotation (p, u): it is one
      // of the leg's; the rest of c in general position.
      Eigen::MatrixXd system = Eigen::MatrixXd::Zero(3 * std::max<std::size_t>(1, known.size()), 3);
      Eigen::VectorXd target = Eigen::VectorXd::Zero(system.rows());
      for (std::size_t i = 0; i < known.size(); ++i) {
        const auto& [p, u] = known[i];
        // (c - p) x u = -[u]x c - p x u, so Q [u]x c = -Q (p x u).
        system.middleRows<3>(3 * i) = q * Cross(u);
        target.segment<3>(3 * i) = -q * p.cross(u);
      }
      const Eigen::Vector3d particular = MinimumNormSolution(system, target);
      if ((system * particular - target).norm() > 1e-9) return std::nullopt;
      // Plus a random element of the null space.
      const Eigen::MatrixXd null = NullSpace(system);
      Eigen::VectorXd weights(null.cols());
      for (int i = 0; i < null.cols(); ++i) weights[i] = random.Normal();
      const Eigen::Vector3d free = null * weights;
      c = particular + free;
    }
    for (int k = 0; k < r.dim(); ++k) {
      const Eigen::Vector3d w = r.basis().col(k);
      twists.push_back(Twist(w, c.cross(w)));
    }
  } else {
    // Twists in general position with rotations in r until the leg has its
    // f outputs (without a centre the leg rotates: any point is a centre of
    // a leg without rotations).
    for (int attempt = 0; attempt < code.joints + 2; ++attempt) {
      Matrix6X so_far(6, twists.size());
      for (std::size_t i = 0; i < twists.size(); ++i) so_far.col(i) = twists[i];
      if (TwistSpace::Span(so_far).dim() >= code.joints) break;
      Eigen::VectorXd weights(r.dim());
      for (int i = 0; i < r.dim(); ++i) weights[i] = random.Normal();
      const Eigen::Vector3d w = r.basis() * weights;
      twists.push_back(Twist(w, Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal())));
    }
  }
  Matrix6X matrix(6, twists.size());
  for (std::size_t i = 0; i < twists.size(); ++i) matrix.col(i) = twists[i];
  TwistSpace space = TwistSpace::Span(matrix);
  // The model must be a leg of the code: f independent twists, the code's
  // translations and rotations.
  if (space.dim() != code.joints || space.Translations().dim() != t.dim() ||
      space.Rotations().dim() != r.dim()) {
    return std::nullopt;
  }
  return space;
}

// A leg of the end joints alone, with their relations to each other. Its
// clause closure holds all of them (a relation that a stronger one hides
// in a matrix, as a common point hides a perpendicularity, included).
ClosedLeg EndLeg(const EndCode& ends) {
  LegSpec spec;
  spec.label = "leg";
  spec.joints = {ends.first};
  if (!ends.one_joint) {
    spec.joints.push_back(ends.last);
    const std::pair<bool, Relation> relations[] = {
        {ends.parallel, Relation::kParallel},       {ends.coaxial, Relation::kCoaxial},
        {ends.perpendicular, Relation::kPerpendicular},
        {ends.common_point, Relation::kCommonPoint}, {ends.coplanar, Relation::kCoplanar}};
    for (const auto& [holds, relation] : relations) {
      if (holds) spec.clauses.push_back({0, 1, relation, spec.label});
    }
  }
  Closure clauses = LegClauseClosure(spec);
  return ClosedLeg{ClosedMatrix(CloseLeg(spec)), std::move(spec), std::move(clauses), 0, 0};
}

// The end joints of `legs` legs `end_leg` with the presets: what the
// arrangements relate. nullopt where they contradict each other, or make
// end joints of different legs one line (parallel and concurrent, say),
// which relates the legs' planes and points beyond what the code describes.
std::optional<Mechanism> EndJoints(int legs, ArrangementPreset base, ArrangementPreset platform,
                                   const ClosedLeg& end_leg) {
  const std::vector<const ClosedLeg*> copies(legs, &end_leg);
  std::optional<Mechanism> joints =
      Mechanism::TryOf(copies, {base, {}, "base"}, {platform, {}, "platform"});
  if (!joints) return std::nullopt;
  const Closure& closure = joints->closure();
  for (int i = 0; i < closure.size(); ++i) {
    for (int j = i + 1; j < closure.size(); ++j) {
      if (joints->RefOf(i).leg != joints->RefOf(j).leg && closure.Coaxial(i, j)) {
        return std::nullopt;
      }
    }
  }
  return joints;
}

}  // namespace

SymbolicPoc EvaluateSymbolicPoc(int legs, ArrangementPreset base, ArrangementPreset platform,
                                const LegPocCode& code, std::uint64_t seed) {
  POCSYNTH_CHECK(legs >= 1 && legs <= 6);
  SymbolicPoc out;
  if (!code.coded()) {
    out.status = SymbolicStatus::kUncodedLeg;
    return out;
  }
  const EndCode& ends = code.ends;
  // A joint through a point of the arrangement plane, normal to its normal,
  // lies in it (Closure's LinesThroughAPointOfAPlaneJoinIt): a middle joint
  // that meets the end joint can join the plane as well. Concurrent end
  // lines whose directions are all normal to one direction lie in one plane
  // too: a _|_ b with the other end parallel, or a || b with it coplanar.
  const auto planar = [&](ArrangementPreset end, ArrangementPreset other) {
    return end == ArrangementPreset::kCoplanar ||
           (end == ArrangementPreset::kConcurrent &&
            ((other == ArrangementPreset::kParallel && ends.perpendicular) ||
             (other == ArrangementPreset::kCoplanar && ends.parallel)));
  };
  // Under a coplanar arrangement a revolute end joint's own plane class,
  // as the leg states it and complete, is the arrangement plane, which the
  // code's plane twists model (PlaneMembers).
  const auto unseen = [&](ArrangementPreset end, ArrangementPreset other, bool in_plane,
                          bool in_point, const PlaneTwists& plane) {
    if (!planar(end, other) || !(in_plane || in_point)) return false;
    // With the other end parallel, the plane's members take the shared
    // direction (a middle joint along it), which the plane code leaves free.
    return !(end == ArrangementPreset::kCoplanar && other != ArrangementPreset::kParallel &&
             !in_point && plane.rotations > 0 && plane.complete);
  };
  if (legs >= 2 &&
      (unseen(base, platform, ends.first_in_plane, ends.first_in_point, code.first_plane) ||
       unseen(platform, base, ends.last_in_plane, ends.last_in_point, code.last_plane))) {
    out.status = SymbolicStatus::kSharedPlane;
    return out;
  }
  // Points the arrangements share that the code does not see:
  // - both ends concurrent and a plane of the leg through an end joint (the
  //   realisation can force the two common points into one: three planes
  //   each through both, forced_relations.h), or a || b with an end joint
  //   meeting others of its leg;
  // - a concurrent end with a || b and a plane in the leg (the realisation
  //   can force the ends coaxial);
  // - a concurrent end whose joint meets others of its leg, the other end
  //   parallel: middle joints through the common point normal to (or along)
  //   the shared direction lie in one plane (or on one line) in all legs.
  const bool base_concurrent = base == ArrangementPreset::kConcurrent;
  const bool platform_concurrent = platform == ArrangementPreset::kConcurrent;
  const bool in_point = ends.first_in_point || ends.last_in_point;
  const bool shared_point =
      (base_concurrent && platform_concurrent &&
       (ends.first_in_plane || ends.last_in_plane || (ends.parallel && in_point))) ||
      ((base_concurrent || platform_concurrent) && ends.parallel && ends.has_plane) ||
      (base_concurrent && platform == ArrangementPreset::kParallel && ends.first_in_point) ||
      (platform_concurrent && base == ArrangementPreset::kParallel && ends.last_in_point);
  if (legs >= 2 && shared_point) {
    out.status = SymbolicStatus::kSharedPoint;
    return out;
  }
  if (legs >= 2 && ends.middle_fixed && base == ArrangementPreset::kParallel &&
      platform == ArrangementPreset::kParallel) {
    out.status = SymbolicStatus::kForcedAcrossLegs;
    return out;
  }
  const ClosedLeg end_leg = EndLeg(ends);
  const std::optional<Mechanism> joints = EndJoints(legs, base, platform, end_leg);
  // The end joints' lines, not only their directions: an arrangement can
  // force a point relation the closure does not derive (forced_relations.h).
  const std::optional<Realisation> geometry =
      joints ? TryRealiseGeometry(*joints, seed) : std::nullopt;
  if (!geometry || !geometry->generic) {
    out.status = SymbolicStatus::kEndsUnfit;
    return out;
  }
  const EndShape shape = code.Shape();
  Random random(seed ^ 0x5eb01c);
  // The legs' common points under concurrent arrangements.
  const auto common_point = [&](ArrangementPreset preset,
                                bool last_joint) -> std::optional<Eigen::Vector3d> {
    if (legs < 2 || preset != ArrangementPreset::kConcurrent) return std::nullopt;
    const auto axis = [&](int l) -> const Axis& {
      return geometry->axes[joints->Global(l, last_joint ? joints->joint_count(l) - 1 : 0)];
    };
    return MeetingPoint(axis(0), axis(1));
  };
  const auto plane_normal = [&](ArrangementPreset preset,
                                bool last_joint) -> std::optional<Eigen::Vector3d> {
    if (legs < 2 || preset != ArrangementPreset::kCoplanar) return std::nullopt;
    const Closure& closure = joints->closure();
    const int joint = joints->Global(0, last_joint ? joints->joint_count(0) - 1 : 0);
    return geometry->node_direction[closure.PlaneNormalNode(closure.PlaneClass(joint))];
  };
  const EndArrangement base_end{common_point(base, false), plane_normal(base, false)};
  const EndArrangement platform_end{common_point(platform, true), plane_normal(platform, true)};
  std::vector<TwistSpace> spaces;
  for (int l = 0; l < legs; ++l) {
    const Axis& first = geometry->axes[joints->Global(l, 0)];
    const Axis& last = geometry->axes[joints->Global(l, joints->joint_count(l) - 1)];
    const auto t = PlaceSubspace(code.translations, first, last, shape, random);
    const auto r = PlaceSubspace(code.rotations, first, last, shape, random);
    std::optional<TwistSpace> space;
    if (t && r) {
      space = ModelLeg(code, *t, *r, first, last, base_end, platform_end, shape, random);
    }
    if (!space) {
      out.status = SymbolicStatus::kEndsUnfit;
      return out;
    }
    spaces.push_back(std::move(*space));
  }

  // The POC procedure on the model twist spaces, as mobility.cc runs it:
  // loop j joins the sub-PM of legs 1..j with leg j+1.
  TwistSpace sub_pm = spaces[0];
  int sum_xi = 0;
  for (int l = 1; l < legs; ++l) {
    const TwistSpace loop_union = TwistSpace::Sum(sub_pm, spaces[l]);
    out.loop_xi_t[l - 1] = static_cast<std::int8_t>(loop_union.xi_t());
    out.loop_xi_r[l - 1] = static_cast<std::int8_t>(loop_union.xi_r());
    sum_xi += loop_union.dim();
    out.overconstraints += 6 - loop_union.dim();
    sub_pm = TwistSpace::Intersect(sub_pm, spaces[l]);
  }
  out.dof = std::max(0, legs * code.joints - sum_xi);
  out.t = out.dof == 0 ? 0 : sub_pm.Translations().dim();
  out.r = out.dof == 0 ? 0 : sub_pm.Rotations().dim();
  return out;
}

}  // namespace pocsynth::engine
