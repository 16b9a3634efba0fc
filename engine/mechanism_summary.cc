// The summary's derived figures: overconstraints and the listing decision.
#include "engine/mechanism_summary.h"

#include <numeric>

namespace pocsynth::engine {

const char* UnlistedReasonName(UnlistedReason reason) {
  switch (reason) {
    case UnlistedReason::kListed: return "listed";
    case UnlistedReason::kRigid: return "rigid";
    case UnlistedReason::kUndecided: return "undecided";
    case UnlistedReason::kNotRegular: return "not-regular";
    case UnlistedReason::kDegenerate: return "degenerate";
  }
  return "?";
}

int MechanismSummary::overconstraints() const {
  const int loops = static_cast<int>(loop_xi.size());
  return 6 * loops - std::accumulate(loop_xi.begin(), loop_xi.end(), 0);
}

UnlistedReason MechanismSummary::Listing() const {
  // The default query's order of checks (schema/catalogue.sql's view writes
  // the same CASE): a designer is shown mobile, decided, regular mechanisms
  // that one would build.
  if (dof == 0) return UnlistedReason::kRigid;
  if (!mobility.decided) return UnlistedReason::kUndecided;
  if (mobility.mobility_class != MobilityClass::kRegular) return UnlistedReason::kNotRegular;
  if (degeneracy && degeneracy->any()) return UnlistedReason::kDegenerate;
  return UnlistedReason::kListed;
}

}  // namespace pocsynth::engine
