// Names and small helpers of the topology model.
#include "engine/model/topology.h"

#include <fmt/format.h>

namespace pocsynth::engine {

char JointLetter(JointType type) {
  return type == JointType::kRevolute ? 'R' : 'P';
}

int JointCode(JointType type) {
  return type == JointType::kRevolute ? kRevoluteCode : kPrismaticCode;
}

const char* PresetName(ArrangementPreset preset) {
  switch (preset) {
    case ArrangementPreset::kGeneral: return "general";
    case ArrangementPreset::kParallel: return "parallel";
    case ArrangementPreset::kCoplanar: return "coplanar";
    case ArrangementPreset::kConcurrent: return "concurrent";
    case ArrangementPreset::kOrthogonal: return "orthogonal";
    case ArrangementPreset::kMatrix: return "matrix";
  }
  return "?";
}

std::optional<ArrangementPreset> PresetFromName(const std::string& name) {
  for (auto preset : {ArrangementPreset::kGeneral, ArrangementPreset::kParallel,
                      ArrangementPreset::kCoplanar, ArrangementPreset::kConcurrent,
                      ArrangementPreset::kOrthogonal}) {
    if (name == PresetName(preset)) return preset;
  }
  return std::nullopt;
}

std::string JointRef::ToString() const {
  return fmt::format("L{}.J{}", leg + 1, joint + 1);
}

std::string MotionLabel(int t, int r) {
  if (t == 0 && r == 0) return "0";
  std::string label;
  if (t > 0) label += fmt::format("{}T", t);
  if (r > 0) label += fmt::format("{}R", r);
  return label;
}

}  // namespace pocsynth::engine
