// The symbolic POC route: the end joints realised once, a model leg of the
// code on each (symbolic_leg_model.h), intersected as the POC procedure does.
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
#include "engine/numeric/subspace.h"
#include "engine/numeric/twist_space.h"
#include "engine/poc/symbolic_leg_model.h"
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
  // Under a coplanar arrangement an end joint's own plane class, as the leg
  // states it and not tied to joints outside (PlaneTwists::tied_outside),
  // is the arrangement plane, which the code's plane twists model
  // (PlaneMembers), whether or not the end joint also meets others of its
  // leg. Concurrent end lines in one plane stay undecided. An end joint that meets others of its leg but shares
  // no stated plane meets them at a generic point of its line, in the
  // plane; a middle joint through it joins the plane only when normal to
  // the plane's normal, which nothing derives unless the other end is
  // parallel and a _|_ b: the end lines are then all normal to the shared
  // b, which is the plane's normal, so that a middle joint normal to b lies
  // in the plane too (3-R*R_|_R; 1_|_3, base coplanar, platform parallel).
  const auto unseen = [&](ArrangementPreset end, ArrangementPreset other, bool in_plane,
                          bool in_point, const PlaneTwists& plane) {
    if (!planar(end, other) || !(in_plane || in_point)) return false;
    if (end != ArrangementPreset::kCoplanar) return true;
    // With the other end parallel, the plane's members take the shared
    // direction (a middle joint along it), which the plane code leaves free.
    if (other == ArrangementPreset::kParallel) return in_plane || ends.perpendicular;
    return in_plane && !(plane.rotations > 0 && !plane.tied_outside);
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
