// Leg POC: sub-chain recognition, supplemented matrices, OR, rule ④.
#include "engine/poc/leg_poc.h"

#include <numeric>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "engine/check.h"

namespace pocsynth::engine {

namespace {

// Largest planar sub-chain (G2/G3) starting at `first`: the revolute joints
// are parallel, every prismatic joint is perpendicular to them.
int PlanarLength(const Closure& c, int offset, int f, int first) {
  int best = 0;
  int axis = -1;  // first revolute joint of the run
  for (int length = 1; length <= 3 && first + length <= f; ++length) {
    const int j = offset + first + length - 1;
    if (c.type(j) == JointType::kRevolute) {
      if (axis < 0) {
        axis = j;
        // Every prismatic joint already in the run must be normal to it.
        for (int k = offset + first; k < j; ++k) {
          if (!c.Perpendicular(k, axis)) return best;
        }
      } else if (!c.Parallel(j, axis)) {
        return best;
      }
    } else if (axis >= 0 && !c.Perpendicular(j, axis)) {
      return best;
    }
    if (axis < 0) {
      // Prismatic joints before the first R must be normal to each other's
      // eventual R; checked when it arrives. Two P's alone are not planar.
      continue;
    }
    if (length >= 2) best = length;
  }
  return best;
}

// Largest spherical sub-chain (S2/S3) starting at `first`: consecutive
// revolute joints, no two parallel (Table 2 rows 11-15).
int SphericalLength(const Closure& c, int offset, int f, int first) {
  int length = 0;
  for (int k = first; k < f && length < 3; ++k) {
    const int j = offset + k;
    if (c.type(j) != JointType::kRevolute) break;
    bool parallel = false;
    for (int m = offset + first; m < j; ++m) parallel |= c.Parallel(m, j);
    if (parallel) break;
    ++length;
  }
  return length >= 2 ? length : 0;
}

// The paper writes a row of dimension 3 as "3" in column 1 when it comes from
// more than one sub-chain (Table 1 (b)-(d)); a single S3 keeps its columns
// (Table 2 rows 13-15).
void CollapseFullRow(std::vector<int>& row, int contributors) {
  const int sum = std::accumulate(row.begin(), row.end(), 0);
  if (sum == 3 && contributors > 1) {
    std::fill(row.begin(), row.end(), 0);
    row[0] = 3;
  }
}

}  // namespace

const char* SubChainName(SubChainKind kind) {
  switch (kind) {
    case SubChainKind::kG2: return "G2";
    case SubChainKind::kG3: return "G3";
    case SubChainKind::kS2: return "S2";
    case SubChainKind::kS3: return "S3";
    case SubChainKind::kJoint: return "J";
  }
  return "?";
}

int PocMatrix::XiT() const { return std::accumulate(t.begin(), t.end(), 0); }
int PocMatrix::XiR() const { return std::accumulate(r.begin(), r.end(), 0); }

std::vector<SubChain> RecogniseSubChains(const Closure& closure, int offset, int f) {
  std::vector<SubChain> chains;
  int i = 0;
  while (i < f) {
    if (const int g = PlanarLength(closure, offset, f, i); g >= 2) {
      chains.push_back({g == 2 ? SubChainKind::kG2 : SubChainKind::kG3, i, g});
      i += g;
    } else if (const int s = SphericalLength(closure, offset, f, i); s >= 2) {
      chains.push_back({s == 2 ? SubChainKind::kS2 : SubChainKind::kS3, i, s});
      i += s;
    } else {
      chains.push_back({SubChainKind::kJoint, i, 1});
      ++i;
    }
  }
  return chains;
}

namespace {

// Steps ②-③: the supplemented matrices of the sub-chains, OR-ed (eq. 13)
// into poc.initial. Returns the number of translation contributors.
int InitialMatrix(const Closure& closure, int offset, int f, LegPoc& poc) {
  poc.initial.t.assign(f, 0);
  poc.initial.r.assign(f, 0);
  int t_contributors = 0;
  for (const auto& chain : poc.subchains) {
    if (chain.kind == SubChainKind::kG2 || chain.kind == SubChainKind::kG3) {
      int column = chain.first;
      while (closure.type(offset + column) != JointType::kRevolute) ++column;
      poc.initial.t[column] = chain.length - 1;
      poc.initial.r[column] = 1;
      ++t_contributors;
      continue;
    }
    for (int k = chain.first; k < chain.first + chain.length; ++k) {
      if (closure.type(offset + k) == JointType::kRevolute) {
        poc.initial.r[k] = 1;
      } else {
        poc.initial.t[k] = 1;
        ++t_contributors;
      }
    }
  }
  return t_contributors;
}

// Step ④ on the matrix: a rotation column whose axis direction is already
// spanned turns into a translation column (rule ④a generalised); then the
// full rows collapse.
void ReducedMatrix(int offset, int f, const std::vector<Axis>& axes, int t_contributors,
                   LegPoc& poc) {
  poc.matrix = poc.initial;
  std::vector<Eigen::Vector3d> spanned;
  for (int k = 0; k < f; ++k) {
    if (poc.matrix.r[k] == 0) continue;
    spanned.push_back(axes[offset + k].direction);
    if (Subspace3::Span(spanned).dim() < static_cast<int>(spanned.size())) {
      spanned.pop_back();
      poc.matrix.r[k] -= 1;
      poc.matrix.t[k] += 1;
      ++t_contributors;
    }
  }
  int r_contributors = 0;
  for (const auto& chain : poc.subchains) {
    bool rotates = false;
    for (int k = chain.first; k < chain.first + chain.length; ++k) rotates |= poc.matrix.r[k] > 0;
    r_contributors += rotates;
  }
  CollapseFullRow(poc.matrix.t, t_contributors);
  CollapseFullRow(poc.matrix.r, r_contributors);
}

// The POC set with directions, joint by joint in base-to-platform order:
// every revolute joint either adds a rotation direction or, by rule ④, the
// translation left when its rotation is written through the earlier ones;
// every prismatic joint adds its translation.
void PocSet(const Closure& closure, int offset, int f, const std::vector<Axis>& axes,
            LegPoc& poc) {
  std::vector<int> independent;  // joints that add a rotation
  // At most three independent rotation directions: fixed capacity.
  using Directions = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;
  Directions rotation_directions(3, 0);
  std::vector<Eigen::Vector3d> translations;
  for (int k = 0; k < f; ++k) {
    const Axis& axis = axes[offset + k];
    if (closure.type(offset + k) == JointType::kPrismatic) {
      translations.push_back(axis.direction);
      continue;
    }
    if (rotation_directions.cols() < 3) {
      Directions with(3, rotation_directions.cols() + 1);
      with << rotation_directions, axis.direction;
      if (Subspace3::SpanOfColumns(with).dim() > rotation_directions.cols()) {
        rotation_directions = with;
        independent.push_back(k);
        continue;
      }
    }
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> a =
        Eigen::ColPivHouseholderQR<Directions>(rotation_directions).solve(axis.direction);
    Eigen::Vector3d moment = axis.point.cross(axis.direction);
    for (std::size_t i = 0; i < independent.size(); ++i) {
      const Axis& earlier = axes[offset + independent[i]];
      moment -= a(static_cast<Eigen::Index>(i)) * earlier.point.cross(earlier.direction);
    }
    translations.push_back(moment);
  }
  poc.rotations = Subspace3::SpanOfColumns(rotation_directions);
  poc.translations = Subspace3::Span(translations);
  Matrix6X elements(6, poc.translations.dim() + static_cast<int>(independent.size()));
  int column = 0;
  for (int i = 0; i < poc.translations.dim(); ++i) {
    elements.col(column++) << Eigen::Vector3d::Zero(), poc.translations.basis().col(i);
  }
  for (int k : independent) {
    const Axis& axis = axes[offset + k];
    elements.col(column++) << axis.direction, axis.point.cross(axis.direction);
  }
  poc.space = TwistSpace::Span(elements);
  POCSYNTH_CHECK(poc.xi_r() == static_cast<int>(independent.size()));
}

}  // namespace

LegPoc ComputeLegPoc(const Closure& closure, int offset, int f, const std::vector<Axis>& axes) {
  LegPoc poc;
  poc.subchains = RecogniseSubChains(closure, offset, f);
  const int t_contributors = InitialMatrix(closure, offset, f, poc);
  ReducedMatrix(offset, f, axes, t_contributors, poc);
  PocSet(closure, offset, f, axes, poc);
  poc.degenerate = poc.space.dim() < f;
  return poc;
}

}  // namespace pocsynth::engine
