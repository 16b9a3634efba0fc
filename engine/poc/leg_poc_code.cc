// A leg's POC as a code: the bearings of its translation and rotation
// subspaces on its end joints.
#include "engine/poc/leg_poc_code.h"

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "engine/check.h"
#include "engine/model/mechanism.h"
#include "engine/numeric/rank.h"
#include "engine/numeric/twist_space.h"
#include "engine/poc/leg_poc.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

namespace {

// A bearing is exact below kExact (realised relations hold to ~1e-12) and
// generic above kClear: a generic realisation keeps unrelated directions
// 1e-3 apart (kGenericAngleTolerance); what falls between is no code.
constexpr double kExact = 1e-7;
constexpr double kClear = 1e-5;

std::optional<Bearing> BearingOf(const Eigen::Vector3d& d, const Eigen::Vector3d& reference) {
  const double sine = d.cross(reference).norm();
  const double cosine = std::abs(d.dot(reference));
  if (sine < kExact) return Bearing::kParallel;
  if (cosine < kExact) return Bearing::kPerpendicular;
  if (sine > kClear && cosine > kClear) return Bearing::kGeneric;
  return std::nullopt;
}

std::optional<SubspaceCode> CodeOf(const Subspace3& space, const Axis& first, const Axis& last,
                                   EndShape shape) {
  SubspaceCode code;
  code.dim = space.dim();
  if (code.dim == 0 || code.dim == 3) return code;
  const Eigen::Vector3d d = code.dim == 1 ? Eigen::Vector3d(space.basis().col(0).normalized())
                                          : space.Normal();
  const std::vector<Eigen::Vector3d> references = EndReferences(first, last, shape);
  for (std::size_t i = 0; i < references.size(); ++i) {
    const auto bearing = BearingOf(d, references[i]);
    if (!bearing) return std::nullopt;
    code.direction.to[i] = *bearing;
  }
  return code;
}

bool SharesAPlane(const Closure& closure, int joint) {
  for (int other = 0; other < closure.size(); ++other) {
    if (other != joint && closure.Coplanar(joint, other)) return true;
  }
  return false;
}

bool SharesAPoint(const Closure& closure, int joint) {
  for (int other = 0; other < closure.size(); ++other) {
    if (other != joint && closure.CommonPoint(joint, other)) return true;
  }
  return false;
}

// The least-squares centre of `space`: c with Q (v_k - c x w_k) = 0 for a
// twist (w_k, v_k) of the space over each rotation direction w_k, Q the
// projection normal to the pure translations; and its residual. With
// c x w = -[w]x c the conditions are Q [w_k]x c = -Q v_k.
std::pair<Eigen::Vector3d, double> CentreOf(const TwistSpace& space) {
  const Subspace3 translations = space.Translations();
  const Subspace3 rotations = space.Rotations();
  const Eigen::Matrix3d q =
      Eigen::Matrix3d::Identity() - translations.basis() * translations.basis().transpose();
  const auto& basis = space.basis();
  const int r = rotations.dim();
  if (r == 0) return {Eigen::Vector3d::Zero(), 0.0};
  Eigen::MatrixXd system(3 * r, 3);
  Eigen::VectorXd target(3 * r);
  for (int k = 0; k < r; ++k) {
    const Eigen::Vector3d w = rotations.basis().col(k);
    // A twist of the space whose angular part is w.
    const Eigen::VectorXd x = MinimumNormSolution(basis.topRows<3>(), w);
    const Eigen::Vector3d v = basis.bottomRows<3>() * x;
    Eigen::Matrix3d cross_w;  // [w]x
    cross_w << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    system.middleRows<3>(3 * k) = q * cross_w;
    target.segment<3>(3 * k) = -q * v;
  }
  const Eigen::Vector3d c = MinimumNormSolution(system, target);
  return {c, (system * c - target).norm()};
}

bool IsCentre(const TwistSpace& space, const Eigen::Vector3d& c) {
  const Subspace3 translations = space.Translations();
  const Eigen::Matrix3d q =
      Eigen::Matrix3d::Identity() - translations.basis() * translations.basis().transpose();
  const auto& basis = space.basis();
  for (int col = 0; col < basis.cols(); ++col) {
    const Eigen::Vector3d w = basis.col(col).head<3>();
    const Eigen::Vector3d v = basis.col(col).tail<3>();
    if ((q * (v - c.cross(w))).norm() > kExact) return false;
  }
  return true;
}

// The directions w of the space's rotations about `p`: twists (w, p x w).
Subspace3 RotationsAbout(const TwistSpace& space, const Eigen::Vector3d& p) {
  const auto& basis = space.basis();
  Eigen::Matrix3d cross_p;  // [p]x
  cross_p << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  const Eigen::MatrixXd conditions = basis.bottomRows<3>() - cross_p * basis.topRows<3>();
  const Eigen::MatrixXd null = NullSpace(conditions);
  if (null.cols() == 0) return Subspace3();
  return Subspace3::SpanOfColumns(basis.topRows<3>() * null);
}

// The point where `joint` meets another joint of its point class.
std::optional<Eigen::Vector3d> CommonPointOf(const Closure& closure,
                                             const std::vector<Axis>& axes, int joint) {
  for (int other = 0; other < closure.size(); ++other) {
    // A coaxial joint meets it everywhere: the point is where another meets.
    if (other != joint && closure.CommonPoint(joint, other) && !closure.Parallel(joint, other)) {
      return MeetingPoint(axes[joint], axes[other]);
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Eigen::Vector3d> EndReferences(const Axis& first, const Axis& last, EndShape shape) {
  const Eigen::Vector3d& a = first.direction;
  if (shape.parallel) {
    if (!shape.lines_apart) return {a};
    Eigen::Vector3d m = last.point - first.point;
    m -= m.dot(a) * a;
    m.normalize();
    return {a, m, a.cross(m).normalized()};
  }
  const Eigen::Vector3d& b = last.direction;
  const Eigen::Vector3d n = a.cross(b).normalized();
  return {a, b, n, a.cross(n).normalized(), b.cross(n).normalized()};
}

EndShape LegPocCode::Shape() const {
  EndShape shape;
  shape.parallel = ends.one_joint || ends.parallel;
  shape.lines_apart = shape.parallel && !ends.one_joint && !ends.coaxial &&
                      ends.first == JointType::kRevolute && ends.last == JointType::kRevolute;
  return shape;
}

LegPocCode LegPocCodeOf(const ClosedLeg& leg, std::uint64_t seed) {
  LegPocCode code;
  const int f = leg.joints();
  code.joints = f;
  const std::optional<Mechanism> alone = Mechanism::TryOf(
      {&leg}, {ArrangementPreset::kGeneral, {}, "base"},
      {ArrangementPreset::kGeneral, {}, "platform"});
  POCSYNTH_CHECK(alone.has_value());  // a closed leg of the table is consistent
  const Closure& closure = alone->closure();
  const int last = f - 1;
  EndCode& ends = code.ends;
  ends.first = leg.spec.joints.front();
  ends.last = leg.spec.joints.back();
  ends.one_joint = f == 1;
  if (f > 1) {
    ends.parallel = closure.Parallel(0, last);
    ends.coaxial = closure.Coaxial(0, last);
    ends.perpendicular = closure.Perpendicular(0, last);
    ends.common_point = closure.CommonPoint(0, last);
    ends.coplanar = closure.Coplanar(0, last);
  }
  ends.first_in_plane = SharesAPlane(closure, 0);
  ends.last_in_plane = SharesAPlane(closure, last);
  for (int j = 0; j < f && !ends.has_plane; ++j) ends.has_plane = SharesAPlane(closure, j);
  ends.first_in_point = SharesAPoint(closure, 0);
  ends.last_in_point = SharesAPoint(closure, last);

  const std::optional<Realisation> geometry = TryRealiseGeometry(*alone, seed);
  if (!geometry || !geometry->generic) {
    code.reason = UncodedReason::kNoGeneric;
    return code;
  }
  const LegPoc poc = ComputeLegPoc(closure, 0, f, geometry->axes);
  if (poc.space.dim() != f) {
    code.reason = UncodedReason::kDegenerate;
    return code;
  }
  const Axis& first = geometry->axes[0];
  const Axis& last_axis = geometry->axes[last];
  // The closure's parallel: a realised a || b that it does not imply would
  // have made the realisation non-generic.
  const EndShape shape = code.Shape();
  const auto translations = CodeOf(poc.space.Translations(), first, last_axis, shape);
  const auto rotations = CodeOf(poc.space.Rotations(), first, last_axis, shape);
  if (!translations || !rotations) {
    code.reason = UncodedReason::kAmbiguous;
    return code;
  }
  code.translations = *translations;
  code.rotations = *rotations;
  // A middle joint whose direction the end directions fix, other than a or
  // b itself (EndCode::middle_fixed). Where a || b, a is the only direction
  // other legs share: nothing new is fixed.
  const std::vector<Eigen::Vector3d> references = EndReferences(first, last_axis, shape);
  for (int j = 1; j + 1 < f && !shape.parallel && !ends.middle_fixed; ++j) {
    const Eigen::Vector3d& d = geometry->axes[j].direction;
    if (BearingOf(d, references[0]) == Bearing::kParallel ||
        BearingOf(d, references[1]) == Bearing::kParallel) {
      continue;
    }
    std::vector<Eigen::Vector3d> normal_to;
    for (std::size_t i = 0; i < references.size(); ++i) {
      const auto bearing = BearingOf(d, references[i]);
      if (bearing == Bearing::kParallel) ends.middle_fixed = true;
      if (bearing == Bearing::kPerpendicular) normal_to.push_back(references[i]);
    }
    for (std::size_t x = 0; x < normal_to.size(); ++x) {
      for (std::size_t y = x + 1; y < normal_to.size(); ++y) {
        if (normal_to[x].cross(normal_to[y]).norm() > kClear) ends.middle_fixed = true;
      }
    }
  }
  const auto [centre, residual] = CentreOf(poc.space);
  if (residual < kExact && IsCentre(poc.space, centre)) {
    code.centre = Centre::kFree;
    if (f > 1 && ends.common_point && !ends.parallel &&
        IsCentre(poc.space, MeetingPoint(geometry->axes[0], geometry->axes[last]))) {
      code.centre = Centre::kAtMeet;
    }
  }
  // The twists of the joints in the end joints' coplanar classes, as the
  // leg's clauses state them: a mechanism states its arrangements on those
  // classes (which merges them with a coplanar arrangement's plane), and
  // only then derives the lines that join a plane through a point of it
  // (Closure::Finalize), which join the arrangement plane no more.
  const Closure& stated = leg.clauses;
  for (const bool at_first : {true, false}) {
    const int end = at_first ? 0 : last;
    if (!SharesAPlane(stated, end)) continue;
    std::vector<Eigen::Matrix<double, 6, 1>> members;
    for (int j = 0; j < f; ++j) {
      if (j != end && !stated.Coplanar(end, j)) continue;
      const Axis& axis = geometry->axes[j];
      Eigen::Matrix<double, 6, 1> twist;
      if (closure.type(j) == JointType::kPrismatic) {
        twist << Eigen::Vector3d::Zero(), axis.direction;
      } else {
        twist << axis.direction, axis.point.cross(axis.direction);
      }
      members.push_back(twist);
    }
    Matrix6X matrix(6, members.size());
    for (std::size_t i = 0; i < members.size(); ++i) matrix.col(i) = members[i];
    const TwistSpace span = TwistSpace::Span(matrix);
    const Eigen::Vector3d normal =
        geometry->node_direction[closure.PlaneNormalNode(closure.PlaneClass(end))];
    const Subspace3 translations = span.Translations();
    const Eigen::Vector3d u = normal.unitOrthogonal();
    const Subspace3 in_plane = Subspace3::Intersect(
        translations, Subspace3::Span(std::vector<Eigen::Vector3d>{u, normal.cross(u)}));
    PlaneTwists& plane = at_first ? code.first_plane : code.last_plane;
    plane.rotations = span.Rotations().dim();
    plane.normal_translation = translations.Contains(normal);
    plane.holds_other_end = f > 1 && stated.Coplanar(0, last);
    // Members that meet, or (other than an end joint) are related in
    // direction to, a joint outside the class (PlaneTwists::tied_outside).
    for (int j = 0; j < f; ++j) {
      if (j != end && !stated.Coplanar(end, j)) continue;
      for (int k = 0; k < f; ++k) {
        const bool outside = k != end && !stated.Coplanar(end, k);
        if (!outside) continue;
        if (closure.CommonPoint(j, k) ||
            (j != 0 && j != last && (closure.Parallel(j, k) || closure.Perpendicular(j, k)))) {
          plane.tied_outside = true;
        }
      }
    }
    plane.in_plane.dim = in_plane.dim();
    if (in_plane.dim() == 1) {
      const auto in_plane_code = CodeOf(in_plane, first, last_axis, shape);
      if (!in_plane_code) {
        code.reason = UncodedReason::kAmbiguous;
        return code;
      }
      plane.in_plane = *in_plane_code;
    }
  }

  // The rotations about the end joints' common points.
  for (const bool at_first : {true, false}) {
    if (!(at_first ? ends.first_in_point : ends.last_in_point)) continue;
    const std::optional<Eigen::Vector3d> point =
        CommonPointOf(closure, geometry->axes, at_first ? 0 : last);
    if (!point) continue;
    const auto rotations_about =
        CodeOf(RotationsAbout(poc.space, *point), first, last_axis, shape);
    if (!rotations_about) {
      code.reason = UncodedReason::kAmbiguous;
      return code;
    }
    (at_first ? code.first_point_rotations : code.last_point_rotations) = *rotations_about;
    (at_first ? code.centre_at_first_point : code.centre_at_last_point) =
        code.centre != Centre::kNone && IsCentre(poc.space, *point);
  }
  return code;
}

LegPocKey PackLegPocCode(const LegPocCode& code) {
  LegPocKey key{};
  int word = 0;
  int shift = 0;
  auto put = [&](std::uint64_t value, int width) {
    if (shift + width > 64) {
      ++word;
      shift = 0;
    }
    POCSYNTH_CHECK(word < 2);
    key[word] |= value << shift;
    shift += width;
  };
  auto put_subspace = [&](const SubspaceCode& s) {
    put(static_cast<std::uint64_t>(s.dim), 2);
    // Five bearings of three values in base 3: 243 < 2^8.
    static_assert(kReferenceCount == 5);
    std::uint64_t bearings = 0;
    for (Bearing bearing : s.direction.to) bearings = 3 * bearings + static_cast<int>(bearing);
    put(bearings, 8);
  };
  put(static_cast<std::uint64_t>(code.reason), 2);
  put(static_cast<std::uint64_t>(code.joints), 3);
  const EndCode& e = code.ends;
  put(e.first == JointType::kRevolute, 1);
  put(e.last == JointType::kRevolute, 1);
  for (bool flag : {e.one_joint, e.parallel, e.coaxial, e.perpendicular, e.common_point,
                    e.coplanar, e.first_in_plane, e.last_in_plane, e.first_in_point,
                    e.last_in_point, e.middle_fixed, e.has_plane}) {
    put(flag, 1);
  }
  put_subspace(code.translations);
  put_subspace(code.rotations);
  put(static_cast<std::uint64_t>(code.centre), 2);
  put_subspace(code.first_point_rotations);
  put_subspace(code.last_point_rotations);
  put(code.centre_at_first_point, 1);
  put(code.centre_at_last_point, 1);
  for (const PlaneTwists* plane : {&code.first_plane, &code.last_plane}) {
    put(static_cast<std::uint64_t>(plane->rotations), 2);
    put(plane->normal_translation, 1);
    put(plane->holds_other_end, 1);
    put(plane->tied_outside, 1);
    put_subspace(plane->in_plane);
  }
  return key;
}

}  // namespace pocsynth::engine
