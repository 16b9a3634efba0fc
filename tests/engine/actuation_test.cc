// Actuation: the literature's actuations are valid, concurrent S
// centres and tied rates are not, the schemes come best first, and on random
// mechanisms the verdict matches an independent computation on the numeric
// check's own realisation (the driven joints' columns removed from its
// closure system).
#include "engine/analysis/actuation.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/SVD>
#include <algorithm>
#include <fstream>
#include <random>
#include <tuple>
#include <string>
#include <vector>

#include "engine/error.h"
#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_notation.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

std::vector<std::string> Copies(const std::string& chain, int count) {
  return std::vector<std::string>(count, chain);
}

// A mechanism with its POC realisation and the actuation analysis on it.
struct Analysed {
  explicit Analysed(MechanismSpec spec)
      : mechanism(std::move(spec)),
        geometry(RealiseGeometry(mechanism, kDefaultPocSeed)),
        poc(AnalyzePoc(mechanism, geometry)),
        actuation(mechanism, geometry, poc) {}
  // The analysis refers to the members: never moved.
  Analysed(const Analysed&) = delete;
  Analysed& operator=(const Analysed&) = delete;
  Mechanism mechanism;
  Realisation geometry;
  PocResult poc;
  ActuationAnalysis actuation;
};

Analysed Of(const std::vector<std::string>& legs, const char* base = "general",
            const char* platform = "general") {
  return Analysed(SpecFromTexts(legs, base, platform));
}

ActuationVerdict Verdict(const Analysed& a, const std::string& driven) {
  return a.actuation.Check(ParseDrivenJoints(driven, a.mechanism));
}

struct Case {
  const char* name;
  std::vector<std::string> legs;
  const char* base;
  const char* platform;
  const char* driven;
  bool valid;
  int uncontrolled_t, uncontrolled_r;
  const char* source;
};

