// The rank decision (engine/numeric/rank.h).
#include "engine/numeric/rank.h"

#include <algorithm>

namespace pocsynth::engine {

RankDecision DecideRank(const Eigen::Ref<const Eigen::VectorXd>& singular_values, double scale,
                        double tolerance, double min_gap) {
  RankDecision decision;
  const Eigen::Index n = singular_values.size();
  if (n == 0) return decision;
  const double reference = std::max(singular_values(0), scale);
  const double threshold = tolerance * reference;
  while (decision.rank < n && singular_values(decision.rank) > threshold) ++decision.rank;
  const double kept = decision.rank > 0 ? singular_values(decision.rank - 1) : reference;
  const double dropped = decision.rank < n ? singular_values(decision.rank)
                                           : std::numeric_limits<double>::epsilon() * reference;
  decision.gap = dropped > 0.0 ? kept / dropped : std::numeric_limits<double>::infinity();
  decision.clear = decision.gap > min_gap;
  return decision;
}

}  // namespace pocsynth::engine
