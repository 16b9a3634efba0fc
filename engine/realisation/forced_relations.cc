// Forced relations, found by realising: see forced_relations.h.
#include "engine/realisation/forced_relations.h"

#include <optional>
#include <utility>

namespace pocsynth::engine {

std::vector<std::string> AddForcedRelations(Mechanism& mechanism, Realisation& geometry,
                                            std::uint64_t seed) {
  std::vector<std::string> added;
  while (!geometry.generic && static_cast<int>(added.size()) < kMaxForcedRelations) {
    const std::optional<UnimpliedRelation> found = FindUnimplied(mechanism.closure(), geometry);
    if (!found) break;
    Mechanism forced = mechanism;
    if (!forced.TryAddForced(found->a, found->b, found->relation)) break;
    if (found->c >= 0 && !forced.TryAddForced(found->a, found->c, Relation::kCommonPoint)) break;
    std::optional<Realisation> again = TryRealiseGeometry(forced, seed);
    if (!again) break;
    mechanism = std::move(forced);
    geometry = std::move(*again);
    added.push_back(found->text);
  }
  return added;
}

}  // namespace pocsynth::engine
