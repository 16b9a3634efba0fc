// The mechanisms the micro-benchmarks share, so that the POC engine and the
// numeric check are timed on the same one.
#pragma once

#include <string>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::bench {

/// 3 x U-P-S, general base and platform: three legs of six joints.
inline engine::Mechanism ThreeUps() {
  engine::MechanismSpec spec;
  for (int i = 0; i < 3; ++i) {
    spec.legs.push_back(engine::ParseLegText("U-P-S", "leg " + std::to_string(i + 1)));
  }
  return engine::Mechanism(spec);
}

/// Tsai's 3-UPU (R_|_R-P-R_|_R; 1||5; 2||4, coplanar base and platform): five-
/// joint legs of five degrees of freedom each, so the loops really cut
/// (3T), unlike six-DOF legs whose POC sets are the whole space.
inline engine::Mechanism TsaiThreeUpu() {
  engine::MechanismSpec spec;
  for (int i = 0; i < 3; ++i) {
    spec.legs.push_back(
        engine::ParseLegText("R_|_R-P-R_|_R; 1||5; 2||4", "leg " + std::to_string(i + 1)));
  }
  spec.base.preset = engine::ArrangementPreset::kCoplanar;
  spec.platform.preset = engine::ArrangementPreset::kCoplanar;
  return engine::Mechanism(spec);
}

}  // namespace pocsynth::bench
