// The presentation realisation (engine/realisation/presentation_realisation.h)
// on the literature mechanisms that issue 26 names: equal legs turned copies
// of each other about z at equal angles, base attachments on the base circle,
// the platform above the base, every relation of the closure held and none
// added, and the generic realisation's DOF, t and r.
#include "engine/realisation/presentation_realisation.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "engine/analysis/mechanism_analysis.h"
#include "engine/analysis/shown_geometry.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::engine {
namespace {

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

// Angle of a point about z, in [0, 2 pi).
double AngleOf(const Eigen::Vector3d& p) {
  const double a = std::atan2(p.y(), p.x());
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

struct Case {
  const char* file;
  int symmetric_legs;  ///< the equal legs turned about z (the Tricept's UP stands on the axis)
};

class Presentation : public ::testing::TestWithParam<Case> {};

TEST_P(Presentation, EqualLegsAreTurnedCopiesAtEqualAngles) {
  const Mechanism m(ReadMechanismFile(kExamples + "/" + GetParam().file));
  std::string why;
  const std::optional<Realisation> shown = TryRealisePresentation(m, &why);
  ASSERT_TRUE(shown.has_value()) << why;
  const int k = GetParam().symmetric_legs;
  const double step = 2.0 * M_PI / k;
  for (int leg = 1; leg < k; ++leg) {
    // Leg `leg` is leg 1 turned by leg * step about z, joint by joint.
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(leg * step, Eigen::Vector3d::UnitZ()).matrix();
    for (int j = 0; j < m.joint_count(0); ++j) {
      const Axis& first = shown->axes[m.Global(0, j)];
      const Axis& here = shown->axes[m.Global(leg, j)];
      EXPECT_LT((turn * first.direction).cross(here.direction).norm(), 1e-9)
          << "L" << leg + 1 << ".J" << j + 1;
      if (m.closure().type(m.Global(0, j)) == JointType::kRevolute) {
        EXPECT_LT((turn * first.point - here.point).norm(), 1e-9) << "L" << leg + 1 << ".J" << j + 1;
      }
    }
  }
  // The base attachments (first joints' points) on the base circle at equal
  // angles, starting at angle 0.
  for (int leg = 0; leg < k; ++leg) {
    const Eigen::Vector3d& base = shown->axes[m.Global(leg, 0)].point;
    EXPECT_NEAR(std::hypot(base.x(), base.y()), kPresentationBaseRadius, 1e-9) << leg;
    EXPECT_NEAR(base.z(), 0.0, 1e-9) << leg;
    EXPECT_NEAR(std::remainder(AngleOf(base) - leg * step, 2.0 * M_PI), 0.0, 1e-9) << leg;
  }
}

TEST_P(Presentation, PlatformIsAboveTheBaseAndSmaller) {
  const Mechanism m(ReadMechanismFile(kExamples + "/" + GetParam().file));
  const std::optional<Realisation> shown = TryRealisePresentation(m);
  ASSERT_TRUE(shown.has_value());
  for (int leg = 0; leg < GetParam().symmetric_legs; ++leg) {
    const int last = m.Global(leg, m.joint_count(leg) - 1);
    if (m.closure().type(last) != JointType::kRevolute) continue;  // a P has no point
    const Eigen::Vector3d& top = shown->axes[last].point;
    const Eigen::Vector3d& bottom = shown->axes[m.Global(leg, 0)].point;
    EXPECT_GT(top.z() - bottom.z(), 0.5 * kPresentationHeight) << leg;
    EXPECT_LT(std::hypot(top.x(), top.y()), std::hypot(bottom.x(), bottom.y())) << leg;
  }
}

TEST_P(Presentation, HoldsEveryRelationAndAddsNone) {
  const Mechanism m(ReadMechanismFile(kExamples + "/" + GetParam().file));
  const std::optional<Realisation> shown = TryRealisePresentation(m);
  ASSERT_TRUE(shown.has_value());
  EXPECT_EQ(FindViolatedRelation(m.closure(), shown->axes, kRealisationTolerance), "");
  EXPECT_EQ(FindUnimpliedRelation(m.closure(), *shown), "");
}

TEST_P(Presentation, MovesAsTheGenericRealisation) {
  const Mechanism m(ReadMechanismFile(kExamples + "/" + GetParam().file));
  const std::optional<Realisation> shown = TryRealisePresentation(m);
  ASSERT_TRUE(shown.has_value());
  // The full check (with its walk) on the layout against the POC route's
  // result on its own generic realisation.
  const NumericResult laid = CheckRealisation(m, *shown);
  AnalysisOptions options;
  options.numeric_check = RunWhen::kNever;
  options.actuation = RunWhen::kNever;
  options.degeneracy = RunWhen::kNever;
  const PocResult poc = AnalyseMechanism(m, options).poc;
  EXPECT_EQ(laid.status, NumericStatus::kOk) << laid.detail;
  EXPECT_EQ(laid.dof, poc.dof);
  EXPECT_EQ(laid.t, poc.t);
  EXPECT_EQ(laid.r, poc.r);
  EXPECT_TRUE(laid.full_cycle) << laid.detail;
  // And so the pictures show it.
  EXPECT_TRUE(ChooseGeometry(m, GeometryChoice::kPresentation).presentation);
}

INSTANTIATE_TEST_SUITE_P(Literature, Presentation,
                         ::testing::Values(Case{"tsai-3-upu-translational.json", 3},
                                           Case{"3-rps-hunt.json", 3},
                                           Case{"tricept-3-ups-up.json", 3},
                                           Case{"planar-3-rrr.json", 3}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(PresentationStations, TriceptsOddLegStandsOnTheAxisAndExechonsInTheGap) {
  const Mechanism tricept(ReadMechanismFile(kExamples + "/tricept-3-ups-up.json"));
  const std::vector<LegStation> t = LegStations(tricept);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_TRUE(t[3].central);
  EXPECT_LT(t[3].base.norm(), 1e-12);
  EXPECT_EQ(t[0].group, t[2].group);
  EXPECT_NE(t[0].group, t[3].group);
  const Mechanism exechon(ReadMechanismFile(kExamples + "/exechon-2-upr-spr.json"));
  const std::vector<LegStation> e = LegStations(exechon);
  ASSERT_EQ(e.size(), 3u);
  // The two UPR legs opposite each other, the SPR leg between them.
  EXPECT_NEAR(std::remainder(e[1].angle - e[0].angle, 2.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(e[2].angle, M_PI / 2.0, 1e-12);
}

TEST(PresentationChoice, FallsBackToTheGenericRealisationAndSaysWhy) {
  // The 3-PRS's R axes, horizontal and at one height in every leg turned
  // copy, all meet: a relation no declaration states.
  const Mechanism m(ReadMechanismFile(kExamples + "/3-prs-vertical-guides.json"));
  const ShownGeometry shown = ChooseGeometry(m, GeometryChoice::kPresentation);
  EXPECT_FALSE(shown.presentation);
  EXPECT_NE(shown.fallback.find("no textbook layout keeps the relations (L1.J2 and L2.J2 intersect"),
            std::string::npos)
      << shown.fallback;
  const ShownGeometry generic = ChooseGeometry(m, GeometryChoice::kGeneric);
  EXPECT_EQ(generic.realisation.seed, shown.realisation.seed);
  EXPECT_TRUE(generic.fallback.empty());
}

TEST(PresentationChoice, TwoOppositeLegsKeepTheirPlane) {
  // The planar four-bar: two RR legs opposite each other, every axis
  // parallel: along the tangent, so that the four-bar stands in the
  // vertical plane through both legs, base pivots below the coupler's.
  const Mechanism m(ReadMechanismFile(kExamples + "/planar-four-bar.json"));
  const ShownGeometry shown = ChooseGeometry(m, GeometryChoice::kPresentation);
  ASSERT_TRUE(shown.presentation) << shown.fallback;
  for (int g = 0; g < m.total_joints(); ++g) {
    EXPECT_LT(std::abs(shown.realisation.axes[g].direction.x()), 1e-12) << g;
    EXPECT_LT(std::abs(shown.realisation.axes[g].direction.z()), 1e-12) << g;
  }
}

}  // namespace
}  // namespace pocsynth::engine
