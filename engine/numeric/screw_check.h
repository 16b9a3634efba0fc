// The numeric screw-theory check (design.md section 4): DOF and platform
// motion type at a generic pose of a random realisation, and a finite motion
// along the closure to tell full-cycle mobility from an instantaneous one.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/mechanism.h"
#include "engine/numeric/finite_mobility.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/rank.h"
#include "engine/realisation/geometric_realisation.h"
#include "engine/result_status.h"

namespace pocsynth::engine {


inline constexpr std::uint64_t kDefaultNumericSeed = 0x5c4e3;

/// "ok", "ambiguous-rank", "no-generic-geometry", "walk-failed"
/// (NumericStatus: engine/result_status.h).
const char* NumericStatusName(NumericStatus status);

struct NumericOptions {
  std::uint64_t seed = kDefaultNumericSeed;
  /// Realisations tried (each from a seed derived from the previous one)
  /// before an ambiguous rank is reported.
  int max_attempts = 8;
  /// Run the finite-motion check.
  bool full_cycle = true;
  /// Poses visited by the walk, and the largest joint displacement of one
  /// step (rad for revolute, unit length for prismatic joints).
  int walk_poses = 5;
  double walk_step = 0.08;
  /// Apply a random rigid motion (seeded from `seed`) to the realisation,
  /// for invariance tests.
  bool random_base_frame = false;
  double rank_tolerance = kRankTolerance;
  double min_rank_gap = kMinRankGap;
};

struct NumericResult {
  NumericStatus status = NumericStatus::kOk;
  /// The finite result of this route (design.md section 7): the local
  /// dimension of the configuration space at the reference pose (the local
  /// dimension test, never the second-order shortcut) and the platform's
  /// motion over it. `finite` holds the class and the first-order figures:
  /// F = sum f - rank of the closure Jacobian (eq. 5 in linear-algebra form)
  /// and S = intersection of the legs' twist spaces, r = rank of its angular
  /// part, t = dim S - r.
  int dof = 0;
  int t = 0;
  int r = 0;
  std::string label;           ///< MotionLabel(t, r)
  FiniteMobility finite;
  std::vector<int> leg_ranks;  ///< rank of each leg's twist matrix
  /// xi_Lj, j = 1..k-1 (eq. 6): xi_L1 = dim(col J1 + col J2),
  /// xi_Lj = dim(S_(1..j) + col J_(j+1)); sum f - sum xi = dof.
  std::vector<int> loops;
  /// The mobility is that of a finite motion. Where the reference pose is
  /// regular: at every pose of the walk
  /// (walk_poses steps along random closure-kernel directions, each Newton-
  /// projected onto the loop closure) the kernel direction taken was not
  /// blocked at second order, the projection kept a finite displacement,
  /// every relation of the closure still held (kWalkRelationTolerance), and
  /// DOF, t and r were those of the reference pose. Elsewhere: the local
  /// dimension test decided and its sampled motion kept every declared
  /// relation. Trivially true when dof is 0; false with the reason in
  /// `detail` otherwise.
  bool full_cycle = false;
  int poses_walked = 0;
  /// Smallest singular-value gap among the reference-pose rank decisions.
  double min_gap = std::numeric_limits<double>::infinity();
  int attempts = 0;  ///< realisations tried
  std::string detail;
  /// Seed of the realisation used: RealiseGeometry(mechanism, seed).
  std::uint64_t seed = 0;
};

/// Realises the mechanism (RealiseGeometry), checks it at the reference pose
/// and, if asked, along a finite motion; resamples on an ambiguous rank.
/// Deterministic for given options; all scratch is per call, so concurrent
/// calls on a shared Mechanism are safe. Throws InvalidMechanism when the
/// closure admits no geometry.
NumericResult CheckNumerically(const Mechanism& mechanism, const NumericOptions& options = {});

/// The same check on one given realisation, without resampling (an ambiguous
/// rank gives kAmbiguousRank). `options.seed` seeds the walk;
/// `random_base_frame` is ignored.
NumericResult CheckRealisation(const Mechanism& mechanism, const Realisation& realisation,
                               const NumericOptions& options = {});

}  // namespace pocsynth::engine
