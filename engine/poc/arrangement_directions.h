// Output directions named by the base or the platform: the plane that a
// coplanar arrangement puts the first (last) joints of the legs in.
#pragma once

#include <string>

#include "engine/model/mechanism.h"
#include "engine/numeric/subspace.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// When the first (last) joints of every leg lie in one plane (a coplanar
/// base or platform, k >= 2): a line `space` along that plane's normal is
/// "⊥base plane" ("⊥platform plane"), a plane `space` parallel to it is
/// "base plane" ("platform plane"). Base first; empty when neither names
/// `space`. `realisation` is the one the directions were computed on.
std::string NameByArrangement(const Subspace3& space, const Mechanism& mechanism,
                              const Realisation& realisation);

}  // namespace pocsynth::engine
