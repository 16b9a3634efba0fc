// The SVG picture of a mechanism's realisation in a fixed oblique view:
// revolute axes as short cylinders on their (dashed) lines, prismatic joints
// as a slot along their direction with a slider block, links as lines,
// legs in distinct colours, base and platform as translucent polygons,
// joint labels (L1.J1) and a caption below the picture.
#pragma once

#include <string>
#include <vector>

#include "draw/mechanism_geometry.h"

namespace pocsynth::draw {

/// Text under the picture; nothing of the picture is drawn in its band.
struct Caption {
  std::string title;               ///< bold first line (the name, or the notation)
  std::vector<std::string> lines;  ///< e.g. notation, "DOF 3, POC 1T2R: ...", notes
  std::vector<std::string> legs;   ///< per leg, beside its colour: "U-P-S"
};

struct DrawingOptions {
  int width = 900;
  int picture_height = 600;  ///< the caption band comes below
  double seconds_per_frame = 0.1;
};

struct Drawing {
  std::string svg;
  bool animated = false;  ///< the document holds <animate> elements
};

/// Draws `frames` (one geometry per pose; one frame gives a still picture,
/// several a looping SMIL animation through them). Every frame has the same
/// legs and joints. The view is fixed: azimuth 35 degrees, elevation 22
/// degrees, z of the base frame up; the scale fits every frame.
Drawing DrawMechanism(const std::vector<draw::MechanismGeometry>& frames, const Caption& caption,
                      const DrawingOptions& options = {});

/// The colour of leg `leg` (0-based, up to 6 legs; Okabe-Ito palette, told
/// apart by colour-blind readers).
const char* LegColour(int leg);

}  // namespace pocsynth::draw
