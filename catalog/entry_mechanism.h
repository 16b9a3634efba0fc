// A catalogue row as a mechanism again: its legs' stored closed matrices,
// read by the engine's one matrix reader, and its presets.
#pragma once

#include "catalog/catalogue_rows.h"
#include "engine/model/topology.h"

namespace pocsynth::catalog {

/// The spec of `entry`: each leg from its closed matrix (engine::ParseLegText,
/// labelled "leg 1", ...), base and platform presets, named "catalogue row
/// <id>". Throws Error naming the stored leg when its matrix is not one (a
/// damaged catalogue).
engine::MechanismSpec SpecOfEntry(const CatalogueEntry& entry);

}  // namespace pocsynth::catalog
