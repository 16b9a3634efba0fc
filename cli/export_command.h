// `pocsynth export --mjcf`: a MuJoCo model of the mechanism's realisation.
#pragma once

#include <string>

#include "cli/mechanism_input.h"

namespace pocsynth::cli {

struct ExportOptions {
  MechanismInput input;
  std::string out;  ///< -o FILE.xml
  bool mjcf = false;
  std::string geometry = "presentation";  ///< --geometry, as draw's
};

/// Writes the model; prints one line. Throws InvalidMechanism / Error.
int RunExport(const ExportOptions& options);

}  // namespace pocsynth::cli
