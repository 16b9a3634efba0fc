// The caption of a drawing: name, notation, DOF and POC, notes.
#pragma once

#include <string>

#include "draw/mechanism_drawing.h"
#include "engine/model/mechanism.h"
#include "engine/poc/mobility.h"

namespace pocsynth::cli {

/// The notation as `query` prints it ("3-R||R||R||P, base coplanar").
std::string NotationOf(const engine::Mechanism& mechanism);

/// Title (the name, else the notation), the notation, "DOF 3   POC 1T2R: t ||
/// L4.J3; r || L4.J1, L4.J2", the realisation's seed, then `note`; the legs'
/// chains for the legend.
draw::Caption CaptionOf(const engine::Mechanism& mechanism, const engine::PocResult& poc,
                        std::uint64_t seed, const std::string& note);

}  // namespace pocsynth::cli
