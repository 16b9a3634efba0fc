// Second-order kinematics of the loop closure: which closure-kernel
// directions extend to a second-order motion (the kinematic tangent cone at
// second order, after Müller, J. Mech. Robot. 8(4), 2016).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/numeric/loop_kinematics.h"

namespace pocsynth::engine {

/// Part of the second-order closure equation outside the Jacobian's range
/// above which a unit kernel direction is blocked: the velocity products are
/// O(1) at unit scale and a blocked random direction leaves O(0.1); round-off
/// leaves ~1e-14.
inline constexpr double kSecondOrderTolerance = 1e-8;

/// Second-order test of one closure-kernel direction qd: differentiating
/// J_1 qd_1 = J_l qd_l gives K qdd = -(b_1 - b_l) with the velocity product
/// b_l = sum_{i<j} qd_i qd_j [xi_i, xi_j] of leg l's current twists; a
/// direction that a finite motion follows leaves that right-hand side in the
/// range of K. Returns the part outside it (its coordinates on `left_null`,
/// an orthonormal basis of the complement of K's range), for a unit qd.
double SecondOrderResidual(const std::vector<LegTwists>& twists,
                           const ResidualBasis& left_null,
                           const JointVector& qd);

/// The same obstruction as quadratic forms on a kernel basis Z (n x m):
/// forms[c](a, b) = left_null.col(c) . (B_1 - B_l)(Z a, Z b), B_l the
/// symmetric bilinear form of b_l. A kernel vector Z x extends to second
/// order exactly when x^T forms[c] x = 0 for every c.
std::vector<Eigen::MatrixXd> SecondOrderForms(
    const std::vector<LegTwists>& twists,
    const JointMatrix& kernel,
    const ResidualBasis& left_null);

/// Every form zero (to kSecondOrderTolerance): each kernel direction extends
/// to second order.
bool SecondOrderVanishes(const std::vector<Eigen::MatrixXd>& forms);

/// A proof that no kernel direction extends to second order, hence that the
/// configuration is isolated (a real analytic motion's leading velocity
/// would lie in the second-order cone): with one kernel direction, a nonzero
/// form; with more, a combination sum w_c forms[c] that is definite, found
/// by maximising its smallest eigenvalue (a concave function of w). False
/// means no proof was found, not that a motion exists.
bool SecondOrderRigid(const std::vector<Eigen::MatrixXd>& forms);

}  // namespace pocsynth::engine
