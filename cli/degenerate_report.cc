// Formatting of engine::DegenerateGeometry; no analysis happens here.
#include "cli/degenerate_report.h"

#include <fmt/format.h>

namespace pocsynth::cli {

nlohmann::json DegenerateJson(const engine::DegenerateGeometry& degenerate) {
  nlohmann::json out = nlohmann::json::array();
  for (const engine::Degeneracy& found : degenerate.found) {
    nlohmann::json joints = nlohmann::json::array();
    for (const engine::JointRef& ref : found.joints) joints.push_back(ref.ToString());
    out.push_back({{"kind", engine::DegeneracyKindName(found.kind)},
                   {"joints", joints},
                   {"text", found.text}});
  }
  return out;
}

std::string DegenerateText(const engine::DegenerateGeometry& degenerate) {
  std::string text;
  if (!degenerate.any()) {
    text = "Degenerate geometry: none";
  } else {
    text = "Degenerate geometry:";
    for (const engine::Degeneracy& found : degenerate.found) text += "\n  " + found.text;
  }
  if (!degenerate.idle_checked) {
    text += fmt::format("\n  (idle joints not checked: {})", degenerate.idle_detail);
  }
  return text + "\n";
}

}  // namespace pocsynth::cli
