// The declared relations inside each leg as equations on the joint vector:
// residuals that vanish exactly when the relations hold, and their Jacobian
// from the joint twists. With the loop closure they define the motion that
// keeps the relations (design.md section 7: the operation mode the relations
// describe).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Equations for every relation class of the closure (a class, not a pair:
/// `R#P` in each leg with a coplanar base puts every P in the base plane,
/// which the legs' motions can break although each stated pair sits on one
/// link). Pairs on one body need none: neighbours in a leg share a link, the
/// first joints are on the base, the last ones on the platform.
///
/// Rows at unit scale, f the class's first member: parallel u_f x u_m;
/// perpendicular u_a . u_b (one row per pair of perpendicular classes);
/// coaxial (p_m - p_f) x u_f; common point (p_b - p_a) . (u_a x u_b) for
/// every pair, the lines meet (pairwise meeting lines stay concurrent near a
/// configuration where their directions are not coplanar); coplanar: the
/// plane of two non-parallel members a, b (on one body where possible)
/// through a line d of the class, u_c . (u_a x u_b) and
/// (p_c - p_d) . (u_a x u_b) for every other member c. A relation the
/// mechanism keeps by itself gives rows that vanish on its motion.
class RelationResiduals {
 public:
  explicit RelationResiduals(const Mechanism& mechanism);

  /// Number of residual rows (0: the mechanism declares no relation between
  /// non-neighbours).
  int rows() const { return rows_; }
  bool empty() const { return rows_ == 0; }

  /// The residuals at the configuration of `state` (the axes moved there).
  Eigen::VectorXd Residual(const std::vector<Axis>& axes) const;
  /// d residual / d q (rows() x total joints) at the configuration of
  /// `state`, `axes` the axes moved there: joint i of a leg moves the axes
  /// after it in that leg by its current twist [w; v], du = w x u,
  /// dp = w x p + v.
  Eigen::MatrixXd Jacobian(const std::vector<Axis>& axes, const LoopState& state) const;

 private:
  enum class Kind : std::uint8_t {
    kParallel,         // u_a x u_b, 3 rows
    kPerpendicular,    // u_a . u_b
    kCoaxial,          // (p_b - p_a) x u_a, 3 rows
    kMeet,             // (p_b - p_a) . (u_a x u_b)
    kDirectionInPlane,  // u_c . (u_a x u_b)
    kPointInPlane       // (p_c - p_d) . (u_a x u_b)
  };
  struct Equation {
    Kind kind;
    int a;
    int b;
    int c;
    int d;
  };
  static int RowsOf(Kind kind);
  // The constructor's equations, by relation kind.
  void AddDirectionAndLineEquations();
  void AddPerpendicularEquations();
  void AddPointEquations();
  void AddPlaneEquations();
  void Add(Kind kind, int a, int b, int c = -1, int d = -1);
  // Axes on one body keep their relation (no equation needed).
  bool Together(int a, int b) const;
  // Every joint of `joints` on one body (the base, the platform, or one link).
  bool OneBody(std::initializer_list<int> joints) const;
  bool Revolute(int j) const;

  const Mechanism& mechanism_;
  std::vector<Equation> equations_;
  // Leg and position in the leg of each global joint, and whether it is its
  // leg's last.
  std::vector<int> leg_of_;
  std::vector<int> position_;
  std::vector<char> last_;
  int rows_ = 0;
};

/// Newton projection of `q` onto the configurations of `kinematics` that
/// also keep the declared relations (`relations` of the same mechanism): the
/// closure residual and the relation residuals together below
/// kClosureTolerance. Without relation rows it is kinematics.Project.
bool ProjectKeeping(const LoopKinematics& kinematics, JointVector& q, LoopState& state,
                    const RelationResiduals& relations, int iterations = kNewtonIterations);

/// The closure Jacobian of `state` stacked on the relations' Jacobian there
/// (`axes` = kinematics.MovedAxes(state)): the first order of the closure and
/// the relations together.
Eigen::MatrixXd KeepingJacobian(const LoopKinematics& kinematics, const LoopState& state,
                                const std::vector<Axis>& axes, const RelationResiduals& relations);

}  // namespace pocsynth::engine
