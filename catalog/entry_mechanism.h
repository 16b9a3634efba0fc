// A catalogue row as a mechanism spec again: its legs' closed matrices and
// its presets, for the analysis of a stored row and the checks a query runs
// on the stored data (degenerate geometry, type).
#pragma once

#include "catalog/catalogue_rows.h"
#include "engine/topology.h"

namespace pocsynth::catalog {

/// The spec of `entry`: each leg from its closed matrix (labelled "leg 1",
/// ...), base and platform presets, named "catalogue row <id>". Throws
/// Error when a stored matrix is not one (a damaged catalogue).
engine::MechanismSpec SpecOfEntry(const CatalogueEntry& entry);

}  // namespace pocsynth::catalog
