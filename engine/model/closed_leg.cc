// A leg closed once (engine/model/closed_leg.h).
#include "engine/model/closed_leg.h"

#include <utility>

namespace pocsynth::engine {

ClosedLeg CloseLegOnce(const TopologyMatrix& matrix, const std::string& label, int t, int r) {
  LegSpec spec = LegFromMatrix(matrix, label);
  // Closed with each cell's position, so that a message names it; kept with
  // the label only.
  Closure clauses = LegClauseClosure(spec);
  for (auto& clause : spec.clauses) clause.where = label;
  return ClosedLeg{matrix, std::move(spec), std::move(clauses), t, r};
}

}  // namespace pocsynth::engine
