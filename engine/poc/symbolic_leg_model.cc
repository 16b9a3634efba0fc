// The model leg of the symbolic POC route: the code's subspaces and the
// twists every leg of the code has, placed on realised end joints.
#include "engine/poc/symbolic_leg_model.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "engine/numeric/rank.h"

namespace pocsynth::engine {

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

}  // namespace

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

namespace {

// The twists of an end joint's coplanar class (PlaneTwists) in the
// arrangement plane of normal `normal` through the end joint `end` of type
// `end_type` (and `other`, the other end joint, where it is in the class):
// lines of the plane in general position, a second line parallel to the one
// rotation direction for a normal translation, and the coded translations
// in the plane. nullopt where they do not come out as coded.
std::optional<std::vector<Eigen::Matrix<double, 6, 1>>> PlaneMembers(
    const PlaneTwists& plane, JointType end_type, const Axis& end, JointType other_type,
    const Axis* other, const Eigen::Vector3d& normal, const Axis* first_axis,
    const Axis* last_axis, EndShape shape, Random& random) {
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  auto in_plane = [&] { return Eigen::Vector3d(random.Normal() * u + random.Normal() * v); };
  auto line = [&](const Eigen::Vector3d& direction) {
    const Eigen::Vector3d point = end.point + in_plane();
    return Twist(direction.normalized(), point.cross(direction.normalized()));
  };
  std::vector<Eigen::Matrix<double, 6, 1>> members = {JointTwist(end_type, end)};
  if (other != nullptr) members.push_back(JointTwist(other_type, *other));
  auto span = [&] {
    Matrix6X matrix(6, members.size());
    for (std::size_t i = 0; i < members.size(); ++i) matrix.col(i) = members[i];
    return TwistSpace::Span(matrix);
  };
  for (int attempt = 0; attempt < 3 && span().Rotations().dim() < plane.rotations; ++attempt) {
    members.push_back(line(in_plane()));
  }
  if (plane.normal_translation && !span().Translations().Contains(normal)) {
    // With one rotation direction, only a second line along it translates
    // normal to the plane.
    Eigen::Vector3d direction = in_plane();
    if (plane.rotations == 1) {
      for (const auto& member : members) {
        if (member.head<3>().norm() > 0.5) direction = member.head<3>();
      }
    }
    members.push_back(line(direction));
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

}  // namespace

// The known twists first (the end joints', the rotations about a common
// point, the plane class's members), then the leg's translations, then its
// rotations: about its centre (the common point where that is the centre,
// the end joints' meeting point where that is, else a point the known
// rotations allow, in general position) or, without a centre, in general
// position until the leg has its f outputs; the result must have the
// code's dimensions.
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
    const bool at_first = end == &first;
    // Where both end joints are in the class and both arrangements are
    // coplanar, the two planes are one: its members are placed once.
    if (!at_first && plane->holds_other_end && code.first_plane.rotations > 0 && base.normal) {
      continue;
    }
    const Axis* other = plane->holds_other_end ? (at_first ? &last : &first) : nullptr;
    const auto members = PlaneMembers(*plane, at_first ? ends.first : ends.last, *end,
                                      at_first ? ends.last : ends.first, other,
                                      *arrangement->normal, &first, &last, shape, random);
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

}  // namespace pocsynth::engine
