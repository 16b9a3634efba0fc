// A catalogue row as a mechanism again: its legs' closed matrices and its
// presets, for the analysis of a stored row (a spec) and the checks a query
// runs on the stored data (degenerate geometry, type; closed legs).
#pragma once

#include <cstddef>
#include <vector>

#include "catalog/catalogue_rows.h"
#include "engine/model/closed_leg.h"
#include "engine/model/mechanism.h"
#include "engine/model/topology.h"

namespace pocsynth::catalog {

/// The spec of `entry`: each leg from its closed matrix (labelled "leg 1",
/// ...), base and platform presets, named "catalogue row <id>". Throws
/// Error when a stored matrix is not one (a damaged catalogue).
engine::MechanismSpec SpecOfEntry(const CatalogueEntry& entry);

/// Leg `l` of `entry` closed once (engine::CloseLegOnce of its stored
/// matrix, labelled "catalogue leg <id>", as a scan shares it between rows,
/// with its stored own POC), for a scan that
/// builds the mechanisms of many rows from legs closed once each. Throws
/// Error when the stored matrix is not one, InvalidMechanism when it does
/// not close.
engine::ClosedLeg ClosedLegOfEntry(const CatalogueEntry& entry, std::size_t l);

/// The mechanism of `entry` from its closed legs (ClosedLegOfEntry, in leg
/// order; referenced, so they must outlive it) and its presets: the closure
/// of engine::Mechanism(SpecOfEntry(entry)).
engine::Mechanism MechanismOfEntry(const CatalogueEntry& entry,
                                   const std::vector<const engine::ClosedLeg*>& legs);

}  // namespace pocsynth::catalog
