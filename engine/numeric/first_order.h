// The first order of a mechanism's motion at one configuration: the closure
// kernel, its left complement and the platform twists over it, with the rank
// rules of the reference configuration and of sampled ones; and the platform
// twist tests of a pure motion. The pieces of engine/numeric/finite_mobility.cc that
// its local dimension test and its classification share.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/rank.h"
#include "engine/numeric/relation_residuals.h"

namespace pocsynth::engine::first_order {

/// Part of a bracket of platform twists outside their span above which the
/// span is not a Lie subalgebra (unit-scale twists: round-off ~1e-14, a
/// genuine bracket outside the span O(1)).
inline constexpr double kSubalgebraTolerance = 1e-8;
/// Largest change of the platform twist space between the reference and a
/// nearby configuration of the motion (principal sines) for the motion to be
/// one displacement subgroup: the same subspace gives round-off from the
/// Newton projection (~1e-12 relative), a varying one O(radius) = 1e-2.
inline constexpr double kSubgroupTolerance = 1e-6;

using BasisMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using WideMatrix =
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxMechanismJoints>;
// The closure kernel, its left complement and the platform twists over it
// at one configuration.
struct FirstOrder {
  int dof = 0;
  int t = 0;
  int r = 0;
  JointMatrix kernel;
  ResidualBasis left_null;
  BasisMatrix platform;  // orthonormal basis of the platform twists
  // Smallest nonzero singular value of the closure Jacobian: the distance
  // to the nearest rank drop, which sets the curvature scale of V.
  double smallest_kept = 1.0;
  bool clear = true;           // the kernel's rank decision
  bool platform_clear = true;  // the platform twists' rank decisions
};

// Rank decisions of the closure Jacobian at a sampled configuration (the
// platform twists over its kernel keep the reference rule: a small genuine
// platform twist is a fact of the motion there). Newton reaches a point of a
// shaky motion only to ~1e-6 (the residual is quadratic in the distance
// there), which leaves singular values of that size where V has zero ones;
// the genuine values at a sample, radius 0.02 away from q0, are O(radius)
// or larger. 1e-4 sits between; the gap test asks a factor 10 only, as the
// kept values may be O(radius) small.
inline constexpr double kSampleRankTolerance = 1e-4;
inline constexpr double kSampleMinGap = 10.0;

struct RankRule {
  double tolerance = kRankTolerance;
  double min_gap = kMinRankGap;
};
inline constexpr RankRule kReferenceRule{};
inline constexpr RankRule kSampleRule{kSampleRankTolerance, kSampleMinGap};

FirstOrder FirstOrderAt(const std::vector<LegTwists>& twists, int total,
                        const RankRule& rule = kReferenceRule);

// The first order of the motion that keeps the declared relations: the
// kernel of the closure Jacobian stacked on the relations' Jacobian (no
// left null space: the mode is decided by the local dimension test alone).
FirstOrder FirstOrderKeeping(const LoopKinematics& kinematics, const LoopState& state,
                             const RelationResiduals& relations, const RankRule& rule);

// The first order at q0 when the POC engine has decided it already (its DOF,
// t, r and orthonormal platform twist basis on the same realisation).
FirstOrder FirstOrderKnown(const std::vector<LegTwists>& twists, int total, int dof,
                           const BasisMatrix& platform, int t, int r);

// The platform twists at a configuration of a regular motion.
BasisMatrix PlatformTwistsAt(const std::vector<LegTwists>& twists);

// Closed under the bracket; false for a platform that does not move.
bool IsSubalgebra(const BasisMatrix& basis);

// The same subspace, within kSubgroupTolerance.
bool SameSpace(const BasisMatrix& a, const BasisMatrix& b);

}  // namespace pocsynth::engine::first_order
