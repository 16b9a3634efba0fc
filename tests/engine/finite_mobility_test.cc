// Finite mobility (design.md section 7) on both routes: the POC route (the
// rules' realisation, second-order shortcut) and the numeric route (another
// realisation, the local dimension test only), against the issue's
// literature cases.
#include "engine/numeric/finite_mobility.h"
#include "engine/numeric/finite_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {
namespace {

struct Case {
  const char* name;
  std::vector<std::string> legs;
  const char* base;
  const char* platform;
  int dof, t, r;
  MobilityClass mobility_class;
  int instantaneous_dof, instantaneous_t, instantaneous_r;
  bool pure;
  const char* source;
};

std::vector<std::string> Copies(const std::string& chain, int count) {
  return std::vector<std::string>(count, chain);
}

const Case kCases[] = {
    // Three coplanar base joints, then a 3-R spherical group: the twist
    // spaces meet in 3 dimensions at the assembled pose, but the second-order
    // closure equations admit no motion (checked independently by
    // a numerical local dimension test on the configuration space).
    {"3 x R#R*R*R, base coplanar",
     Copies("R#R*R*R", 3),
     "coplanar",
     "general",
     0,
     0,
     0,
     MobilityClass::kShaky,
     3,
     1,
     2,
     false,
     "issue 11"},
    {"3-RPS",
     Copies("R_|_P-S", 3),
     "coplanar",
     "general",
     3,
     1,
     2,
     MobilityClass::kRegular,
     3,
     1,
     2,
     false,
     "K. H. Hunt, 'Structural kinematics of in-parallel-actuated robot-arms', "
     "ASME J. Mech. "
     "Trans. Autom. Des. 105, 1983: 1T2R with parasitic motions"},
    {"Tsai 3-UPU",
     Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3),
     "coplanar",
     "coplanar",
     3,
     3,
     0,
     MobilityClass::kRegular,
     3,
     3,
     0,
     true,
     "L.-W. Tsai, 'Kinematics of a three-dof platform with three extensible "
     "limbs', 1996: "
     "pure translation T(3)"},
    {"spherical 3-RRR",
     Copies("R*R*R", 3),
     "concurrent",
     "concurrent",
     3,
     0,
     3,
     MobilityClass::kRegular,
     3,
     0,
     3,
     true,
     "C. Gosselin, J. Angeles, spherical 3-RRR (1989): rotations about one "
     "point, SO(3)"},
    {"planar 3-RRR",
     Copies("R||R||R", 3),
     "parallel",
     "parallel",
     3,
     2,
     1,
     MobilityClass::kRegular,
     3,
     2,
     1,
     true,
     "C. Gosselin, J. Angeles (1988): planar motion, the subgroup G(u)"},
    {"Tricept",
     {"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"},
     "general",
     "general",
     3,
     1,
     2,
     MobilityClass::kRegular,
     3,
     1,
     2,
     false,
     "K.-E. Neumann, Tricept (US 4,732,525); seed paper case study: 1T2R, "
     "coupled motions"},
    // The Schoenflies motion X(u): three translations and rotations about
    // one direction, a displacement subgroup.
    {"4 x R||R||R-R||R",
     Copies("R||R||R-R||R", 4),
     "parallel",
     "general",
     4,
     3,
     1,
     MobilityClass::kRegular,
     4,
     3,
     1,
     true,
     "Q. Li, J. M. Herve, 'Type synthesis of 3T1R parallel mechanisms', 2010"},
};

class FiniteMobilityTest : public ::testing::TestWithParam<Case> {};

void ExpectCase(const Case& c, int dof, int t, int r, const FiniteMobility& m) {
  EXPECT_EQ(dof, c.dof) << c.source;
  EXPECT_EQ(t, c.t) << c.source;
  EXPECT_EQ(r, c.r) << c.source;
  EXPECT_TRUE(m.decided) << m.detail;
  EXPECT_EQ(m.mobility_class, c.mobility_class)
      << MobilityClassName(m.mobility_class);
  EXPECT_EQ(m.instantaneous_dof, c.instantaneous_dof);
  EXPECT_EQ(m.instantaneous_t, c.instantaneous_t);
  EXPECT_EQ(m.instantaneous_r, c.instantaneous_r);
  EXPECT_EQ(m.pure, c.pure);
  EXPECT_EQ(m.internal_dof, 0);
}

