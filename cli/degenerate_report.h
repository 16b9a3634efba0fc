// The degenerate geometry of an analysed mechanism, as the human report's
// lines and the `degenerate` key of `analyze --json`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "engine/analysis/degenerate_geometry.h"

namespace pocsynth::cli {

/// An array with one object per finding: {"kind", "joints", "text"}; empty
/// when the geometry is free of them.
nlohmann::json DegenerateJson(const engine::DegenerateGeometry& degenerate);

/// "Degenerate geometry: none" or one line per finding.
std::string DegenerateText(const engine::DegenerateGeometry& degenerate);

}  // namespace pocsynth::cli
