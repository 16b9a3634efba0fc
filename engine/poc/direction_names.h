// Output directions named by joint references, as the POC output and the
// actuation verdict print them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/numeric/subspace.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Output directions, named by joint references: a direction along/about a
/// joint axis is "L4.J3"; a plane normal to a joint axis is "⊥L1.J1".
struct OutputDirections {
  std::vector<std::string> refs;
};

/// Names `space` (a line or a plane; nothing for 0 or 3 dimensions) by the
/// joint axes `directions` (indexed like the closure) of `geometry`: the
/// first leg whose own axes span it, else the joint normal to a plane, else
/// the base or platform plane, else "generic" (README glossary).
OutputDirections NameDirections(const Subspace3& space, const Mechanism& mechanism,
                                const std::vector<Eigen::Vector3d>& directions,
                                const Realisation& geometry);

}  // namespace pocsynth::engine