TEST_P(FiniteMobilityTest, PocRouteGivesTheFiniteResult) {
  const Case& c = GetParam();
  const Mechanism m(SpecFromTexts(c.legs, c.base, c.platform));
  const PocResult poc = AnalyzePoc(m);
  ExpectCase(c, poc.dof, poc.t, poc.r, poc.mobility);
}

TEST_P(FiniteMobilityTest, NumericRouteGivesTheFiniteResult) {
  const Case& c = GetParam();
  const Mechanism m(SpecFromTexts(c.legs, c.base, c.platform));
  const NumericResult numeric = CheckNumerically(m);
  ASSERT_EQ(numeric.status, NumericStatus::kOk) << numeric.detail;
  EXPECT_EQ(numeric.finite.method, FiniteMethod::kLocalDimension);
  ExpectCase(c, numeric.dof, numeric.t, numeric.r, numeric.finite);
}

TEST_P(FiniteMobilityTest, NumericRouteIsSeedIndependent) {
  const Case& c = GetParam();
  const Mechanism m(SpecFromTexts(c.legs, c.base, c.platform));
  for (const std::uint64_t seed : {11u, 12u}) {
    NumericOptions options;
    options.seed = seed;
    options.random_base_frame = true;
    const NumericResult numeric = CheckNumerically(m, options);
    ASSERT_EQ(numeric.status, NumericStatus::kOk) << numeric.detail;
    EXPECT_EQ(numeric.dof, c.dof);
    EXPECT_EQ(numeric.finite.mobility_class, c.mobility_class);
    EXPECT_EQ(numeric.finite.pure, c.pure);
  }
}

INSTANTIATE_TEST_SUITE_P(Literature,
                         FiniteMobilityTest,
                         ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           std::string name;
                           for (const char ch : std::string(info.param.name)) {
                             name +=
                                 std::isalnum(static_cast<unsigned char>(ch))
                                     ? ch
                                     : '_';
                           }
                           return name;
                         });

