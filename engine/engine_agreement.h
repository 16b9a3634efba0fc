// Whether the POC engine and the numeric screw check agree on a mechanism.
#pragma once

#include "engine/mobility.h"
#include "engine/screw_check.h"

namespace pocsynth::engine {

/// A route's finite result is that of the declared relations: its sampled
/// motion kept them, or the configuration is regular (the finite result is
/// then the first-order one whatever the motion does to the relations; the
/// catalogue flags the lost relation as not full-cycle).
inline bool KeepsRelations(const FiniteMobility& mobility) {
  return mobility.keeps_relations ||
         mobility.mobility_class == MobilityClass::kRegular;
}

/// Both routes decided a finite result of the declared topology: the numeric
/// rank decisions were clear (a failed walk leaves them standing), a generic
/// geometry exists, both finite analyses decided, and where a configuration
/// is not regular, its sampled motion kept the declared relations (a motion
/// that breaks them leaves the topology the relations describe, and the two
/// routes may sample different such motions).
inline bool EnginesComparable(const PocResult& poc,
                              const NumericResult& numeric) {
  return numeric.status != NumericStatus::kAmbiguousRank &&
         numeric.status != NumericStatus::kNoGeometry &&
         numeric.finite.decided &&
         poc.status != PocStatus::kUndecidedGeometry && poc.mobility.decided &&
         (KeepsRelations(poc.mobility) && KeepsRelations(numeric.finite));
}

/// Comparable, and the finite DOF, t and r equal in both (the contract's
/// `agrees`: finite compared with finite).
inline bool EnginesAgree(const PocResult& poc, const NumericResult& numeric) {
  return EnginesComparable(poc, numeric) && poc.dof == numeric.dof &&
         poc.t == numeric.t && poc.r == numeric.r;
}

}  // namespace pocsynth::engine
