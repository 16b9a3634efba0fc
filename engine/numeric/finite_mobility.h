// Finite mobility at the reference configuration of a realised mechanism
// (design.md section 7): the local dimension of the configuration space,
// the platform's finite motion type, the class regular / shaky / singular,
// the internal DOF and whether the motion is a displacement subgroup.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"
#include "engine/result_status.h"

namespace pocsynth::engine {

/// "regular", "shaky", "singular" (MobilityClass: engine/result_status.h).
const char* MobilityClassName(MobilityClass mobility_class);

/// Which test decided the finite result.
enum class FiniteMethod : std::uint8_t {
  /// The closure Jacobian has full row rank (no first-order overconstraint):
  /// V is smooth at q0 by the implicit function theorem.
  kFullRank,
  /// Every kernel direction extends to second order.
  kSecondOrder,
  /// No kernel direction extends to second order: q0 is isolated.
  kSecondOrderRigid,
  /// The numerical local dimension test (sampled projections onto V).
  kLocalDimension,
};
const char* FiniteMethodName(FiniteMethod method);

/// Radius of the local dimension test (joint units: rad, or unit length at
/// the realisation's unit scale). The displacements of a smooth piece of V
/// leave its tangent space by O(radius^2 x curvature), 1e-3 of the radius at
/// unit curvature here, while Newton's accuracy at a singular solution
/// (~1e-6, the square root of the closure tolerance) stays below 1e-4 of it.
inline constexpr double kLocalDimensionRadius = 0.02;
/// The second radius is the first over this: a tangent direction keeps its
/// singular value, a normal one (second order in the radius) loses this
/// factor.
inline constexpr double kRadiusRatio = 4.0;
/// A projected sample closer to q0 than this fraction of the radius came back
/// to q0: on a motion the distance is radius x |P_T d|, which for a random
/// unit kernel direction d falls below 1e-2 in about one draw in a hundred;
/// Newton converging to an isolated q0 stops at ~1e-6 / 0.02 = 5e-5.
inline constexpr double kReturnedFraction = 1e-2;
/// A step of the test radius along the tangent of a regular motion lands on
/// the motion at radius x (1 - O(radius x curvature)), 0.98 of it at unit
/// curvature; one that lands closer to q0 than this fraction of it did not
/// follow a motion (a rigid q0 whose second order vanishes draws Newton back
/// to within ~0.03 of the radius).
inline constexpr double kRegularStepFraction = 0.5;
/// Singular value (of displacements over the radius) above which a direction
/// is a tangent one at the smaller radius: tangent directions give O(1)
/// values (0.2 or more with the sample count used), normal ones
/// O(radius x curvature) = 0.005 x curvature.
inline constexpr double kTangentSingularValue = 0.05;
/// A tangent singular value changes by less than this factor between the two
/// radii; a normal one shrinks by about kRadiusRatio.
inline constexpr double kTangentScaling = 2.0;
struct FiniteOptions {
  /// Seeds the sampled directions of the local dimension test.
  std::uint64_t seed = 0x10ca1d;
  /// Decide regular configurations by the first- and second-order tests
  /// (the POC route) instead of always running the local dimension test (the
  /// numeric route's independent check).
  bool second_order_shortcut = true;
  double radius = kLocalDimensionRadius;
};

struct FiniteMobility {
  /// Finite: the local dimension of V at q0 (the largest component through
  /// it) and the platform's motion over its tangent space.
  int dof = 0;
  int t = 0;
  int r = 0;
  /// First order: the closure-Jacobian kernel at q0 and the platform twists
  /// over it (the POC equations' figures; never below the finite ones, which
  /// follow the declared relations too).
  int instantaneous_dof = 0;
  int instantaneous_t = 0;
  int instantaneous_r = 0;
  /// Leg motions that leave the platform still: dof - (t + r) on a motion
  /// whose platform twists have dimension t + r.
  int internal_dof = 0;
  /// The platform twist space is a Lie subalgebra and stays the same along
  /// the motion (a displacement subgroup: T(3), a spherical S(O), a planar
  /// G(u), a Schoenflies X(u), ...). False for a rigid mechanism, and where
  /// the motion is shaky (its twist space is then known to O(radius) only).
  bool pure = false;
  /// Of the motion the figures follow: against the first order of the
  /// closure, or, where the result follows the declared relations
  /// (leaves_mode, or a motion the closure's sample missed), against the
  /// first order of the closure with the relation equations.
  MobilityClass mobility_class = MobilityClass::kRegular;
  FiniteMethod method = FiniteMethod::kFullRank;
  /// The figures are the declared topology's (design.md section 7): the
  /// motion of the loop closure together with the equations of every declared
  /// relation (RelationResiduals). Where the closure alone moves otherwise
  /// (its motion breaks a declared relation), these say how:
  ///
  /// False when no motion keeps the declared relations while the closure
  /// alone moves: the declared topology is rigid (dof 0), not a type.
  bool keeps_relations = true;
  /// True when the closure alone also moves along a motion that breaks a
  /// declared relation, while the declared topology moves (the mechanism can
  /// leave the motion its relations describe here). `detail` names a relation
  /// that other motion breaks.
  bool leaves_mode = false;
  /// The closure's own finite motion where it differs from the declared
  /// topology's (dof, t or r); unset when they are equal.
  std::optional<MotionFigures> without_relations;
  /// The figures were sampled on the closure with the relation equations
  /// (leaves_mode, a declared topology that no motion keeps, or a motion of
  /// the relations that the closure's own sample missed), not on the closure
  /// alone: its first order at q0 is not their motion's.
  bool follows_relations = false;
  /// False when the test could not decide (a projection failed, or a
  /// singular value sat between the tangent and normal scales); the figures
  /// are then the instantaneous ones and `detail` says why.
  bool decided = true;
  std::string detail;
};

/// Whether a platform motion of t translations and r rotations can be a
/// displacement subgroup (Hervé's list: E, T(1..3), R, H, C, G, Y, X, S,
/// SE(3)). A subgroup's rotations form a subgroup of SO(3), of dimension 0, 1
/// or 3, and with all of SO(3) its translations are invariant under every
/// rotation, none or all three: 2R, 1T2R, 2T2R, 3T2R, 1T3R and 2T3R are never
/// pure.
bool CanBeSubgroup(int t, int r);

/// The finite mobility of `mechanism` at the reference configuration of
/// `realisation` (q = 0). Deterministic for given options; concurrent calls
/// are safe.
FiniteMobility AnalyseFiniteMobility(const Mechanism& mechanism,
                                     const Realisation& realisation,
                                     const FiniteOptions& options = {});

/// The POC route: the same analysis, given the POC engine's first-order
/// result on `realisation` (DOF, t, r, its overconstraint count and the
/// orthonormal platform twist basis at q0). Without overconstraints the
/// closure Jacobian has full row rank and q0 is regular with no further
/// rank computed; otherwise the same tests as AnalyseFiniteMobility decide,
/// on a kernel computed with the POC engine's rank (column-pivoted QR, no
/// SVD), and the instantaneous figures stay the POC engine's.
FiniteMobility FiniteMobilityOfPoc(
    const Mechanism& mechanism,
    const Realisation& realisation,
    int dof,
    int t,
    int r,
    int overconstraints,
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>& platform,
    const FiniteOptions& options = {});

}  // namespace pocsynth::engine
