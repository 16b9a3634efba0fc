// Frames from a finite-motion path: relations checked, joints placed.
#include "draw/animation_poses.h"

#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/numeric/finite_motion.h"
#include "engine/numeric/screw_check.h"

namespace pocsynth::draw {

using namespace engine;  // this unit builds on the engine's model throughout

namespace {

// Dimension of the closure kernel at the realisation's pose (eq. 5 at first
// order): zero means nothing can move, not even instantaneously.
int FirstOrderDof(const Mechanism& mechanism, const Realisation& realisation) {
  const int n = mechanism.total_joints();
  const int k = mechanism.leg_count();
  if (k == 1) return n;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6 * (k - 1), n);
  for (int leg = 1; leg < k; ++leg) {
    for (int l : {0, leg}) {
      for (int j = 0; j < mechanism.joint_count(l); ++j) {
        const int g = mechanism.Global(l, j);
        const auto twist = JointTwist(mechanism.closure().type(g), realisation.axes[g]);
        jacobian.block<6, 1>(6 * (leg - 1), g) = l == 0 ? twist : Eigen::Matrix<double, 6, 1>(-twist);
      }
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian);
  return n - DecideRank(svd.singularValues(), 1.0).rank;
}

}  // namespace

AnimationPoses SampleAnimation(const Mechanism& mechanism, const Realisation& display, int poses,
                               double step, std::uint64_t seed) {
  const MotionPath path = SampleFiniteMotion(mechanism, display, poses, step, seed);
  AnimationPoses out;
  out.detail = path.detail;
  std::vector<Eigen::VectorXd> joints;
  for (std::size_t i = 0; i < path.joints.size(); ++i) {
    // design.md lesson (a): a path on the loop closure alone may leave the
    // declared operation mode (Tsai's 3-UPU); the animation stops before.
    const std::string broken =
        FindViolatedRelation(mechanism.closure(), path.axes[i], kWalkRelationTolerance);
    if (!broken.empty()) {
      out.detail = fmt::format("stopped at pose {}: {} (the motion leaves the declared "
                               "operation mode)",
                               i, broken);
      break;
    }
    joints.push_back(Eigen::Map<const Eigen::VectorXd>(path.joints[i].data(),
                                                      static_cast<Eigen::Index>(path.joints[i].size())));
  }
  out.path_poses = static_cast<int>(joints.size());
  out.rigid = !path.moved && FirstOrderDof(mechanism, display) == 0;
  const int n = static_cast<int>(joints.size());
  for (int i = 0; i < n; ++i) out.frames.push_back(PlaceAt(mechanism, display, joints[i]));
  for (int i = n - 2; i >= 1; --i) out.frames.push_back(PlaceAt(mechanism, display, joints[i]));
  return out;
}

}  // namespace pocsynth::draw
