// A predictor-corrector path on the loop closure.
#include "engine/numeric/finite_motion.h"

#include <Eigen/SVD>

#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/screw_check.h"
#include "engine/random.h"

namespace pocsynth::engine {

namespace {

// Orthonormal kernel basis of the closure Jacobian at `twists`.
JointMatrix Kernel(const std::vector<LegTwists>& twists, int total) {
  if (twists.size() == 1) return JointMatrix::Identity(total, total);
  const ClosureMatrix jacobian = ClosureJacobian(twists, total);
  const Eigen::JacobiSVD<ClosureMatrix> svd(jacobian, Eigen::ComputeFullV);
  const int rank = DecideRank(svd.singularValues(), 1.0).rank;
  return svd.matrixV().rightCols(total - rank);
}

std::vector<double> ToVector(const JointVector& q) {
  return {q.data(), q.data() + q.size()};
}

}  // namespace

MotionPath SampleFiniteMotion(const Mechanism& mechanism,
                              const Realisation& realisation,
                              int poses,
                              double step,
                              std::uint64_t seed) {
  const LoopKinematics kinematics(mechanism, realisation);
  MotionPath path;
  path.axes.push_back(realisation.axes);
  JointVector q = JointVector::Zero(kinematics.total());
  path.joints.push_back(ToVector(q));
  LoopState state;
  kinematics.Evaluate(q, state);
  JointMatrix kernel = Kernel(state.twists, kinematics.total());
  if (kernel.cols() == 0) {
    path.detail = "the mechanism is rigid at first order";
    return path;
  }
  Random random(seed);
  Eigen::VectorXd g(kernel.cols());
  for (Eigen::Index i = 0; i < g.size(); ++i) g(i) = random.Normal();
  JointVector direction = kernel * g;
  for (int pose = 0; pose < poses; ++pose) {
    // Keep going the way the last step went, on the current kernel.
    direction = kernel * (kernel.transpose() * direction);
    if (direction.norm() < 1e-9) break;
    JointVector trial =
        q + direction * (step / direction.cwiseAbs().maxCoeff());
    if (!kinematics.Project(trial, state)) break;
    // Projected back to where it started: no finite motion this way.
    if ((trial - q).norm() < 0.5 * step) break;
    direction = trial - q;
    q = trial;
    path.axes.push_back(kinematics.MovedAxes(state));
    path.joints.push_back(ToVector(q));
    kernel = Kernel(state.twists, kinematics.total());
    if (kernel.cols() == 0) break;
  }
  path.moved = path.axes.size() > 1;
  if (!path.moved && path.detail.empty()) {
    path.detail = "no finite motion from the reference configuration (rigid)";
  }
  return path;
}

}  // namespace pocsynth::engine
