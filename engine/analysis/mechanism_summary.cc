// The summary's derived figures: overconstraints and the listing decision.
#include "engine/analysis/mechanism_summary.h"

#include <numeric>

namespace pocsynth::engine {

const char* HiddenReasonName(HiddenReason reason) {
  switch (reason) {
    case HiddenReason::kListed: return "listed";
    case HiddenReason::kRelationsNotKept: return "relations-not-kept";
    case HiddenReason::kRigid: return "rigid";
    case HiddenReason::kUndecidedGeometry: return "undecided-geometry";
    case HiddenReason::kUndecided: return "undecided";
    case HiddenReason::kNotRegular: return "not-regular";
    case HiddenReason::kDegenerate: return "degenerate";
  }
  return "?";
}

int MechanismSummary::overconstraints() const {
  const int loops = static_cast<int>(loop_xi.size());
  return 6 * loops - std::accumulate(loop_xi.begin(), loop_xi.end(), 0);
}

HiddenReason MechanismSummary::Listing() const {
  // The default query's order of checks (schema/catalogue.sql's view writes
  // the same CASE): a designer is shown mobile, decided, regular mechanisms
  // that one would build.
  if (!mobility.keeps_relations) return HiddenReason::kRelationsNotKept;
  if (dof == 0) return HiddenReason::kRigid;
  if (status == PocStatus::kUndecidedGeometry) return HiddenReason::kUndecidedGeometry;
  if (!mobility.decided) return HiddenReason::kUndecided;
  if (mobility.mobility_class != MobilityClass::kRegular) return HiddenReason::kNotRegular;
  if (degeneracy && degeneracy->any()) return HiddenReason::kDegenerate;
  return HiddenReason::kListed;
}

}  // namespace pocsynth::engine
