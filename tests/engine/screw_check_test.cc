// The numeric screw check against published mobility results, its geometric
// realisation, and its invariances (seed, leg order, base frame).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"
#include "engine/realisation/geometric_realisation.h"

// Suite names start with screw_check so that `ctest -R screw` selects them
// (ctest matches the discovered gtest names, case-sensitively).

namespace pocsynth::engine {
namespace {

MechanismSpec FromChains(const std::vector<std::string>& chains, const std::string& base,
                         const std::string& platform) {
  return SpecFromTexts(chains, base, platform);
}

std::vector<std::string> Copies(const std::string& chain, int count) {
  return std::vector<std::string>(count, chain);
}

struct Reference {
  std::string name;
  std::vector<std::string> legs;
  std::string base;
  std::string platform;
  int dof;
  int t;
  int r;
  std::string source;
};

void PrintTo(const Reference& reference, std::ostream* os) { *os << reference.name; }

// Published results: the seed paper's case studies (3-RRC, Tricept), the
// design card's derived-translation examples (3-RRR general / spherical), and
// textbook mechanisms (planar 3-RRR, Gough-Stewart 6-UPS, Hunt's 3-RPS,
// Tsai's 3-UPU).
const std::vector<Reference>& References() {
  static const std::vector<Reference> references = {
      {"ThreeRrc", Copies("R||R||R||P", 3), "coplanar", "coplanar", 3, 3, 0,
       "seed paper, 3-RRC case study: F = 12 - (5 + 4) = 3, 3T"},
      {"Tricept", {"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general", 3, 1, 2,
       "seed paper, Tricept case study: F = 21 - 18 = 3, 1T2R"},
      {"ThreeRrrGeneral", Copies("R-R-R", 3), "general", "general", 0, 0, 0,
       "design.md section 3: general R-R-R legs, DOF 0"},
      {"ThreeRrrSpherical", Copies("R*R*R", 3), "concurrent", "concurrent", 3, 0, 3,
       "design.md section 3: nine axes through one point, spherical PM, 3R"},
      {"PlanarThreeRrr", Copies("R||R||R", 3), "parallel", "parallel", 3, 2, 1,
       "planar 3-RRR: 2T1R"},
      {"GoughStewart", Copies("U-P-S", 6), "general", "general", 6, 3, 3, "6-UPS: 6 DOF"},
      {"ThreeRps", Copies("R_|_P-S", 3), "coplanar", "general", 3, 1, 2,
       "Hunt's 3-RPS: 3 DOF, 1T2R"},
      {"TsaiThreeUpu", Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3), "coplanar", "coplanar", 3, 3, 0,
       "Tsai's 3-UPU: translational, 3T"},
      {"SingleLegRpr", {"R-P-R"}, "general", "general", 3, 1, 2,
       "a single leg has DOF = its joint count"},
  };
  return references;
}

class PublishedMechanism : public ::testing::TestWithParam<Reference> {};

TEST_P(PublishedMechanism, DofAndMotionType) {
  const Reference& ref = GetParam();
  const Mechanism m(FromChains(ref.legs, ref.base, ref.platform));
  const NumericResult result = CheckNumerically(m);
  ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
  EXPECT_EQ(result.dof, ref.dof) << ref.source;
  EXPECT_EQ(result.t, ref.t) << ref.source;
  EXPECT_EQ(result.r, ref.r) << ref.source;
  EXPECT_EQ(result.label, MotionLabel(ref.t, ref.r));
  EXPECT_TRUE(result.full_cycle) << result.detail;
  EXPECT_EQ(result.poses_walked, ref.dof == 0 ? 0 : NumericOptions{}.walk_poses);
  EXPECT_GT(result.min_gap, 1e8);
  EXPECT_EQ(static_cast<int>(result.leg_ranks.size()), m.leg_count());
  EXPECT_EQ(static_cast<int>(result.loops.size()), m.leg_count() - 1);
}

// eq. (5) with eq. (6): sum f - sum xi_Lj is F, an identity of linear algebra.
TEST_P(PublishedMechanism, DofEqualsJointsMinusLoopEquations) {
  const Reference& ref = GetParam();
  const Mechanism m(FromChains(ref.legs, ref.base, ref.platform));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    NumericOptions options;
    options.seed = seed;
    options.full_cycle = false;
    const NumericResult result = CheckNumerically(m, options);
    ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
    int xi = 0;
    for (int x : result.loops) xi += x;
    EXPECT_EQ(result.dof, m.total_joints() - xi);
  }
}

TEST_P(PublishedMechanism, InvariantUnderSeed) {
  const Reference& ref = GetParam();
  const Mechanism m(FromChains(ref.legs, ref.base, ref.platform));
  for (std::uint64_t seed = 100; seed < 110; ++seed) {
    NumericOptions options;
    options.seed = seed;
    options.full_cycle = seed % 3 == 0;  // keep the test quick
    const NumericResult result = CheckNumerically(m, options);
    ASSERT_EQ(result.status, NumericStatus::kOk) << "seed " << seed << ": " << result.detail;
    EXPECT_EQ(result.dof, ref.dof) << "seed " << seed;
    EXPECT_EQ(result.t, ref.t) << "seed " << seed;
    EXPECT_EQ(result.r, ref.r) << "seed " << seed;
    if (options.full_cycle) {
      EXPECT_TRUE(result.full_cycle) << result.detail;
    }
  }
}

TEST_P(PublishedMechanism, InvariantUnderBaseFrame) {
  const Reference& ref = GetParam();
  const Mechanism m(FromChains(ref.legs, ref.base, ref.platform));
  for (std::uint64_t seed = 200; seed < 205; ++seed) {
    NumericOptions options;
    options.seed = seed;
    options.random_base_frame = true;
    const NumericResult result = CheckNumerically(m, options);
    ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
    EXPECT_EQ(result.dof, ref.dof);
    EXPECT_EQ(result.t, ref.t);
    EXPECT_EQ(result.r, ref.r);
    EXPECT_TRUE(result.full_cycle) << result.detail;
  }
}

TEST_P(PublishedMechanism, InvariantUnderLegOrder) {
  const Reference& ref = GetParam();
  std::vector<std::string> reversed(ref.legs.rbegin(), ref.legs.rend());
  std::vector<std::string> rotated = ref.legs;
  std::rotate(rotated.begin(), rotated.begin() + 1, rotated.end());
  for (const auto& legs : {reversed, rotated}) {
    const Mechanism m(FromChains(legs, ref.base, ref.platform));
    const NumericResult result = CheckNumerically(m);
    ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
    EXPECT_EQ(result.dof, ref.dof);
    EXPECT_EQ(result.t, ref.t);
    EXPECT_EQ(result.r, ref.r);
    EXPECT_TRUE(result.full_cycle) << result.detail;
    int xi = 0;
    for (int x : result.loops) xi += x;
    EXPECT_EQ(result.dof, m.total_joints() - xi);
  }
}

INSTANTIATE_TEST_SUITE_P(screw_check, PublishedMechanism, ::testing::ValuesIn(References()),
                         [](const auto& info) { return info.param.name; });

TEST(screw_check, PaperLoopEquationsOfThreeRrc) {
  // Paper: xi_L1 = 5, xi_L2 = 4; each leg spans 3T plus one rotation.
  const Mechanism m(FromChains(Copies("R||R||R||P", 3), "coplanar", "coplanar"));
  const NumericResult result = CheckNumerically(m);
  EXPECT_EQ(result.loops, (std::vector<int>{5, 4}));
  EXPECT_EQ(result.leg_ranks, (std::vector<int>{4, 4, 4}));
}

TEST(screw_check, PaperLoopEquationsOfTricept) {
  // Paper: F = 21 - (6 + 6 + 6).
  const Mechanism m(FromChains({"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general"));
  const NumericResult result = CheckNumerically(m);
  EXPECT_EQ(result.loops, (std::vector<int>{6, 6, 6}));
  EXPECT_EQ(result.leg_ranks, (std::vector<int>{6, 6, 6, 3}));
}

TEST(screw_check, Reproducible) {
  const Mechanism m(FromChains(Copies("U-P-S", 3), "general", "general"));
  NumericOptions options;
  options.seed = 42;
  const NumericResult a = CheckNumerically(m, options);
  const NumericResult b = CheckNumerically(m, options);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.min_gap, b.min_gap);
  EXPECT_EQ(a.detail, b.detail);
  const Realisation ra = RealiseGeometry(m, 42);
  const Realisation rb = RealiseGeometry(m, 42);
  for (int j = 0; j < m.total_joints(); ++j) {
    EXPECT_EQ(ra.axes[j].direction, rb.axes[j].direction);
    EXPECT_EQ(ra.axes[j].point, rb.axes[j].point);
  }
}

// ------------------------------------------------------------ realisation

// Checks every pair of axes against the closure independently of
// FindViolatedRelation / FindUnimpliedRelation.
void ExpectRealises(const Mechanism& m, const Realisation& g, const std::string& what) {
  const Closure& c = m.closure();
  constexpr double kExact = 1e-9;
  constexpr double kApart = 1e-5;
  for (int a = 0; a < c.size(); ++a) {
    EXPECT_NEAR(g.axes[a].direction.norm(), 1.0, kExact) << what;
    for (int b = a + 1; b < c.size(); ++b) {
      const auto& u = g.axes[a].direction;
      const auto& v = g.axes[b].direction;
      const std::string pair = what + ": " + c.name(a) + ", " + c.name(b);
      if (c.Parallel(a, b)) {
        EXPECT_LT(u.cross(v).norm(), kExact) << pair;
      } else {
        EXPECT_GT(u.cross(v).norm(), kApart) << pair;
      }
      if (c.Perpendicular(a, b)) {
        EXPECT_LT(std::abs(u.dot(v)), kExact) << pair;
      } else if (!c.Parallel(a, b)) {
        EXPECT_GT(std::abs(u.dot(v)), kApart) << pair;
      }
      const bool both_revolute =
          c.type(a) == JointType::kRevolute && c.type(b) == JointType::kRevolute;
      if (!both_revolute) continue;
      const double distance = LineDistance(g.axes[a], g.axes[b]);
      if (c.Coaxial(a, b) || c.CommonPoint(a, b) ||
          (c.Coplanar(a, b) && !c.Parallel(a, b))) {
        EXPECT_LT(distance, kExact) << pair;
      } else {
        EXPECT_GT(distance, kApart) << pair;
      }
    }
  }
  // Classes as a whole: one point per common-point class, one plane per
  // coplanar class (normal orthogonal to every member direction, revolute
  // members at one offset).
  for (int a = 0; a < c.size(); ++a) {
    if (c.PlaneClass(a) < 0) continue;
    const Eigen::Vector3d n = g.node_direction[c.PlaneNormalNode(c.PlaneClass(a))];
    EXPECT_LT(std::abs(n.dot(g.axes[a].direction)), kExact) << what << ": plane of " << c.name(a);
    for (int b = 0; b < c.size(); ++b) {
      if (c.PlaneClass(b) != c.PlaneClass(a) || c.type(a) != JointType::kRevolute ||
          c.type(b) != JointType::kRevolute) {
        continue;
      }
      EXPECT_LT(std::abs(n.dot(g.axes[a].point - g.axes[b].point)), kExact)
          << what << ": plane of " << c.name(a) << ", " << c.name(b);
    }
  }
  for (int a = 0; a < c.size(); ++a) {
    if (c.PointClass(a) < 0) continue;
    for (int b = 0; b < c.size(); ++b) {
      for (int d = 0; d < c.size(); ++d) {
        if (c.PointClass(b) != c.PointClass(a) || c.PointClass(d) != c.PointClass(a)) continue;
        if (c.Parallel(a, b)) continue;
        // The meeting point of a and b lies on d.
        const Eigen::Vector3d x = g.axes[a].point;  // a's point is the class point
        EXPECT_LT((x - g.axes[d].point).cross(g.axes[d].direction).norm(), kExact)
            << what << ": common point of " << c.name(a) << ", " << c.name(d);
      }
    }
  }
}

TEST(screw_check_realisation, SatisfiesEveryRelationAndNoOther) {
  struct Case {
    std::vector<std::string> legs;
    std::string base;
    std::string platform;
  };
  const std::vector<Case> cases = {
      {{"R||R||R||P"}, "general", "general"},
      {Copies("R||R||R||P", 3), "coplanar", "coplanar"},
      {Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3), "coplanar", "coplanar"},
      {{"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general"},
      {Copies("R*R*R", 3), "concurrent", "concurrent"},
      {Copies("R_|_P-S", 3), "coplanar", "general"},
      {{"R*R*R; 1_|_2; 2_|_3; 1_|_3"}, "general", "general"},
      {{"R_|_R_|_R; 1_|_3"}, "general", "general"},
      {{"R||C-R#R#R"}, "general", "general"},
      {{"R#R#P-R*R"}, "general", "general"},
      {{"R||R-R/R-C"}, "general", "general"},
      {Copies("P-R#R#R", 3), "orthogonal", "coplanar"},
      {Copies("R||R||R", 3), "parallel", "parallel"},
      {Copies("R-R||R*R*R", 4), "coplanar", "concurrent"},
  };
  for (const Case& c : cases) {
    const Mechanism m(FromChains(c.legs, c.base, c.platform));
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Realisation g = RealiseGeometry(m, seed);
      const std::string what = c.legs[0] + " (" + c.base + "/" + c.platform + ") seed " +
                               std::to_string(seed);
      ASSERT_TRUE(g.generic) << what << ": " << g.non_generic;
      EXPECT_EQ(FindViolatedRelation(m.closure(), g.axes, kRealisationTolerance), "") << what;
      EXPECT_EQ(FindUnimpliedRelation(m.closure(), g), "") << what;
      ExpectRealises(m, g, what);
      ExpectRealises(m, Transformed(g, RandomRigidMotion(seed)), what + " moved");
      for (const Axis& axis : g.axes) EXPECT_LT(axis.point.cwiseAbs().maxCoeff(), 2.0) << what;
    }
  }
}

