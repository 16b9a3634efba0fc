// A leg closed once: its closed matrix, the leg read back from it, its
// clause closure and its own POC, which every stage after the leg's check
// reads instead of reading or closing the leg again (an enumeration's leg
// table, a catalogue scan's legs).
#pragma once

#include <string>

#include "engine/model/closure.h"
#include "engine/model/leg_closure.h"
#include "engine/model/topology.h"

namespace pocsynth::engine {

struct ClosedLeg {
  /// The closed ordered topology matrix: the leg's identity.
  TopologyMatrix matrix;
  /// The leg read back from `matrix`; every clause's position is the leg's
  /// label (a table of 200 000 6-joint legs keeps no per-cell text).
  LegSpec spec;
  /// LegClauseClosure(spec): what a mechanism's closure starts from
  /// (Closure::DisjointUnion), not finalized. The finalized closure is not
  /// kept: no stage after the check reads it, and it would double the
  /// table's largest part.
  Closure clauses;
  /// The leg's own POC (AnalyzePoc of the leg alone), as its check found it.
  int t = 0;
  int r = 0;

  int joints() const { return clauses.size(); }
  bool first_revolute() const { return spec.joints.front() == JointType::kRevolute; }
  bool last_revolute() const { return spec.joints.back() == JointType::kRevolute; }
};

/// The one way to a ClosedLeg: reads `matrix` (LegFromMatrix validates it)
/// and closes its clauses once. `t` and `r` are the leg's own POC as the
/// leg's check computed it. Throws InvalidMechanism, naming `label`.
ClosedLeg CloseLegOnce(const TopologyMatrix& matrix, const std::string& label, int t, int r);

}  // namespace pocsynth::engine
