// Naming by joint axes first, then by the arrangements' planes.
#include "engine/poc/direction_names.h"

#include "engine/poc/arrangement_directions.h"

namespace pocsynth::engine {

OutputDirections NameDirections(const Subspace3& space, const Mechanism& mechanism,
                                const std::vector<Eigen::Vector3d>& directions,
                                const Realisation& geometry) {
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
  // Then the base or platform plane; "generic" (README glossary) only when
  // no joint axis and neither plane names it.
  const std::string by_arrangement = NameByArrangement(space, mechanism, geometry);
  out.refs.push_back(by_arrangement.empty() ? "generic" : by_arrangement);
  return out;
}

}  // namespace pocsynth::engine