TEST(screw_check_realisation, UniversalJointAxesAreSkew) {
  // mechanism-format.md: a U is R_|_R without a common point.
  const Mechanism m(FromChains({"U-P-S"}, "general", "general"));
  const Realisation g = RealiseGeometry(m, 7);
  EXPECT_GT(LineDistance(g.axes[0], g.axes[1]), kGenericDistance);
  EXPECT_LT(std::abs(g.axes[0].direction.dot(g.axes[1].direction)), 1e-12);
}

TEST(screw_check_realisation, ViolationIsReported) {
  const Mechanism m(FromChains(Copies("R||R||R||P", 3), "coplanar", "coplanar"));
  Realisation g = RealiseGeometry(m, 3);
  g.axes[1].direction = (g.axes[1].direction + Eigen::Vector3d(0, 0, 1e-3)).normalized();
  EXPECT_NE(FindViolatedRelation(m.closure(), g.axes, kRealisationTolerance), "");
  g = RealiseGeometry(m, 3);
  g.axes[0].point += 1e-3 * g.axes[0].direction.unitOrthogonal();
  EXPECT_NE(FindViolatedRelation(m.closure(), g.axes, kRealisationTolerance), "");
}

// ------------------------------------------------------------ outcomes

// A relation between non-neighbours that the leg's own motion breaks is
// topology (design.md section 7): the numeric route follows the motion that
// keeps it and states the closure's own motion apart. Expected values by hand.
TEST(screw_check, LostRelationIsKeptByTheDeclaredTopology) {
  // R1 || R3 across R2, which is parallel to neither: R3 stays parallel to R1
  // only while R2 does not turn. Keeping it, R1 and R3 turn about parallel
  // lines: 2 DOF, one rotation and one translation (1T1R); the closure alone
  // moves all three joints, 1T2R at the reference pose.
  const Mechanism m(FromChains({"R-R-R; 1||3"}, "general", "general"));
  const NumericResult result = CheckNumerically(m);
  ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
  EXPECT_EQ(result.dof, 2);
  EXPECT_EQ(result.label, "1T1R");
  EXPECT_TRUE(result.finite.leaves_mode);
  ASSERT_TRUE(result.finite.without_relations.has_value());
  EXPECT_EQ(result.finite.without_relations->dof, 3);
  EXPECT_EQ(result.finite.without_relations->t, 1);
  EXPECT_EQ(result.finite.without_relations->r, 2);
  EXPECT_NE(result.finite.detail.find("L1.J1 and L1.J3 are not parallel"), std::string::npos)
      << result.finite.detail;
  // The local dimension test followed the kept relations: nothing lost.
  EXPECT_TRUE(result.full_cycle);
}