const Case kCases[] = {
    {"6-UPS, P driven", Copies("U-P-S", 6), "general", "general", "3/3/3/3/3/3", true, 0, 0,
     "Gough-Stewart platform: six leg lengths control 3T3R (Merlet, Parallel Robots, 2006)"},
    // With the S centres at one point the leg lengths fix that point only:
    // the platform turns about it with every P locked.
    {"6-UPS, platform concurrent, P driven", Copies("U-P-S", 6), "general", "concurrent",
     "3/3/3/3/3/3", false, 0, 3, "issue 13: three uncontrolled rotations about the common centre"},
    {"3-RPS, P driven", Copies("R_|_P-S", 3), "coplanar", "general", "L1.J2,L2.J2,L3.J2", true, 0,
     0, "K. H. Hunt, 'Structural kinematics of in-parallel-actuated robot-arms', 1983"},
    {"Tsai 3-UPU, P driven", Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3), "coplanar", "coplanar",
     "3/3/3", true, 0, 0,
     "L.-W. Tsai, 'Kinematics of a three-dof platform with three extensible limbs', 1996"},
    {"planar 3-RRR, base R driven", Copies("R||R||R", 3), "parallel", "parallel", "1/1/1", true,
     0, 0, "C. Gosselin, J. Angeles, 'The optimum kinematic design of a planar 3-dof PM', 1988"},
    {"Tricept, UPS P driven", {"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general",
     "3/3/3/-", true, 0, 0, "K.-E. Neumann, Tricept (US 4,732,525)"},
    {"Tricept, UP P and two UPS P driven", {"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general",
     "general", "L1.J3,L2.J3,L4.J3", true, 0, 0,
     "the UP leg's length and two UPS lengths fix the Tricept's 1T2R (its own leg fixes the "
     "platform centre's distance, the UPS legs the two rotations)"},
    // Two parallel P in one leg add their rates: driving both leaves one
    // platform DOF without a motor.
    // Planar legs P||P_|_R||R (platform parallel: every R parallel): locking
    // both parallel P of leg 1 removes one planar DOF, not two (only their
    // sum moves the platform), so with an R of leg 2 one DOF stays free; the
    // same count of motors spread over the legs drives it.
    {"planar 3-P||P_|_R||R, two parallel P of one leg driven", Copies("P||P_|_R||R", 3), "general",
     "parallel", "L1.J1,L1.J2,L2.J3", false, -1, -1,
     "issue 13: the rates of two parallel P in one leg are tied (their sum moves the platform)"},
    {"planar 3-P||P_|_R||R, one joint per leg driven", Copies("P||P_|_R||R", 3), "general",
     "parallel", "L1.J3,L2.J3,L3.J3", true, 0, 0,
     "each locked joint removes one planar DOF (Gosselin-Angeles count for planar legs)"},
};

class ActuationCase : public ::testing::TestWithParam<Case> {};

TEST_P(ActuationCase, VerdictMatchesTheLiterature) {
  const Case& c = GetParam();
  const Analysed a = Of(c.legs, c.base, c.platform);
  ASSERT_TRUE(a.actuation.decided()) << a.actuation.reason();
  const ActuationVerdict v = Verdict(a, c.driven);
  EXPECT_TRUE(v.clear);
  EXPECT_EQ(v.valid, c.valid) << c.source;
  EXPECT_FALSE(v.redundant);
  if (c.uncontrolled_t < 0) {
    EXPECT_EQ(v.uncontrolled, 1) << c.source;  // one of the planar motion's three
  } else {
    EXPECT_EQ(v.uncontrolled, c.uncontrolled_t + c.uncontrolled_r) << c.source;
    EXPECT_EQ(v.uncontrolled_t, c.uncontrolled_t);
    EXPECT_EQ(v.uncontrolled_r, c.uncontrolled_r);
  }
  if (c.valid) {
    // A valid actuation is a scheme.
    const ActuationSchemes s = a.actuation.Schemes(100000);
    EXPECT_NE(std::find(s.schemes.begin(), s.schemes.end(), v.joints), s.schemes.end());
  }
}

INSTANTIATE_TEST_SUITE_P(Literature, ActuationCase, ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           std::string name;
                           for (const char ch : std::string(info.param.name)) {
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           }
                           return name;
                         });

TEST(Actuation, UncontrolledRotationsAreNamedAboutAnyAxis) {
  const Analysed a = Of(Copies("U-P-S", 6), "general", "concurrent");
  const ActuationVerdict v = Verdict(a, "3/3/3/3/3/3");
  // All three rotations: "r || any" in the POC output's words.
  EXPECT_TRUE(v.rotations.refs.empty());
  EXPECT_EQ(v.uncontrolled_r, 3);
}

TEST(Actuation, MoreMotorsThanDofIsRedundantNeverAScheme) {
  const Analysed a = Of(Copies("R||R||R", 3), "parallel", "parallel");
  const ActuationVerdict v = Verdict(a, "1+2/1/1");
  EXPECT_TRUE(v.valid);
  EXPECT_TRUE(v.redundant);
  for (const DrivenJoints& scheme : a.actuation.Schemes(1000).schemes) {
    EXPECT_EQ(scheme.size(), 3u);
  }
}

TEST(Actuation, FewerMotorsThanDofLeaveTheRest) {
  const Analysed a = Of(Copies("R||R||R", 3), "parallel", "parallel");
  const ActuationVerdict v = Verdict(a, "1/1/-");
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.uncontrolled, 1);
}

