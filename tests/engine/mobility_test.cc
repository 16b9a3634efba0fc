// The seed paper's two case studies and the single-leg rule, from chain input
// and from the paper's own matrices.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

MechanismSpec FromChains(const std::vector<std::string>& chains, const std::string& base,
                         const std::string& platform) {
  return SpecFromTexts(chains, base, platform);
}

void ExpectThreeRrc(const PocResult& poc) {
  // Paper, "Mobility analysis of a 3-RRC PM": F = 12 - (5 + 4) = 3, 3T.
  EXPECT_EQ(poc.dof, 3);
  EXPECT_EQ(poc.label, "3T");
  ASSERT_EQ(poc.loops.size(), 2u);
  EXPECT_EQ(poc.loops[0].xi(), 5);
  EXPECT_EQ(poc.loops[0].xi_t, 3);
  EXPECT_EQ(poc.loops[0].xi_r, 2);
  EXPECT_EQ(poc.loops[1].xi(), 4);
  EXPECT_EQ(poc.overconstraints, 3);
  for (const auto& leg : poc.legs) {
    EXPECT_EQ(leg.matrix.t, (std::vector<int>{3, 0, 0, 0}));
    EXPECT_EQ(leg.matrix.r, (std::vector<int>{1, 0, 0, 0}));
  }
}

TEST(CaseStudy, ThreeRrcFromChains) {
  const Mechanism m(FromChains({"R||R||R||P", "R||R||R||P", "R||R||R||P"}, "coplanar", "coplanar"));
  ExpectThreeRrc(AnalyzePoc(m));
}

TEST(CaseStudy, ThreeRrcFromThePapersMatrices) {
  const std::string leg = "[[8,1,1,1],[1,8,1,1],[1,1,8,1],[1,1,1,9]]";
  const Mechanism m(FromChains({leg, leg, leg}, "[[8,5,5],[5,8,5],[5,5,8]]",
                               "[[9,5,5],[5,9,5],[5,5,9]]"));
  ExpectThreeRrc(AnalyzePoc(m));
}

void ExpectTricept(const PocResult& poc) {
  // Paper, "Mobility analysis of the Tricept PM": F = 21 - (6 + 6 + 6) = 3,
  // 1T2R, rotations about R41 and R42, translation along P43.
  EXPECT_EQ(poc.dof, 3);
  EXPECT_EQ(poc.label, "1T2R");
  EXPECT_EQ(poc.t, 1);
  EXPECT_EQ(poc.r, 2);
  ASSERT_EQ(poc.loops.size(), 3u);
  for (const auto& loop : poc.loops) EXPECT_EQ(loop.xi(), 6);
  EXPECT_EQ(poc.translations.refs, (std::vector<std::string>{"L4.J3"}));
  EXPECT_EQ(poc.rotations.refs, (std::vector<std::string>{"L4.J1", "L4.J2"}));
  EXPECT_EQ(poc.overconstraints, 0);
  EXPECT_EQ(poc.legs[3].matrix.t, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(poc.legs[3].matrix.r, (std::vector<int>{1, 1, 0}));
}

TEST(CaseStudy, TriceptFromChains) {
  const Mechanism m(FromChains({"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P"}, "general", "general"));
  ExpectTricept(AnalyzePoc(m));
}

TEST(CaseStudy, TriceptFromThePapersMatrices) {
  // Table 1 (d) for UPS (the case study's printed 5 x 5 matrix is garbled,
  // design.md), Table 1 (a) for UP; M and B all arbitrary.
  const std::string ups =
      "[[8,2,0,0,0,0],[2,8,0,0,0,0],[0,0,9,0,0,0],[0,0,0,8,2,2],[0,0,0,2,8,2],[0,0,0,2,2,8]]";
  const std::string up = "[[8,2,2],[2,8,2],[2,2,9]]";
  // The paper prints M = diag(8,8,8,8), but the UP leg's last joint is P (9);
  // the format requires matching diagonals, so the platform has 9 there.
  const std::string base = "[[8,0,0,0],[0,8,0,0],[0,0,8,0],[0,0,0,8]]";
  const std::string platform = "[[8,0,0,0],[0,8,0,0],[0,0,8,0],[0,0,0,9]]";
  const Mechanism m(FromChains({ups, ups, ups, up}, base, platform));
  ExpectTricept(AnalyzePoc(m));
}

TEST(CaseStudy, LegOrderDoesNotChangeDofOrLabel) {
  const Mechanism m(FromChains({"R_|_R_|_P", "U-P-S", "U-P-S", "U-P-S"}, "general", "general"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.dof, 3);
  EXPECT_EQ(poc.label, "1T2R");
  EXPECT_EQ(poc.translations.refs, (std::vector<std::string>{"L1.J3"}));
}

TEST(SingleLeg, DofIsTheJointCountAndPocTheLegs) {
  for (const std::string chain : {"P_|_R||R_|_R||R; 1||4", "U-P-S", "R||R||R||P", "R-P"}) {
    const Mechanism m(FromChains({chain}, "general", "general"));
    const PocResult poc = AnalyzePoc(m);
    EXPECT_EQ(poc.dof, m.joint_count(0)) << chain;
    EXPECT_EQ(poc.t, poc.legs[0].xi_t()) << chain;
    EXPECT_EQ(poc.r, poc.legs[0].xi_r()) << chain;
    EXPECT_TRUE(poc.loops.empty());
  }
}

TEST(Seed, ResultDoesNotDependOnTheDirectionSeed) {
  const Mechanism m(FromChains({"R||R||R||P", "R||R||R||P", "R||R||R||P"}, "coplanar", "coplanar"));
  const PocResult reference = AnalyzePoc(m);
  for (std::uint64_t seed = 1; seed < 20; ++seed) {
    const PocResult poc = AnalyzePoc(m, seed);
    EXPECT_EQ(poc.dof, reference.dof);
    EXPECT_EQ(poc.label, reference.label);
  }
}

}  // namespace
}  // namespace pocsynth::engine
