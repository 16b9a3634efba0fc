// `pocsynth draw`: an SVG of the mechanism's realisation, still or animated
// along its finite motion (cli-contract.md "Pictures and a simulator").
#pragma once

#include <string>

#include "cli/mechanism_input.h"
#include "engine/analysis/shown_geometry.h"

namespace pocsynth::cli {

struct DrawOptions {
  MechanismInput input;
  std::string out;  ///< -o FILE.svg
  bool animate = false;
  /// --geometry: "presentation" (default) or "generic".
  std::string geometry = "presentation";
};

/// The choice --geometry names; throws InvalidMechanism on another word.
engine::GeometryChoice GeometryChoiceOf(const std::string& word, const std::string& command);

/// Writes the SVG; prints one line saying what was drawn. Throws
/// InvalidMechanism / Error (exit status 2 in main).
int RunDraw(const DrawOptions& options);

/// The SVG text of the mechanism (what RunDraw writes), and the line it
/// prints. Shared with the HTML report.
struct DrawnMechanism {
  std::string svg;
  std::string summary;
  bool animated = false;
};
DrawnMechanism DrawSpec(const engine::MechanismSpec& spec, bool animate,
                        engine::GeometryChoice geometry);

}  // namespace pocsynth::cli