TEST(screw_check, LostRelationIsFoundWhenTheMotionTypeStays) {
  // A 6R leg spans every twist at the reference pose, so only the
  // declared-relation check (design.md lesson (a)) can see R1 || R3 go.
  // Keeping it locks R2: R1, R3 (parallel) and three generic axes, five
  // twists with three rotation directions: 2T3R, 5 DOF.
  const Mechanism m(FromChains({"R-R-R-R-R-R; 1||3"}, "general", "general"));
  const NumericResult result = CheckNumerically(m);
  ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
  EXPECT_EQ(result.dof, 5);
  EXPECT_EQ(result.label, "2T3R");
  ASSERT_TRUE(result.finite.without_relations.has_value());
  EXPECT_EQ(result.finite.without_relations->dof, 6);
}

TEST(screw_check, RelationLostInsideAMechanismIsKeptByTheDeclaredTopology) {
  // With a 6R leg beside it, the platform moves as the R-R-R; 1||3 leg
  // keeping R1 || R3 (2 DOF, 1T1R): 9 joints, 6 closure equations and one
  // relation leave 2; without the relation the closure has 3.
  const Mechanism m(FromChains({"R-R-R; 1||3", "R-R-R-R-R-R"}, "general", "general"));
  const NumericResult result = CheckNumerically(m);
  ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
  EXPECT_EQ(result.dof, 2);
  EXPECT_EQ(result.label, "1T1R");
  ASSERT_TRUE(result.finite.without_relations.has_value());
  EXPECT_EQ(result.finite.without_relations->dof, 3);
  EXPECT_EQ(result.finite.internal_dof, 0);
}

