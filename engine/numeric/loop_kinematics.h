// Kinematics of the closed loops of a realised mechanism: joint twists, the
// product of exponentials per leg, the loop-closure residual and Jacobian,
// and the Newton projection of a joint vector onto the loop closure. Shared
// by the numeric screw check, the finite-mobility analysis and the drawings.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {


using Twist = Eigen::Matrix<double, 6, 1>;
// At most 6 legs of at most 6 joints (Mechanism enforces both), so every
// matrix has a small fixed upper size and lives on the stack.
inline constexpr int kMaxMechanismJoints = kMaxLegs * kMaxLegJoints;
inline constexpr int kMaxClosureRows = 6 * (kMaxLegs - 1);
using LegTwists = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using ClosureMatrix = Eigen::Matrix<double,
                                    Eigen::Dynamic,
                                    Eigen::Dynamic,
                                    0,
                                    kMaxClosureRows,
                                    kMaxMechanismJoints>;
using JointMatrix = Eigen::Matrix<double,
                                  Eigen::Dynamic,
                                  Eigen::Dynamic,
                                  0,
                                  kMaxMechanismJoints,
                                  kMaxMechanismJoints>;
using JointVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMechanismJoints, 1>;
using ResidualVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxClosureRows, 1>;
using ResidualBasis = Eigen::Matrix<double,
                                    Eigen::Dynamic,
                                    Eigen::Dynamic,
                                    0,
                                    kMaxClosureRows,
                                    kMaxClosureRows>;

/// Closure residual (norm of the stacked loop errors, se(3) logarithms at
/// unit scale) at which the Newton projection has converged.
inline constexpr double kClosureTolerance = 1e-12;
/// Newton iterations before a projection counts as failed. At a regular
/// point the iteration converges quadratically from a step of ~0.1 in 3-5
/// iterations; towards a singular solution (a shaky or singular
/// configuration) it converges linearly, halving the distance per iteration,
/// which from 0.05 reaches the tolerance in about 40.
inline constexpr int kNewtonIterations = 60;
/// Relative cut of the least-squares Newton step: design.md lesson (b), the
/// closure Jacobian of a mobile mechanism is rank-deficient by construction.
inline constexpr double kNewtonCut = 1e-9;

/// A rigid motion: x -> rotation x + translation.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};
Pose operator*(const Pose& a, const Pose& b);
Pose Inverse(const Pose& a);
/// exp of the twist xi (angular part on top) times q.
Pose Exp(const Twist& xi, double q);
/// Inverse of Exp(xi, 1) for rotation angles below pi.
Twist Log(const Pose& pose);
/// The twist moved by the rigid motion (adjoint).
Twist Moved(const Pose& pose, const Twist& xi);
/// Lie bracket of two twists (angular part on top).
Twist Bracket(const Twist& a, const Twist& b);

/// Plücker twist of a joint axis, angular part on top: R = [u; p x u],
/// P = [0; u].
Twist JointTwist(JointType type, const Axis& axis);

/// The state of the loops at one joint vector.
struct LoopState {
  std::vector<LegTwists> twists;  ///< current joint twists per leg (base frame)
  std::vector<Pose> platform;     ///< g_l(q_l): the platform frame by leg l
  std::vector<Pose>
      prefix;  ///< per global joint: product of the joints before it
};

/// Closure Jacobian of the twists `legs`: block row l - 1 (l = 2..k) is
/// [J_1 0 .. -J_l .. 0]; its kernel holds the joint rates with
/// J_1 q_1 = ... = J_k q_k.
ClosureMatrix ClosureJacobian(const std::vector<LegTwists>& legs, int total);

class LoopKinematics {
 public:
  /// The joint twists of `realisation` at q = 0 (the reference
  /// configuration, where the realisation's axes are).
  LoopKinematics(const Mechanism& mechanism, const Realisation& realisation);

  const Mechanism& mechanism() const { return mechanism_; }
  const Realisation& realisation() const { return realisation_; }
  const std::vector<LegTwists>& home() const { return home_; }
  int total() const { return mechanism_.total_joints(); }
  int legs() const { return static_cast<int>(home_.size()); }

  /// Product of exponentials per leg; the current twist of joint i is the
  /// home twist moved by the joints before it.
  void Evaluate(const JointVector& q, LoopState& out) const;
  /// Loop closure g_1(q_1) = g_l(q_l) as log(g_1 g_l^-1), l = 2..k.
  static ResidualVector Residual(const LoopState& state);
  /// Newton projection of q onto the loop closure with minimum-norm steps;
  /// `state` is left at the result. False when it did not converge within
  /// `iterations` (or diverged).
  bool Project(JointVector& q,
               LoopState& state,
               int iterations = kNewtonIterations) const;
  /// The realisation's axes moved to the configuration of `state`.
  std::vector<Axis> MovedAxes(const LoopState& state) const;

 private:
  const Mechanism& mechanism_;
  const Realisation& realisation_;
  std::vector<LegTwists> home_;
};

}  // namespace pocsynth::engine