TEST(Actuation, SchemesComeBestFirst) {
  // Planar 3-RRR: every R drives (no R is idle in the planar motion); the
  // same position in every leg first, base-adjacent first.
  const Analysed a = Of(Copies("R||R||R", 3), "parallel", "parallel");
  const ActuationSchemes s = a.actuation.Schemes(1000);
  ASSERT_TRUE(s.decided);
  EXPECT_TRUE(s.per_leg);
  ASSERT_GE(s.schemes.size(), 3u);
  EXPECT_EQ(CompactScheme(s.schemes[0], 3), "1/1/1");
  EXPECT_EQ(CompactScheme(s.schemes[1], 3), "2/2/2");
  EXPECT_EQ(CompactScheme(s.schemes[2], 3), "3/3/3");
  EXPECT_TRUE(s.base_mounted);
  EXPECT_EQ(s.count, static_cast<int>(s.schemes.size()));
  // The 27 tuples less the invalid ones: every listed one checks valid, and
  // every tuple that checks valid is listed.
  int valid = 0;
  for (int p1 = 1; p1 <= 3; ++p1)
    for (int p2 = 1; p2 <= 3; ++p2)
      for (int p3 = 1; p3 <= 3; ++p3)
        valid += Verdict(a, fmt::format("{}/{}/{}", p1, p2, p3)).valid;
  EXPECT_EQ(valid, s.count);
}

// The rule of cli-contract.md, computed here from the listed joints: one
// position in every leg first, then the smaller sum of positions
// (base-adjacent), then fewer revolute joints (prismatic first).
TEST(Actuation, ListedSchemesFollowTheOrderRule) {
  const std::vector<MechanismSpec> specs = {
      SpecFromTexts(Copies("R_|_P-S", 3), "coplanar", "general"),
      SpecFromTexts(Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3), "coplanar", "coplanar"),
      SpecFromTexts({"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general"),
      SpecFromTexts({"P_|_R-S", "R_|_P-S", "R-P-S"}, "general", "general")};
  for (const MechanismSpec& spec : specs) {
    const Analysed a(spec);
    const ActuationSchemes s = a.actuation.Schemes(100000);
    ASSERT_TRUE(s.decided) << s.reason;
    ASSERT_GT(s.count, 0);
    const auto key = [&](const DrivenJoints& joints) {
      int mixed = 0, sum = 0, revolute = 0;
      for (const JointRef& ref : joints) {
        mixed |= s.per_leg && ref.joint != joints.front().joint;
        sum += ref.joint;
        revolute += a.mechanism.closure().type(a.mechanism.Global(ref.leg, ref.joint)) ==
                    JointType::kRevolute;
      }
      return std::tuple(mixed, sum, revolute);
    };
    for (std::size_t i = 1; i < s.schemes.size(); ++i) {
      EXPECT_LE(key(s.schemes[i - 1]), key(s.schemes[i]))
          << DrivenJointsText(s.schemes[i - 1]) << " before " << DrivenJointsText(s.schemes[i]);
    }
    // Asking for one gives the same best.
    EXPECT_EQ(a.actuation.Schemes(1).schemes.front(), s.schemes.front());
  }
}

TEST(Actuation, RigidHasNothingToDriveAndNonRegularIsNotDecided) {
  const Analysed rigid = Of(Copies("R-R", 3), "general", "general");
  EXPECT_EQ(rigid.poc.dof, 0);
  ASSERT_TRUE(rigid.actuation.decided());
  EXPECT_EQ(rigid.actuation.Schemes(10).count, 0);
  const ActuationVerdict locked = Verdict(rigid, "1/1/1");
  EXPECT_TRUE(locked.valid);
  EXPECT_TRUE(locked.redundant);
  // Shaky but rigid: still nothing to drive.
  const Analysed shaky = Of(Copies("R#R*R*R", 3), "coplanar", "general");
  EXPECT_EQ(shaky.poc.dof, 0);
  EXPECT_TRUE(shaky.actuation.decided());
  EXPECT_EQ(shaky.actuation.Schemes(10).count, 0);
  // Mobile and not regular (shaky rows of the 4-joint catalogue, whose
  // relations their motion keeps): the first-order motion is not the
  // mechanism's, so no verdict.
  int mobile_not_regular = 0;
  for (const char* notation : {"3-R-R-P-P; 1_|_4; 2_|_4, base parallel, platform parallel",
                               "3-R||R_|_R_|_P; 1_|_4, platform parallel"}) {
    const Analysed a(ParseMechanismNotation(notation));
    if (a.poc.dof == 0 || a.poc.mobility.mobility_class == MobilityClass::kRegular) continue;
    ++mobile_not_regular;
    EXPECT_FALSE(a.actuation.decided()) << notation;
    EXPECT_NE(a.actuation.reason().find(MobilityClassName(a.poc.mobility.mobility_class)),
              std::string::npos);
    EXPECT_FALSE(a.actuation.Schemes(10).decided);
  }
  EXPECT_EQ(mobile_not_regular, 2);
}

