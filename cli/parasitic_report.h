// The parasitic motion as analyze prints it (text line and JSON key).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/analysis/parasitic_motion.h"
#include "engine/model/mechanism.h"
#include "engine/poc/mobility.h"

namespace pocsynth::cli {

struct ParasiticReport {
  engine::ParasiticMotion motion;
  /// The frame the coordinates are in: the presentation realisation's (base
  /// in z = 0, z up), else the generic one's, for `fallback`'s reason.
  bool presentation = false;
  std::string fallback;
};

/// Spelled out where the platform moves and the motion is not pure, on the
/// realisation that `draw` shows; nullopt elsewhere (nothing is parasitic).
std::optional<ParasiticReport> ParasiticOf(const engine::Mechanism& mechanism,
                                           const engine::PocResult& poc);

/// "Parasitic motion: x and y follow rx and ry (driven: z, rx and ry; ...)".
std::string ParasiticText(const ParasiticReport& report);
/// {"decided", "frame", "centre", "driving", "following": [{"coordinate",
/// "on"}], "fixed", "why"}.
nlohmann::json ParasiticJson(const ParasiticReport& report);

}  // namespace pocsynth::cli
