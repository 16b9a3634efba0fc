// The 9-step POC mobility procedure of the seed paper.
#include "engine/mobility.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "engine/geometric_realisation.h"
#include "engine/twist_space.h"

namespace pocsynth::engine {

namespace {

// Names a subspace by joint axes: first the joints whose axis directions
// span it (leg order), else the joint normal to a plane.
OutputDirections NameDirections(const Subspace3& space, const Mechanism& mechanism,
                                const std::vector<Eigen::Vector3d>& directions) {
  OutputDirections out;
  if (space.dim() == 0 || space.dim() == 3) return out;
  std::vector<Eigen::Vector3d> picked;
  // The first leg whose own axes span it (the Tricept's UP leg, as the
  // paper names it: no UPS axis lies in that plane).
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    std::vector<std::string> leg_refs;
    std::vector<Eigen::Vector3d> leg_picked = picked;
    for (int j = 0; j < mechanism.joint_count(l); ++j) {
      const Eigen::Vector3d& v = directions[mechanism.Global(l, j)];
      if (!space.Contains(v)) continue;
      leg_picked.push_back(v);
      if (Subspace3::Span(leg_picked).dim() < static_cast<int>(leg_picked.size())) {
        leg_picked.pop_back();
        continue;
      }
      leg_refs.push_back(JointRef{l, j}.ToString());
      if (static_cast<int>(leg_picked.size()) == space.dim()) break;
    }
    if (static_cast<int>(leg_picked.size()) == space.dim()) {
      picked = leg_picked;
      out.refs.insert(out.refs.end(), leg_refs.begin(), leg_refs.end());
      return out;
    }
  }
  out.refs.clear();
  if (space.dim() == 2) {
    const Eigen::Vector3d normal = space.Normal();
    for (int g = 0; g < mechanism.total_joints(); ++g) {
      if (directions[g].cross(normal).norm() < 1e-6) {
        out.refs.push_back("\u22a5" + mechanism.RefOf(g).ToString());
        return out;
      }
    }
  }
  out.refs.push_back("generic");
  return out;
}

}  // namespace

const char* PocStatusName(PocStatus status) {
  switch (status) {
    case PocStatus::kDecided: return "decided";
    case PocStatus::kDegenerateLeg: return "degenerate-leg";
    case PocStatus::kUndecidedGeometry: return "undecided-geometry";
  }
  return "?";
}

PocResult AnalyzePoc(const Mechanism& mechanism, std::uint64_t seed, bool name_directions) {
  PocResult result;
  const Closure& closure = mechanism.closure();
  // The rules decide parallelism, containment and the derived translations
  // on one generic realisation of the relations (what holds there holds for
  // every geometry of the topology, by the closure's definition).
  const Realisation geometry = RealiseGeometry(mechanism, seed);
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
  result.mobility = FiniteMobilityOfPoc(mechanism, geometry, result.dof, result.t, result.r,
                                        result.overconstraints, platform.basis());
  const bool regular = result.mobility.mobility_class == MobilityClass::kRegular;
  result.dof = result.mobility.dof;
  result.t = result.mobility.t;
  result.r = result.mobility.r;
  result.label = MotionLabel(result.t, result.r);
  if (name_directions && regular && result.t + result.r > 0) {
    result.translations = NameDirections(translations, mechanism, directions);
    result.rotations = NameDirections(rotations, mechanism, directions);
  }
  return result;
}

}  // namespace pocsynth::engine
