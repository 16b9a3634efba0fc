// The rank decision (engine/numeric/rank.h).
#include "engine/numeric/rank.h"

#include <algorithm>

#include <Eigen/SVD>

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

namespace {

int KeptValues(const Eigen::VectorXd& singular_values) {
  const double cut =
      kRankTolerance * std::max(singular_values.size() > 0 ? singular_values[0] : 0.0, 1.0);
  int kept = 0;
  while (kept < singular_values.size() && singular_values[kept] > cut) ++kept;
  return kept;
}

}  // namespace

Eigen::MatrixXd NullSpace(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
  const int kept = KeptValues(svd.singularValues());
  return svd.matrixV().rightCols(m.cols() - kept);
}

Eigen::VectorXd MinimumNormSolution(const Eigen::MatrixXd& m, const Eigen::VectorXd& b) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const int kept = KeptValues(svd.singularValues());
  const Eigen::VectorXd coefficients =
      (svd.matrixU().leftCols(kept).transpose() * b).cwiseQuotient(svd.singularValues().head(kept));
  return svd.matrixV().leftCols(kept) * coefficients;
}

}  // namespace pocsynth::engine
