// The caption of a drawing: name, notation, DOF and POC, notes.
#pragma once

#include <string>

#include "draw/mechanism_drawing.h"
#include "engine/analysis/shown_geometry.h"
#include "engine/model/mechanism.h"
#include "engine/poc/mobility.h"

namespace pocsynth::cli {

/// The notation as `query` prints it ("3-R||R||R||P, base coplanar").
std::string NotationOf(const engine::Mechanism& mechanism);

/// Title (the name, else the notation), the notation, "DOF 3   POC 1T2R: t ||
/// L4.J3; r || L4.J1, L4.J2", which realisation is drawn (GeometryLine),
/// then `note`; the legs' chains for the legend.
draw::Caption CaptionOf(const engine::Mechanism& mechanism, const engine::PocResult& poc,
                        const engine::ShownGeometry& shown, const std::string& note);

/// The caption's line on the realisation: the presentation one, or the
/// generic one with its seed and, where the presentation failed, why.
std::string GeometryLine(const engine::ShownGeometry& shown);

}  // namespace pocsynth::cli
