// Velocity products of the legs' twists and their obstruction on the kernel.
#include "engine/numeric/second_order.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace pocsynth::engine {

namespace {

// Definiteness margin of a combination of forms: the smallest eigenvalue must
// exceed the tolerance of a vanishing form, so round-off cannot make one.
constexpr double kDefiniteMargin = 10.0 * kSecondOrderTolerance;
// Ascent iterations of the smallest-eigenvalue maximisation: the forms are
// at most 21 x 21 (6 kernel directions) and the ascent settles in tens.
constexpr int kAscentIterations = 60;

// The velocity product of leg `leg` for kernel vectors x, y (polarised):
// 1/2 sum_{i<j} (x_i y_j + x_j y_i) [xi_i, xi_j].
Twist VelocityProduct(const LegTwists& twists,
                      const double* x,
                      const double* y) {
  Twist b = Twist::Zero();
  const int f = static_cast<int>(twists.cols());
  for (int i = 0; i < f; ++i) {
    for (int j = i + 1; j < f; ++j) {
      const double weight = 0.5 * (x[i] * y[j] + x[j] * y[i]);
      if (weight != 0.0) b += weight * Bracket(twists.col(i), twists.col(j));
    }
  }
  return b;
}

ResidualVector StackedProduct(const std::vector<LegTwists>& twists,
                              const JointVector& x,
                              const JointVector& y) {
  const int k = static_cast<int>(twists.size());
  std::vector<Twist> b(k);
  int offset = 0;
  for (int leg = 0; leg < k; ++leg) {
    b[leg] = VelocityProduct(twists[leg], x.data() + offset, y.data() + offset);
    offset += static_cast<int>(twists[leg].cols());
  }
  ResidualVector rhs(6 * (k - 1));
  for (int leg = 1; leg < k; ++leg)
    rhs.segment<6>(6 * (leg - 1)) = b[0] - b[leg];
  return rhs;
}

Eigen::MatrixXd Combination(const std::vector<Eigen::MatrixXd>& forms,
                            const Eigen::VectorXd& w) {
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(forms[0].rows(), forms[0].cols());
  for (std::size_t c = 0; c < forms.size(); ++c)
    sum += w(static_cast<Eigen::Index>(c)) * forms[c];
  return sum;
}

// Maximises lambda_min(sum w_c forms[c]) over unit w from `start` by a
// projected supergradient ascent (the gradient of lambda_min is
// (v^T forms[c] v)_c for its eigenvector v); true once definite.
bool AscendToDefinite(const std::vector<Eigen::MatrixXd>& forms,
                      Eigen::VectorXd w) {
  double step = 0.5;
  for (int iteration = 0; iteration < kAscentIterations; ++iteration) {
    w.normalize();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        Combination(forms, w));
    if (solver.eigenvalues()(0) > kDefiniteMargin) return true;
    const Eigen::VectorXd v = solver.eigenvectors().col(0);
    Eigen::VectorXd gradient(w.size());
    for (std::size_t c = 0; c < forms.size(); ++c) {
      gradient(static_cast<Eigen::Index>(c)) = v.dot(forms[c] * v);
    }
    if (gradient.norm() == 0.0) return false;
    w += step * gradient / gradient.norm();
    step *= 0.93;
  }
  return false;
}

}  // namespace

double SecondOrderResidual(const std::vector<LegTwists>& twists,
                           const ResidualBasis& left_null,
                           const JointVector& qd) {
  if (twists.size() == 1 || left_null.cols() == 0) return 0.0;
  return (left_null.transpose() * StackedProduct(twists, qd, qd)).norm();
}

std::vector<Eigen::MatrixXd> SecondOrderForms(
    const std::vector<LegTwists>& twists,
    const JointMatrix& kernel,
    const ResidualBasis& left_null) {
  const int m = static_cast<int>(kernel.cols());
  const int c = static_cast<int>(left_null.cols());
  std::vector<Eigen::MatrixXd> forms(c, Eigen::MatrixXd::Zero(m, m));
  if (twists.size() == 1) return forms;
  for (int a = 0; a < m; ++a) {
    const JointVector za = kernel.col(a);
    for (int b = a; b < m; ++b) {
      const JointVector zb = kernel.col(b);
      const Eigen::VectorXd w =
          left_null.transpose() * StackedProduct(twists, za, zb);
      for (int l = 0; l < c; ++l) forms[l](a, b) = forms[l](b, a) = w(l);
    }
  }
  return forms;
}

bool SecondOrderVanishes(const std::vector<Eigen::MatrixXd>& forms) {
  return std::all_of(
      forms.begin(), forms.end(), [](const Eigen::MatrixXd& form) {
        return form.size() == 0 ||
               form.cwiseAbs().maxCoeff() <= kSecondOrderTolerance;
      });
}

bool SecondOrderRigid(const std::vector<Eigen::MatrixXd>& forms) {
  if (forms.empty() || forms[0].rows() == 0) return false;
  if (forms[0].rows() == 1) return !SecondOrderVanishes(forms);
  // Start from the best single form or its negative (one definite form is
  // the common case, decided without any ascent).
  const Eigen::Index count = static_cast<Eigen::Index>(forms.size());
  Eigen::VectorXd best = Eigen::VectorXd::Zero(count);
  double best_value = -std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < count; ++c) {
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(forms[c],
                                                       Eigen::EigenvaluesOnly)
            .eigenvalues();
    for (const double sign : {1.0, -1.0}) {
      const double smallest =
          sign > 0 ? eigenvalues(0) : -eigenvalues(eigenvalues.size() - 1);
      if (smallest > kDefiniteMargin) return true;
      if (smallest > best_value) {
        best_value = smallest;
        best.setZero();
        best(c) = sign;
      }
    }
  }
  if (count > 1 && AscendToDefinite(forms, best)) return true;
  return false;
}

}  // namespace pocsynth::engine
