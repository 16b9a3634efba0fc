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
  const PocResult poc = AnalyzePoc(m);
  // The matrices also declare perpendiculars between non-neighbours that
  // hold at the drawn configuration only (README, paper discrepancies): the
  // UP leg's P3 _|_ R1, which turning R2 breaks (P3 . R1 = sin q2), and each
  // S's R4 _|_ R6, which turning R5 breaks. Kept as topology (design.md
  // section 7) they lock R2 and every R5: the UP leg turns about R1 and slides
  // along P3 (1T1R), each UPS leg keeps five joints and one constraint, and
  // three constraints on that 2-dimensional motion leave none: rigid. The
  // published 1T2R, DOF 3 is the motion without them.
  EXPECT_EQ(poc.dof, 0);
  EXPECT_FALSE(poc.mobility.keeps_relations);
  ASSERT_TRUE(poc.mobility.without_relations.has_value());
  EXPECT_EQ(poc.mobility.without_relations->dof, 3);
  EXPECT_EQ(poc.mobility.without_relations->t, 1);
  EXPECT_EQ(poc.mobility.without_relations->r, 2);
  // The POC equations' own figures (eq. 5 and the intersection of the legs'
  // POC, first order) are the paper's.
  EXPECT_EQ(poc.mobility.instantaneous_dof, 3);
  EXPECT_EQ(poc.mobility.instantaneous_t, 1);
  EXPECT_EQ(poc.mobility.instantaneous_r, 2);
  ASSERT_EQ(poc.loops.size(), 3u);
  for (const auto& loop : poc.loops) EXPECT_EQ(loop.xi(), 6);
  EXPECT_EQ(poc.legs[3].matrix.t, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(poc.legs[3].matrix.r, (std::vector<int>{1, 1, 0}));
}

TEST(CaseStudy, LegOrderDoesNotChangeDofOrLabel) {
  const Mechanism m(FromChains({"R_|_R_|_P", "U-P-S", "U-P-S", "U-P-S"}, "general", "general"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.dof, 3);
  EXPECT_EQ(poc.label, "1T2R");
  EXPECT_EQ(poc.translations.refs, (std::vector<std::string>{"L1.J3"}));
}

TEST(SingleLeg, DofIsTheJointCountAndPocTheLegs) {
  for (const std::string chain : {"P_|_R||R_|_R||R", "U-P-S", "R||R||R||P", "R-P"}) {
    const Mechanism m(FromChains({chain}, "general", "general"));
    const PocResult poc = AnalyzePoc(m);
    EXPECT_EQ(poc.dof, m.joint_count(0)) << chain;
    EXPECT_EQ(poc.t, poc.legs[0].xi_t()) << chain;
    EXPECT_EQ(poc.r, poc.legs[0].xi_r()) << chain;
    EXPECT_TRUE(poc.loops.empty());
  }
}

TEST(SingleLeg, ARelationItsOwnMotionBreaksCostsTheMotionThatBreaksIt) {
  // P1 || R4 across R2 || R3: R4 _|_ R3 turns with q2 + q3 about their common
  // direction, so it stays parallel to P1 only while q2 + q3 = 0: one
  // equation, 4 DOF (by hand), where the closure alone has all 5.
  const Mechanism m(FromChains({"P_|_R||R_|_R||R; 1||4"}, "general", "general"));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.dof, 4);
  EXPECT_TRUE(poc.mobility.leaves_mode);
  ASSERT_TRUE(poc.mobility.without_relations.has_value());
  EXPECT_EQ(poc.mobility.without_relations->dof, 5);
  EXPECT_EQ(poc.mobility.instantaneous_dof, 5);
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
