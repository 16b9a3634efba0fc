// The 9-step POC mobility procedure of the seed paper.
#include "engine/poc/mobility.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "engine/numeric/twist_space.h"
#include "engine/poc/direction_names.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

const char* PocStatusName(PocStatus status) {
  switch (status) {
    case PocStatus::kDecided: return "decided";
    case PocStatus::kDegenerateLeg: return "degenerate-leg";
    case PocStatus::kUndecidedGeometry: return "undecided-geometry";
  }
  return "?";
}

PocResult AnalyzePoc(const Mechanism& mechanism, std::uint64_t seed, bool name_directions,
                     bool finite_mobility) {
  // The rules decide parallelism, containment and the derived translations
  // on one generic realisation of the relations (what holds there holds for
  // every geometry of the topology, by the closure's definition).
  return AnalyzePoc(mechanism, RealiseGeometry(mechanism, seed), name_directions,
                    finite_mobility);
}

PocResult AnalyzePoc(const Mechanism& mechanism, const Realisation& geometry,
                     bool name_directions, bool finite_mobility) {
  PocResult result;
  const Closure& closure = mechanism.closure();
  if (!geometry.generic) result.status = PocStatus::kUndecidedGeometry;
  std::vector<Eigen::Vector3d> directions;
  for (const Axis& axis : geometry.axes) directions.push_back(axis.direction);

  // Step 1: the topological structure (legs, joint counts) is `mechanism`.
  const int k = mechanism.leg_count();
  // Step 2: POC matrix of every leg.
  int sum_f = 0;
  for (int l = 0; l < k; ++l) {
    result.legs.push_back(ComputeLegPoc(closure, mechanism.Global(l, 0),
                                        mechanism.joint_count(l), geometry.axes));
    if (result.legs.back().degenerate && result.status == PocStatus::kDecided) {
      result.status = PocStatus::kDegenerateLeg;
    }
    // Step 3: the sum of all joints.
    sum_f += mechanism.joint_count(l);
  }

  // Steps 4-7: loop j joins the sub-PM of the first j legs with leg j+1;
  // xi_Lj = dim(M_pa(1..j) ∪ M_b(j+1)) (eq. 6, Tables 5-6) and the sub-PM
  // becomes M_pa(1..j+1) = M_pa(1..j) ∩ M_b(j+1) (eq. 4, Tables 3-4). Both
  // act on the POC sets with their derived translations (design.md section
  // 3), so a rotation about an axis away from O' counts the translation it
  // drags along.
  TwistSpace platform = result.legs[0].space;
  for (int l = 1; l < k; ++l) {
    const TwistSpace& next = result.legs[l].space;
    const TwistSpace loop_union = TwistSpace::Sum(platform, next);
    result.loops.push_back({loop_union.xi_t(), loop_union.xi_r()});
    platform = TwistSpace::Intersect(platform, next);
  }

  // Step 8: F = sum f - sum xi_L (eq. 5).
  int sum_xi = 0;
  for (const auto& loop : result.loops) {
    sum_xi += loop.xi();
    result.overconstraints += 6 - loop.xi();
  }
  result.dof = std::max(0, sum_f - sum_xi);

  // Step 9: the POC of the moving platform, M_pa = ∩ M_Lj: its independent
  // translations and the directions of its rotation axes.
  const Subspace3 translations = platform.Translations();
  const Subspace3 rotations = platform.Rotations();
  result.t = translations.dim();
  result.r = rotations.dim();
  if (result.dof == 0) result.t = result.r = 0;
  // The finite motion, from the rules' first-order result on the same
  // realisation (design.md section 7).
  if (finite_mobility) {
    result.mobility = FiniteMobilityOfPoc(mechanism, geometry, result.dof, result.t, result.r,
                                          result.overconstraints, platform.basis());
  } else {
    result.mobility.dof = result.mobility.instantaneous_dof = result.dof;
    result.mobility.t = result.mobility.instantaneous_t = result.t;
    result.mobility.r = result.mobility.instantaneous_r = result.r;
  }
  const bool first_order = FiniteIsFirstOrder(result.mobility);
  result.dof = result.mobility.dof;
  result.t = result.mobility.t;
  result.r = result.mobility.r;
  result.label = MotionLabel(result.t, result.r);
  if (name_directions && first_order && result.t + result.r > 0) {
    result.translations = NameDirections(translations, mechanism, directions, geometry);
    result.rotations = NameDirections(rotations, mechanism, directions, geometry);
  }
  return result;
}

}  // namespace pocsynth::engine