TEST(screw_check, InstantaneousMobilityIsRigidAndShaky) {
  // Two R#R legs with base and platform coplanar: four revolute axes in one
  // plane, a spatial 4R loop at a singular pose. Lines in a plane span a
  // 3-dimensional twist space, so the closure Jacobian shows DOF 4 - 3 = 1,
  // but a spatial 4R of this kind has no finite motion: the finite result is
  // rigid, the first-order one a shaky 1 DOF.
  const Mechanism m(FromChains({"R#R", "R#R"}, "coplanar", "coplanar"));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    NumericOptions options;
    options.seed = seed;
    const NumericResult result = CheckNumerically(m, options);
    ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
    EXPECT_EQ(result.dof, 0);
    EXPECT_EQ(result.finite.instantaneous_dof, 1);
    EXPECT_EQ(result.finite.mobility_class, MobilityClass::kShaky);
    EXPECT_EQ(result.finite.method, FiniteMethod::kLocalDimension);
    EXPECT_TRUE(result.full_cycle);  // no motion to follow
  }
}

TEST(screw_check, FourBarIsFullCycle) {
  // The same two legs with all four axes parallel: the planar four-bar.
  const Mechanism m(FromChains({"R||R", "R||R"}, "parallel", "parallel"));
  const NumericResult result = CheckNumerically(m);
  ASSERT_EQ(result.status, NumericStatus::kOk) << result.detail;
  EXPECT_EQ(result.dof, 1);
  EXPECT_EQ(result.label, "1R");
  EXPECT_TRUE(result.full_cycle) << result.detail;
}

