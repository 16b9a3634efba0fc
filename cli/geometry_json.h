// The `geometry` key of `analyze --json`: the realisation the results are
// computed on, as axes and attachment points in the base frame.
#pragma once

#include <nlohmann/json.hpp>

#include "draw/mechanism_geometry.h"
#include "engine/model/mechanism.h"

namespace pocsynth::cli {

/// {"frame": "base", "seed": N, "joints": [{"joint": "L1.J1", "type": "R",
/// "point": [x,y,z], "direction": [x,y,z]}, ...], "base": [{"leg": 1,
/// "point": [...]}, ...], "platform": [...]}; `realisation` is a display
/// realisation (draw::DisplayRealisation).
nlohmann::json GeometryJson(const engine::Mechanism& mechanism,
                            const engine::Realisation& realisation);

}  // namespace pocsynth::cli
