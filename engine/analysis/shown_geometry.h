// The realisation shown to a designer (pictures, simulator models, the names
// of parasitic motions): the textbook layout where it moves as the generic
// realisation does, else the generic one with the reason.
#pragma once

#include <string>

#include "engine/model/mechanism.h"
#include "engine/numeric/screw_check.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

enum class GeometryChoice {
  kPresentation,  ///< the textbook layout (TryRealisePresentation), checked
  kGeneric,       ///< the numeric check's random realisation
};

struct ShownGeometry {
  Realisation realisation;
  /// True when `realisation` is the textbook layout; false for the generic
  /// one (asked for, or the layout failed: `fallback` says why).
  bool presentation = false;
  std::string fallback;
};

/// The generic realisation is the numeric check's (same seed, same options);
/// the textbook layout is shown only where its reference configuration has
/// the generic one's DOF, t, r and mobility class (CheckRealisation at the
/// reference pose), so that the picture never shows another mechanism.
/// Throws InvalidMechanism when the closure admits no geometry.
ShownGeometry ChooseGeometry(const Mechanism& mechanism, GeometryChoice choice,
                             const NumericOptions& options = {});

}  // namespace pocsynth::engine
