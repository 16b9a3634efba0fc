// Readable notation of a catalogued mechanism, the same text as the
// mechanisms_readable view: "3-R||R||R||P, base coplanar".
#pragma once

#include <span>
#include <string>

#include "catalog/catalogue_rows.h"
#include "engine/model/topology.h"

namespace pocsynth::catalog {

/// k copies of one leg: "<k>-<chain>" ("<chain>" when k = 1). Mixed legs:
/// runs of the same leg (same id) as "<chain> x<n>" joined by " + ",
/// "U-P-S x3 + R_|_R_|_P". Then ", base <preset>" and ", platform <preset>"
/// for an arrangement that is not general.
std::string MechanismNotation(std::span<const LegRow> legs,
                              engine::ArrangementPreset base,
                              engine::ArrangementPreset platform);

/// The notation as `pocsynth query` prints it: MechanismNotation with each
/// chain written with U, S, C where they apply (engine::CompactChain), e.g.
/// "3-R||R||C, base coplanar". `analyze --mechanism` reads either form to
/// the same mechanism.
std::string DisplayNotation(std::span<const LegRow> legs, engine::ArrangementPreset base,
                            engine::ArrangementPreset platform);

}  // namespace pocsynth::catalog