TEST(screw_check, AmbiguousRankIsResampledThenReported) {
  const Mechanism m(FromChains(Copies("U-P-S", 3), "general", "general"));
  NumericOptions options;
  options.min_rank_gap = std::numeric_limits<double>::infinity();  // no gap is wide enough
  options.max_attempts = 3;
  const NumericResult result = CheckNumerically(m, options);
  EXPECT_EQ(result.status, NumericStatus::kAmbiguousRank);
  EXPECT_EQ(result.attempts, 3);
  EXPECT_FALSE(result.full_cycle);
  EXPECT_NE(result.seed, options.seed);  // the last realisation came from a derived seed
}

TEST(screw_check, DecideRank) {
  Eigen::VectorXd s(3);
  s << 1.0, 1e-3, 1e-15;
  RankDecision d = DecideRank(s, 1.0);
  EXPECT_EQ(d.rank, 2);
  EXPECT_TRUE(d.clear);
  EXPECT_NEAR(d.gap, 1e12, 1e3);
  s << 1.0, 2e-9, 5e-10;  // kept and dropped values a factor 4 apart
  d = DecideRank(s, 1.0);
  EXPECT_EQ(d.rank, 2);
  EXPECT_FALSE(d.clear);
  s << 1.0, 0.5, 0.25;  // full rank
  d = DecideRank(s, 1.0);
  EXPECT_EQ(d.rank, 3);
  EXPECT_TRUE(d.clear);
  s << 1e-16, 1e-17, 0.0;  // a zero matrix at unit scale
  d = DecideRank(s, 1.0);
  EXPECT_EQ(d.rank, 0);
  EXPECT_TRUE(d.clear);
  EXPECT_EQ(DecideRank(Eigen::VectorXd(), 1.0).rank, 0);
}

