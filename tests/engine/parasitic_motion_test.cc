// The parasitic motion (engine/analysis/parasitic_motion.h) of 3-RPS and the
// Tricept in their presentation realisations, and a check of its reading
// against the platform twists of the numeric check at a pose away from the
// reference one, where every coupling shows at first order.
//
// 3-RPS (Hunt 1983; Lee & Shah 1988): the platform centre's horizontal
// translations are functions of the two tilts only, whatever the height; its
// rotations are tilts with zero torsion (Bonev 2002), so in the rotation
// vector rz stays 0 (an Euler-angle reading shows a parasitic rz instead). The Tricept (Siciliano 1999): the
// platform turns about the U centre of its central UP leg and slides along
// its P, so the centre's x and y follow the tilts and the extension, and the
// rotation about the vertical follows the two tilts (the U's product term).
#include "engine/analysis/parasitic_motion.h"

#include <string>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "engine/numeric/first_order.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/notation/mechanism_json.h"
#include "engine/realisation/presentation_realisation.h"

namespace pocsynth::engine {
namespace {

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

enum : int { kX, kY, kZ, kRx, kRy, kRz };

std::vector<int> OnOf(const ParasiticMotion& motion, int coordinate) {
  for (const FollowingCoordinate& f : motion.following) {
    if (f.coordinate == coordinate) return f.on;
  }
  return {};
}

// The platform twists (angular on top) at a pose of the motion a step of
// 0.15 along every kernel direction away from the reference configuration.
struct MovedPose {
  first_order::BasisMatrix twists;
  Eigen::Vector3d centre;           // the platform centre moved there
  Eigen::Vector3d rotation_vector;  // the platform's rotation there
};

MovedPose MoveAlong(const Mechanism& m, const Realisation& realisation,
                    const Eigen::Vector3d& centre) {
  const LoopKinematics kinematics(m, realisation);
  const first_order::FirstOrder first =
      first_order::FirstOrderAt(kinematics.home(), kinematics.total());
  JointVector q = 0.15 * first.kernel.rowwise().sum().normalized();
  LoopState state;
  EXPECT_TRUE(kinematics.Project(q, state));
  MovedPose out;
  out.twists = first_order::PlatformTwistsAt(state.twists);
  const Pose& platform = state.platform.front();
  out.centre = platform.rotation * centre + platform.translation;
  const Eigen::AngleAxisd rotation(platform.rotation);
  out.rotation_vector = rotation.angle() * rotation.axis();
  return out;
}

// The centre's velocity of the twist with no rotation (the motion's pure
// translation at that pose), unit length; the pose must have one.
Eigen::Vector3d PureTranslation(const MovedPose& pose) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> angular(Eigen::MatrixXd(pose.twists.topRows(3)),
                                                  Eigen::ComputeFullV);
  const int d = static_cast<int>(pose.twists.cols());
  EXPECT_EQ(angular.rank(), d - 1);
  const Eigen::VectorXd rate = angular.matrixV().col(d - 1);
  return (pose.twists.bottomRows(3) * rate).normalized();
}

// The velocity of the platform centre along the motion's twist whose driving
// rates (z, rx, ry: the centre's vertical speed and the angular velocity's
// horizontal components) are `rates`, at the moved pose; spatial twists, so
// the centre moves at v + w x c.
Eigen::Vector3d CentreVelocityFor(const MovedPose& pose, const Eigen::Vector3d& rates) {
  const Eigen::Index d = pose.twists.cols();
  Eigen::MatrixXd centre_velocity(3, d);
  for (Eigen::Index k = 0; k < d; ++k) {
    const Eigen::Vector3d w = pose.twists.col(k).head<3>();
    const Eigen::Vector3d v = pose.twists.col(k).tail<3>();
    centre_velocity.col(k) = v + w.cross(pose.centre);
  }
  Eigen::MatrixXd driving(3, d);
  driving.row(0) = centre_velocity.row(2);
  driving.row(1) = pose.twists.row(0);
  driving.row(2) = pose.twists.row(1);
  const Eigen::VectorXd combination = driving.colPivHouseholderQr().solve(rates);
  EXPECT_LT((driving * combination - rates).norm(), 1e-9);  // z, rx, ry drive it
  return centre_velocity * combination;
}

// The normal of the plane of the motion's angular velocities (two tilts).
Eigen::Vector3d TiltPlaneNormal(const MovedPose& pose) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> angular(Eigen::MatrixXd(pose.twists.topRows(3)),
                                                  Eigen::ComputeFullU);
  return angular.matrixU().col(2);
}

// An example of examples/ in its presentation realisation, and its motion.
struct Example {
  Mechanism mechanism;
  Realisation shown;
  ParasiticMotion motion;
};