TEST(FiniteMobility, ShakyRigidIsDecidedAtSecondOrderOnThePocRoute) {
  // The POC route does not need the sampled test for the rigid structure:
  // no kernel direction extends to second order.
  const Mechanism m(SpecFromTexts(Copies("R#R*R*R", 3), "coplanar", "general"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.mobility.method, FiniteMethod::kSecondOrderRigid);
  EXPECT_EQ(poc.label, "0");
}

TEST(FiniteMobility, OverconstrainedRegularMotionsPassTheSecondOrderTest) {
  // The planar 3-RRR is overconstrained at first order (6 of 12 closure rows
  // redundant) and moves: every kernel direction extends.
  const Mechanism m(
      SpecFromTexts(Copies("R||R||R", 3), "parallel", "parallel"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_GT(poc.overconstraints, 0);
  EXPECT_EQ(poc.mobility.method, FiniteMethod::kSecondOrder);
}

TEST(FiniteMobility, AVanishingSecondOrderWithoutAMotionIsNotCalledRegular) {
  // A catalogue mechanism of platform-orientation legs: its
  // closure kernel has one direction, every second-order form vanishes, yet
  // no motion leaves q0. The independent computation is the continuation of
  // SampleFiniteMotion (steps of 1e-3 along the kernel, continued), which
  // does not get away from q0 on these realisations; before the tangent
  // step test the shortcut called each of them regular with DOF 1.
  const Mechanism m(SpecFromTexts(Copies("C-U; 1*3; 1_|_4", 3), "concurrent", "coplanar"));
  for (const std::uint64_t seed : {2u, 3u, 4u}) {
    const Realisation geometry = RealiseGeometry(m, seed);
    const MotionPath path = SampleFiniteMotion(m, geometry, 20, 1e-3, 9);
    double farthest = 0.0;
    for (const auto& joints : path.joints) {
      double norm = 0.0;
      for (const double q : joints) norm += q * q;
      farthest = std::max(farthest, std::sqrt(norm));
    }
    EXPECT_LT(farthest, 5e-3) << "seed " << seed << ": the continuation moved";
    const FiniteMobility finite = AnalyseFiniteMobility(m, geometry, FiniteOptions{});
    EXPECT_NE(finite.method, FiniteMethod::kSecondOrder) << "seed " << seed;
    EXPECT_FALSE(finite.decided && finite.dof > 0 &&
                 finite.mobility_class == MobilityClass::kRegular)
        << "seed " << seed << ": " << finite.detail;
  }
}

TEST(FiniteMobility, WithoutOverconstraintsTheClosureHasFullRowRank) {
  const Mechanism m(SpecFromTexts(Copies("U-P-S", 6), "general", "general"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.overconstraints, 0);
  EXPECT_EQ(poc.mobility.method, FiniteMethod::kFullRank);
  EXPECT_EQ(poc.mobility.mobility_class, MobilityClass::kRegular);
  EXPECT_TRUE(poc.mobility.pure);  // SE(3) itself
}

TEST(FiniteMobility, InternalMotionsAreCountedApart) {
  // An S-S leg turns about the line through its two centres with the
  // platform held still (6 joints, twist rank 5), and keeps one distance:
  // six of them fix the platform (the six distances of a Stewart platform
  // without its prismatic joints) and spin with 6 internal DOF.
  const Mechanism m(SpecFromTexts(Copies("S-S", 6), "general", "general"));
  const NumericResult numeric = CheckNumerically(m);
  ASSERT_EQ(numeric.status, NumericStatus::kOk) << numeric.detail;
  EXPECT_EQ(numeric.dof, 6);
  EXPECT_EQ(numeric.t + numeric.r, 0);
  EXPECT_EQ(numeric.finite.internal_dof, 6);
  EXPECT_FALSE(numeric.finite.pure);  // the platform does not move
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.dof, 6);
  EXPECT_EQ(poc.label, "0");
  EXPECT_EQ(poc.mobility.internal_dof, 6);
}

// Where the configuration space branches at q0 and only one branch keeps the
// declared relations, both routes follow that operation mode and say the
// mechanism can leave it. Expected values by hand: in 3 x R#P_|_P-P-R with a
// coplanar base every P2 and P3 lies in the base plane (one coplanar class
// with the three R1), and turning R1 tilts P2 out of it; with R1 held each
// leg is P-P-P-R, three translations (P4 is not in the plane) and a turn
// about R5 || P3, and the three R5 directions, in the plane but not
// parallel, admit no common rotation: 3T, a translation group (pure).
TEST(FiniteMobility, BothRoutesFollowTheOperationModeOfTheDeclaredRelations) {
  const Mechanism m(
      SpecFromTexts(Copies("R#P_|_P-P-R; 1#3; 2_|_4; 3||5", 3), "coplanar", "general"));
  const PocResult poc = AnalyzePoc(m);
  const NumericResult numeric = CheckNumerically(m);
  ASSERT_EQ(numeric.status, NumericStatus::kOk) << numeric.detail;
  for (const FiniteMobility* mobility : {&poc.mobility, &numeric.finite}) {
    EXPECT_TRUE(mobility->decided) << mobility->detail;
    EXPECT_TRUE(mobility->keeps_relations);
    EXPECT_TRUE(mobility->leaves_mode) << mobility->detail;
    EXPECT_NE(mobility->detail.find("do not lie in one plane"), std::string::npos)
        << mobility->detail;
    EXPECT_TRUE(mobility->pure);
    EXPECT_EQ(mobility->instantaneous_dof, 5);
  }
  EXPECT_EQ(poc.dof, 3);
  EXPECT_EQ(poc.label, "3T");
  EXPECT_EQ(numeric.dof, 3);
  EXPECT_EQ(numeric.label, "3T");
  EXPECT_TRUE(EnginesAgree(poc, numeric));
}

TEST(FiniteMobility, ADeclaredTopologyThatNoMotionKeepsIsRigidAndSaysSo) {
  // R4 and R5 of every leg lie in the platform plane (one coplanar class: R5
  // by the preset, R4 by R4#R5), and a leg's R4 turns out of that plane when
  // its R5 turns. Keeping the plane locks every R5: 12 joints left against
  // two loops of 6 equations, no motion (by the count; both routes agree).
  // The closure alone moves (3 DOF, 3R): stated apart, and the row is no type.
  const Mechanism m(SpecFromTexts(Copies("R*R_|_P||R#R; 1*4; 1_|_5", 3), "concurrent",
                                  "coplanar"));
  const PocResult poc = AnalyzePoc(m);
  const NumericResult numeric = CheckNumerically(m);
  for (const FiniteMobility* mobility : {&poc.mobility, &numeric.finite}) {
    EXPECT_TRUE(mobility->decided) << mobility->detail;
    EXPECT_EQ(mobility->dof, 0);
    EXPECT_FALSE(mobility->keeps_relations);
    EXPECT_FALSE(mobility->leaves_mode);
    ASSERT_TRUE(mobility->without_relations.has_value());
    EXPECT_EQ(mobility->without_relations->dof, 3);
    EXPECT_NE(mobility->detail.find("do not lie in one plane"), std::string::npos)
        << mobility->detail;
  }
  EXPECT_TRUE(EnginesAgree(poc, numeric));
  // A regular configuration whose motion keeps its relations has nothing to
  // leave and no other motion (3-RPS).
  const Mechanism rps(SpecFromTexts(Copies("R_|_P-S", 3), "coplanar", "general"));
  const PocResult rps_poc = AnalyzePoc(rps);
  EXPECT_FALSE(rps_poc.mobility.leaves_mode);
  EXPECT_FALSE(rps_poc.mobility.without_relations.has_value());
}

// Pure only where a displacement subgroup has the figures (Hervé's list): a
// subgroup's rotations are a subgroup of SO(3) (dimension 0, 1 or 3), and
// with all of SO(3) its translations are none or all three.
TEST(FiniteMobility, PureOnlyForTheFiguresOfADisplacementSubgroup) {
  const std::set<std::pair<int, int>> subgroups = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 1},
                                                   {1, 1}, {2, 1}, {3, 1}, {0, 3}, {3, 3}};
  for (int t = 0; t <= 3; ++t) {
    for (int r = 0; r <= 3; ++r) {
      EXPECT_EQ(CanBeSubgroup(t, r), subgroups.count({t, r}) == 1) << t << "T" << r << "R";
    }
  }
  // The row that printed a pure 1T2R (a closure's first-order 1T2R with the
  // pure flag of the motion that keeps its relations): its declared topology
  // turns about one axis, 1R, a subgroup.
  const Mechanism m(SpecFromTexts(Copies("R_|_P_|_R*R#R; 1||5", 3), "parallel", "concurrent"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.label, "1R");
  EXPECT_TRUE(poc.mobility.pure);
  ASSERT_TRUE(poc.mobility.without_relations.has_value());
  EXPECT_EQ(poc.mobility.without_relations->t, 1);
  EXPECT_EQ(poc.mobility.without_relations->r, 2);
}

TEST(FiniteMotion, PathsFollowTheMotionAndKeepTheClosure) {
  // The planar 3-RRR moves in its plane: every pose keeps the nine axes
  // parallel; the rigid structure gives the reference pose alone.
  const Mechanism planar(SpecFromTexts(Copies("R||R||R", 3), "parallel", "parallel"));
  const Realisation geometry = RealiseGeometry(planar, 5);
  const MotionPath path = SampleFiniteMotion(planar, geometry, 8, 0.05, 9);
  ASSERT_TRUE(path.moved) << path.detail;
  EXPECT_EQ(path.axes.size(), 9u);
  for (const auto& axes : path.axes) {
    EXPECT_EQ(FindViolatedRelation(planar.closure(), axes, 1e-7), "");
  }
  const Mechanism rigid(SpecFromTexts(Copies("R#R*R*R", 3), "coplanar", "general"));
  const MotionPath still = SampleFiniteMotion(rigid, RealiseGeometry(rigid, 5), 8, 0.05, 9);
  EXPECT_FALSE(still.moved);
  EXPECT_EQ(still.axes.size(), 1u);
}

}  // namespace
}  // namespace pocsynth::engine