TEST(screw_check, PerpendicularCycleHasNoGenericGeometry) {
  // 1 _|_ 2 _|_ 3 _|_ 4 _|_ 1: in every geometry 1 || 3 or 2 || 4 (a direction
  // normal to two non-parallel ones is their common normal), and the closure,
  // which cannot express the choice, states neither.
  const Mechanism m(FromChains({"R_|_R_|_R_|_R; 1_|_4"}, "general", "general"));
  const NumericResult result = CheckNumerically(m);
  EXPECT_EQ(result.status, NumericStatus::kNoGeometry);
  EXPECT_NE(result.detail.find("parallel"), std::string::npos) << result.detail;
}

TEST(screw_check, JointTwistsArePlucker) {
  Axis axis;
  axis.direction = Eigen::Vector3d::UnitZ();
  axis.point = Eigen::Vector3d(1, 0, 0);
  const auto r = JointTwist(JointType::kRevolute, axis);
  EXPECT_EQ(r.head<3>(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(r.tail<3>(), Eigen::Vector3d(0, -1, 0));  // p x u
  const auto p = JointTwist(JointType::kPrismatic, axis);
  EXPECT_EQ(p.head<3>(), Eigen::Vector3d::Zero());
  EXPECT_EQ(p.tail<3>(), Eigen::Vector3d::UnitZ());
}

}  // namespace
}  // namespace pocsynth::engine