Example Load(const std::string& file) {
  const Mechanism m(ReadMechanismFile(kExamples + "/" + file));
  std::string why;
  const std::optional<Realisation> shown = TryRealisePresentation(m, &why);
  EXPECT_TRUE(shown.has_value()) << why;
  Example out{m, shown.value_or(Realisation{}), {}};
  if (shown) out.motion = AnalyseParasiticMotion(m, *shown);
  EXPECT_TRUE(out.motion.decided) << out.motion.why;
  return out;
}

TEST(ParasiticMotion, ThreeRpsCouplesXAndYToTheTiltsAndKeepsZeroTorsion) {
  const Example example = Load("3-rps-hunt.json");
  const ParasiticMotion& motion = example.motion;
  ASSERT_TRUE(motion.decided);
  EXPECT_EQ(motion.driving, (std::vector<int>{kZ, kRx, kRy}));
  ASSERT_EQ(motion.following.size(), 2u);
  for (int c : {kX, kY}) EXPECT_EQ(OnOf(motion, c), (std::vector<int>{kRx, kRy})) << c;
  EXPECT_EQ(motion.fixed, (std::vector<int>{kRz}));
  EXPECT_EQ(FollowingText(motion), "x and y follow rx and ry");

  // At a tilted pose reached by the loop closure's own projection: with the
  // orientation held the centre moves along z only (x and y do not follow
  // z), and the rotation is a pure tilt, its rotation vector horizontal (the
  // zero torsion of the symmetric 3-RPS, Bonev 2002: rz stays 0).
  const MovedPose pose = MoveAlong(example.mechanism, example.shown, motion.centre);
  const Eigen::Vector3d pure = PureTranslation(pose);
  EXPECT_LT(std::hypot(pure.x(), pure.y()), 1e-9);
  EXPECT_GT(pose.rotation_vector.head<2>().norm(), 1e-2);
  EXPECT_LT(std::abs(pose.rotation_vector.z()), 1e-9);
  EXPECT_GT((pose.centre - motion.centre).head<2>().norm(), 1e-4);  // x, y moved
  // x and y follow rx and ry: a tilt alone (z held) moves the centre
  // sideways, each tilt rate by its own amount.
  for (const Eigen::Vector3d& tilt : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    EXPECT_GT(CentreVelocityFor(pose, tilt).head<2>().norm(), 1e-3) << tilt.transpose();
  }
}

TEST(ParasiticMotion, TriceptCouplesXYToTiltsAndExtensionAndRzToTheTilts) {
  const Example example = Load("tricept-3-ups-up.json");
  const ParasiticMotion& motion = example.motion;
  ASSERT_TRUE(motion.decided);
  EXPECT_EQ(motion.driving, (std::vector<int>{kZ, kRx, kRy}));
  EXPECT_EQ(OnOf(motion, kX), (std::vector<int>{kZ, kRx, kRy}));
  EXPECT_EQ(OnOf(motion, kY), (std::vector<int>{kZ, kRx, kRy}));
  EXPECT_EQ(OnOf(motion, kRz), (std::vector<int>{kRx, kRy}));
  EXPECT_EQ(FollowingText(motion), "x and y follow z, rx and ry; rz follows rx and ry");

  // At a tilted pose the pure translation is along the tilted central leg,
  // so x and y follow z; the tilts' plane is tilted, so rz follows them.
  const MovedPose pose = MoveAlong(example.mechanism, example.shown, motion.centre);
  const Eigen::Vector3d pure = PureTranslation(pose);
  EXPECT_GT(std::hypot(pure.x(), pure.y()), 1e-3);
  EXPECT_GT(std::hypot(TiltPlaneNormal(pose).x(), TiltPlaneNormal(pose).y()), 1e-4);
  // x and y follow rx and ry too: a tilt alone (z held) moves the centre
  // sideways, about the U centre of the central leg.
  for (const Eigen::Vector3d& tilt : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    EXPECT_GT(CentreVelocityFor(pose, tilt).head<2>().norm(), 1e-3) << tilt.transpose();
  }
}

TEST(ParasiticMotion, PureTranslationsHaveNothingFollowing) {
  const Example example = Load("tsai-3-upu-translational.json");
  const ParasiticMotion& motion = example.motion;
  ASSERT_TRUE(motion.decided);
  EXPECT_EQ(motion.driving, (std::vector<int>{kX, kY, kZ}));
  EXPECT_TRUE(motion.following.empty());
  EXPECT_EQ(motion.fixed, (std::vector<int>{kRx, kRy, kRz}));
  EXPECT_EQ(FollowingText(motion), "none");
}

}  // namespace
}  // namespace pocsynth::engine