TEST(Actuation, BadDrivenJointsAreRefusedWithWhereAndWhat) {
  const Analysed a = Of(Copies("R||R||R", 3), "parallel", "parallel");
  const auto message = [&](const std::string& text) {
    try {
      ParseDrivenJoints(text, a.mechanism);
    } catch (const InvalidMechanism& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("L4.J1").find("--actuated: 'L4.J1': the mechanism has 3 legs"),
            std::string::npos);
  EXPECT_NE(message("L1.J4").find("leg 1 has 3 joints"), std::string::npos);
  EXPECT_NE(message("L1.J1,L1.J1").find("L1.J1 is given twice"), std::string::npos);
  EXPECT_NE(message("1/1").find("gives 2 legs, the mechanism has 3"), std::string::npos);
  EXPECT_NE(message("L1J1").find("not a joint reference"), std::string::npos);
  EXPECT_NE(message("1/x/1").find("leg 2 'x'"), std::string::npos);
  EXPECT_NE(message("").find("no joint given"), std::string::npos);
  EXPECT_NE(message("-/-/-").find("no joint given"), std::string::npos);
}

TEST(Actuation, CompactAndPackedFormsRoundTrip) {
  const DrivenJoints joints{{0, 0}, {0, 2}, {2, 5}};
  EXPECT_EQ(CompactScheme(joints, 3), "1+3/-/6");
  EXPECT_EQ(DrivenJointsText(joints), "L1.J1,L1.J3,L3.J6");
  EXPECT_EQ(UnpackScheme(PackScheme(joints), 3), joints);
}

// --- the property test -------------------------------------------------

std::string RandomChain(std::mt19937_64& rng) {
  static const char* kOps[] = {"-", "||", "_|_", "*", "||", "-"};
  static const char* kLetters[] = {"R", "P", "R", "U", "S"};
  std::string chain;
  int joints = 0;
  const int target = 2 + static_cast<int>(rng() % 5);
  while (joints < target) {
    const char* letter = kLetters[rng() % 5];
    const int size = letter[0] == 'S' ? 3 : letter[0] == 'U' ? 2 : 1;
    if (joints + size > 6) continue;
    if (joints > 0) chain += kOps[rng() % 6];
    chain += letter;
    joints += size;
  }
  return chain;
}

// Independent: the numeric check's realisation, the driven joints' columns
// removed from its closure Jacobian, and the platform twists over the
// kernel of what is left (leg 1's remaining columns). Valid when none.
bool IndependentlyValid(const Mechanism& mechanism, const Realisation& realisation,
                        const DrivenJoints& driven) {
  const LoopKinematics kinematics(mechanism, realisation);
  std::vector<LegTwists> legs = kinematics.home();
  for (int l = static_cast<int>(legs.size()) - 1; l >= 0; --l) {
    std::vector<int> keep;
    for (int j = 0; j < legs[l].cols(); ++j) {
      if (std::find(driven.begin(), driven.end(), JointRef{l, j}) == driven.end()) keep.push_back(j);
    }
    LegTwists kept(6, static_cast<Eigen::Index>(keep.size()));
    for (std::size_t i = 0; i < keep.size(); ++i) kept.col(i) = legs[l].col(keep[i]);
    legs[l] = kept;
  }
  int total = 0;
  for (const LegTwists& leg : legs) total += static_cast<int>(leg.cols());
  Eigen::MatrixXd kernel;
  if (legs.size() == 1) {
    kernel = Eigen::MatrixXd::Identity(total, total);
  } else {
    const Eigen::MatrixXd jacobian = ClosureJacobian(legs, total);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
    const int rank = DecideRank(svd.singularValues(), 1.0).rank;
    kernel = svd.matrixV().rightCols(total - rank);
  }
  const Eigen::MatrixXd platform =
      Eigen::MatrixXd(legs[0]) * kernel.topRows(legs[0].cols());
  if (platform.size() == 0) return true;
  return DecideRank(Eigen::JacobiSVD<Eigen::MatrixXd>(platform).singularValues(), 1.0).rank == 0;
}

TEST(ActuationProperty, VerdictMatchesLockedClosureOnTheNumericRealisation) {
  std::mt19937_64 rng(20261217);
  static const char* kPresets[] = {"general", "parallel", "coplanar", "concurrent"};
  int mechanisms = 0, valid = 0, invalid = 0;
  for (int attempt = 0; mechanisms < 100 && attempt < 3000; ++attempt) {
    const int legs = 2 + static_cast<int>(rng() % 3);
    const bool symmetric = rng() % 2 == 0;
    const std::string first = RandomChain(rng);
    std::vector<std::string> chains;
    for (int l = 0; l < legs; ++l) chains.push_back(symmetric || l == 0 ? first : RandomChain(rng));
    MechanismSpec spec;
    try {
      spec = SpecFromTexts(chains, kPresets[rng() % 4], kPresets[rng() % 4]);
      const Analysed a{spec};
      if (!a.actuation.decided() || a.actuation.dof() == 0) continue;
      const NumericResult numeric = CheckNumerically(a.mechanism);
      if (numeric.status != NumericStatus::kOk) continue;
      const Realisation other = RealiseGeometry(a.mechanism, numeric.seed);
      ++mechanisms;
      // Random candidate sets of the platform's DOF, and the best scheme.
      std::vector<DrivenJoints> candidates;
      const ActuationSchemes s = a.actuation.Schemes(1);
      if (!s.schemes.empty()) candidates.push_back(s.schemes.front());
      for (int c = 0; c < 4; ++c) {
        DrivenJoints joints;
        while (static_cast<int>(joints.size()) < a.actuation.dof()) {
          const int l = static_cast<int>(rng() % legs);
          const JointRef ref{l, static_cast<int>(rng() % a.mechanism.joint_count(l))};
          if (std::find(joints.begin(), joints.end(), ref) == joints.end()) joints.push_back(ref);
          if (static_cast<int>(joints.size()) == a.mechanism.total_joints()) break;
        }
        std::sort(joints.begin(), joints.end(), [](const JointRef& x, const JointRef& y) {
          return x.leg != y.leg ? x.leg < y.leg : x.joint < y.joint;
        });
        candidates.push_back(joints);
      }
      for (const DrivenJoints& joints : candidates) {
        const ActuationVerdict v = a.actuation.Check(joints);
        if (!v.clear) continue;
        EXPECT_EQ(v.valid, IndependentlyValid(a.mechanism, other, joints))
            << fmt::format("{} | {}", fmt::join(chains, " + "), DrivenJointsText(joints));
        (v.valid ? valid : invalid) += 1;
      }
    } catch (const InvalidMechanism&) {
      continue;
    }
  }
  EXPECT_EQ(mechanisms, 100);
  // Both verdicts occur often enough to mean something.
  EXPECT_GT(valid, 50);
  EXPECT_GT(invalid, 50);
}

}  // namespace
}  // namespace pocsynth::engine
