// The one-line mechanism notation that `pocsynth query` prints
// ("3-R||R||R||P, base coplanar", "U-P-S x3 + U_|_P, platform concurrent"),
// read back into a mechanism spec.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/model/topology.h"

namespace pocsynth::engine {

/// Parses `LEGS[, base PRESET][, platform PRESET][, L1.J1 = L2.J1 RELATION]...`,
/// where LEGS is one of
///  - `N-CHAIN`: N (1..6) copies of one leg ("3-U-P-S");
///  - `CHAIN [xN] + CHAIN [xN] ...`: legs in order, each run of N copies
///    written once ("R_|_R-P-R*R*R x3 + R_|_R_|_P");
///  - `CHAIN`: one leg.
/// Chains are those of ParseChain (legs are labelled "leg 1", ...); presets
/// are the names of mechanism-format.md section 4. A relation between legs
/// (`L1.J1 = L2.J1 coaxial`; parallel, perpendicular, coaxial, common point,
/// coplanar) relates two legs' first joints (an entry of the base matrix) or
/// their last joints (the platform matrix); the legs' other pairs stay
/// unrelated. Throws InvalidMechanism
/// naming the 1-based character offset in `text` (or the leg and its own
/// offset for an error inside a chain).
MechanismSpec ParseMechanismNotation(std::string_view text);

/// The notation of legs given by their chains, leg 1 first: "<k>-<chain>"
/// when every chain is the same text, else runs of equal chains as
/// "<chain> x<n>" joined by " + "; then ", base <preset>" and ", platform
/// <preset>" for a preset that is not general. kMatrix needs the matrix (the
/// overload below): returns an empty string.
std::string FormatMechanismNotation(const std::vector<std::string>& chains,
                                    ArrangementPreset base, ArrangementPreset platform);

/// The same for arrangements that may be matrices: each related pair of a
/// matrix as ", L1.J1 = L2.J1 coaxial" (base: the legs' first joints;
/// platform: their last, `joint_counts` per leg), which
/// ParseMechanismNotation reads back to the same matrix (diagonal 0).
std::string FormatMechanismNotation(const std::vector<std::string>& chains,
                                    const std::vector<int>& joint_counts, const Arrangement& base,
                                    const Arrangement& platform);

}  // namespace pocsynth::engine
