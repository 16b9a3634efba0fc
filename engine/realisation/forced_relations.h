// The mechanism-level closure: relations that the legs and the arrangements
// force together although the closure's rules, which relate pairs and
// classes, do not derive them (e.g. three planes of a coplanar class each
// through both a base and a platform common point make the two points one,
// and a leg's R1 || R3 then coaxial). A generic realisation shows such a
// relation in every sample; it is added to the closure and the mechanism
// realised again, so that the analysis meets no unstated relation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// At most this many forced relations are added to one mechanism (each
/// realisation that still shows one costs kAttempts samples).
inline constexpr int kMaxForcedRelations = 6;

/// While `geometry` (a realisation of `mechanism` with `seed`) is not
/// generic, adds the relation it shows to `mechanism` (Mechanism::
/// TryAddForced) and realises again with the same seed. Returns the texts of
/// the relations added ("L1.J1 and L1.J3 are coaxial"), in order; stops where
/// a relation contradicts the closure or no geometry realises it (the last
/// generic-or-not geometry stays), or after kMaxForcedRelations.
std::vector<std::string> AddForcedRelations(Mechanism& mechanism, Realisation& geometry,
                                            std::uint64_t seed);

}  // namespace pocsynth::engine
