// Joint placement of the display realisation: the same lines and seed as the
// numeric check, S joints at one point, forward kinematics at a pose.
#include "draw/mechanism_geometry.h"

#include <gtest/gtest.h>

#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"

namespace pocsynth::draw {
using namespace engine;
namespace {

// Distances and angles that a placement keeps exactly up to round-off of a
// few operations at unit scale.
constexpr double kExact = 1e-9;

Mechanism Tricept() {
  return Mechanism(SpecFromTexts({"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P; 1_|_3"}, "general",
                                 "general", "Tricept"));
}

double DistanceToLine(const Eigen::Vector3d& x, const Axis& line) {
  return (x - line.point).cross(line.direction).norm();
}

TEST(MechanismGeometry, DisplayRealisationIsTheNumericCheckOne) {
  const Mechanism m = Tricept();
  const NumericResult numeric = CheckNumerically(m);
  const Realisation display = DisplayRealisation(m);
  EXPECT_EQ(display.seed, numeric.seed);
  const Realisation original = RealiseGeometry(m, numeric.seed);
  for (int g = 0; g < m.total_joints(); ++g) {
    EXPECT_LT((display.axes[g].direction - original.axes[g].direction).norm(), kExact);
    if (m.closure().type(g) == JointType::kRevolute) {
      EXPECT_LT(DistanceToLine(display.axes[g].point, original.axes[g]), kExact) << g;
    }
  }
  const NumericResult again = CheckRealisation(m, display);
  EXPECT_EQ(again.dof, numeric.dof);
  EXPECT_EQ(again.t, numeric.t);
  EXPECT_EQ(again.r, numeric.r);
  EXPECT_EQ(again.full_cycle, numeric.full_cycle);
}

TEST(MechanismGeometry, ResampledSeedIsFollowed) {
  // A seed whose first realisation is resampled must still match: compare
  // over several seeds so that a resample is likely among them.
  const Mechanism m(SpecFromTexts({"R||R||R||P", "R||R||R||P", "R||R||R||P"}, "coplanar",
                                  "general"));
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    NumericOptions options;
    options.seed = seed;
    EXPECT_EQ(DisplayRealisation(m, options).seed, CheckNumerically(m, options).seed) << seed;
  }
}

TEST(MechanismGeometry, SphericalJointIsOnePointAndUniversalTwo) {
  const Mechanism m = Tricept();
  const MechanismGeometry g = PlaceAt(m, DisplayRealisation(m));
  ASSERT_EQ(g.legs.size(), 4u);
  const auto& leg = g.legs[0].joints;
  EXPECT_LT((leg[3].axis.point - leg[4].axis.point).norm(), kExact);
  EXPECT_LT((leg[4].axis.point - leg[5].axis.point).norm(), kExact);
  EXPECT_GT((leg[0].axis.point - leg[1].axis.point).norm(), 1e-3);
  EXPECT_GT((leg[2].axis.point - leg[3].axis.point).norm(), 1e-3);  // the P between
  EXPECT_EQ(g.legs[0].base_attachment, leg[0].axis.point);
  EXPECT_EQ(g.legs[0].platform_attachment, leg[5].slider);
}

TEST(MechanismGeometry, JointsOfASharedCommonPointSitOnASphere) {
  const Mechanism m(SpecFromTexts({"R*R*R", "R*R*R", "R*R*R"}, "concurrent", "concurrent"));
  const Realisation display = DisplayRealisation(m);
  const MechanismGeometry g = PlaceAt(m, display);
  // The common point: where two of the lines meet (all nine pass through it).
  const Axis& a = display.axes[0];
  const Axis& b = display.axes[1];
  const Eigen::Vector3d w = a.point - b.point;
  const double c = a.direction.dot(b.direction);
  const double s = (c * b.direction.dot(w) - a.direction.dot(w)) / (1 - c * c);
  const Eigen::Vector3d centre = a.point + s * a.direction;
  for (const PlacedLeg& leg : g.legs) {
    for (const PlacedJoint& joint : leg.joints) {
      EXPECT_NEAR((joint.axis.point - centre).norm(), kDisplaySphereRadius, 1e-6);
    }
  }
}

TEST(MechanismGeometry, PrismaticSliderMovesAlongItsGuide) {
  const Mechanism m = Tricept();
  const Realisation display = DisplayRealisation(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.total_joints());
  q(m.Global(0, 2)) = 0.3;  // leg 1's P
  const MechanismGeometry moved = PlaceAt(m, display, q);
  const PlacedJoint& p = moved.legs[0].joints[2];
  EXPECT_NEAR((p.slider - p.axis.point).dot(p.axis.direction), 0.3, kExact);
  EXPECT_LT((p.slider - p.axis.point - 0.3 * p.axis.direction).norm(), kExact);
  // The joints after it are carried along; the ones before stay.
  const MechanismGeometry home = PlaceAt(m, display);
  EXPECT_LT((moved.legs[0].joints[1].axis.point - home.legs[0].joints[1].axis.point).norm(),
            kExact);
  EXPECT_LT((moved.legs[0].joints[3].axis.point - home.legs[0].joints[3].axis.point -
             0.3 * p.axis.direction).norm(),
            kExact);
}

}  // namespace
}  // namespace pocsynth::draw
