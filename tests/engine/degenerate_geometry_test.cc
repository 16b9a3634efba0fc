// Degenerate geometry: each kind flagged on a mechanism that has it (by its
// construction), and none on literature mechanisms that are built and used.
#include "engine/analysis/degenerate_geometry.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/analysis/mechanism_analysis.h"
#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/notation/mechanism_notation.h"

namespace pocsynth::engine {
namespace {

DegenerateGeometry Find(const std::string& notation) {
  return FindDegenerateGeometry(Mechanism(ParseMechanismNotation(notation)));
}

std::vector<std::string> Joints(const DegenerateGeometry& found, DegeneracyKind kind) {
  std::vector<std::string> refs;
  for (const auto& d : found.found) {
    if (d.kind != kind) continue;
    for (const auto& ref : d.joints) refs.push_back(ref.ToString());
  }
  return refs;
}

TEST(DegenerateGeometry, ParallelBaseConcurrentPlatformMakesThePlatformJointsCoaxial) {
  // R||R||R carries the base direction to the last joints; through one point
  // and parallel, they are one line.
  const auto found = Find("3-R||R||R, base parallel, platform concurrent");
  EXPECT_EQ(Joints(found, DegeneracyKind::kCoaxialJoints),
            (std::vector<std::string>{"L1.J3", "L2.J3", "L3.J3"}));
  // The same legs with a parallel base alone: the planar 3-RRR, none.
  EXPECT_FALSE(Find("3-R||R||R, base parallel").any());
}

TEST(DegenerateGeometry, TheRofThreeRPPPNeverMoves) {
  // Each leg R-P-P-P: the three P give every translation; turning an R would
  // turn the platform, which the other legs' different R axes forbid.
  const auto found = Find("3-R-P-P-P");
  EXPECT_TRUE(found.idle_checked);
  EXPECT_EQ(Joints(found, DegeneracyKind::kIdleJoints),
            (std::vector<std::string>{"L1.J1", "L2.J1", "L3.J1"}));
  EXPECT_TRUE(Joints(found, DegeneracyKind::kPrismaticLeg).empty());
}

TEST(DegenerateGeometry, StatedCoincidencesAreTopology) {
  // The concurrent platform states that the last joints meet, and with them
  // the S centres: a designed coincidence, not degenerate geometry.
  EXPECT_TRUE(
      Joints(Find("3-R-R*R*R, platform concurrent"), DegeneracyKind::kCoincidentCentres).empty());
  // A general platform keeps the centres apart.
  EXPECT_TRUE(Joints(Find("3-R-R*R*R"), DegeneracyKind::kCoincidentCentres).empty());
  // The Exechon's base matrix makes its two U axes coaxial: stated, so
  // nothing is flagged, while the same axes made coaxial by relations that
  // do not say so are (R||R||R, base parallel, platform concurrent, above).
  const auto exechon = FindDegenerateGeometry(Mechanism(
      SpecFromTexts({"R_|_R_|_P_|_R; 2||4", "R_|_R_|_P_|_R; 2||4", "S-P_|_R"},
                    "[[8,3,0],[3,8,0],[0,0,8]]", "[[8,1,0],[1,8,0],[0,0,8]]")));
  EXPECT_FALSE(exechon.any()) << exechon.found.front().text;
  // And a catalogue would list it: 3 DOF, 1T2R, regular, decided.
  const MechanismAnalysis analysis = AnalyseMechanism(
      Mechanism(SpecFromTexts({"R_|_R_|_P_|_R; 2||4", "R_|_R_|_P_|_R; 2||4", "S-P_|_R"},
                              "[[8,3,0],[3,8,0],[0,0,8]]", "[[8,1,0],[1,8,0],[0,0,8]]")),
      AnalysisOptions{});
  EXPECT_EQ(analysis.summary.dof, 3);
  EXPECT_EQ(analysis.summary.Listing(), HiddenReason::kListed);
}

TEST(DegenerateGeometry, LegsOfOnlyPrismaticJoints) {
  const auto found = Find("P_|_P_|_P; 1_|_3 + R||R||R||P x2");
  EXPECT_EQ(Joints(found, DegeneracyKind::kPrismaticLeg),
            (std::vector<std::string>{"L1.J1", "L1.J2", "L1.J3"}));
}

TEST(DegenerateGeometry, LiteratureMechanismsAreFree) {
  for (const char* notation :
       {"3-R||R||R, base parallel, platform parallel",  // planar 3-RRR
        "3-R*R*R, base concurrent, platform concurrent",  // spherical 3-RRR: legs, not centres
        "3-R||R||R||P, base coplanar, platform coplanar",  // 3-RRC
        "U-P-S x3 + R_|_R_|_P",                             // Tricept
        "6-U-P-S",                                          // Gough-Stewart
        "3-R_|_P-S, base coplanar",                         // 3-RPS
        "3-R_|_R-P-R_|_R; 1||5; 2||4, base coplanar, platform coplanar"}) {  // Tsai 3-UPU
    const auto found = Find(notation);
    EXPECT_FALSE(found.any()) << notation << ": " << found.found.front().text;
    EXPECT_TRUE(found.idle_checked) << notation << ": " << found.idle_detail;
  }
}

TEST(DegenerateGeometry, RigidMechanismsReportNoIdleJoints) {
  // 3-RRR with general axes is rigid: every joint is idle and DOF 0 says so.
  const auto found = Find("3-R-R-R");
  EXPECT_TRUE(found.idle_checked);
  EXPECT_FALSE(found.any());
}

TEST(DegenerateGeometry, SameResultForEverySeed) {
  const Mechanism mechanism(ParseMechanismNotation("3-R-P-P-P"));
  for (std::uint64_t seed : {1u, 2u, 3u, 99u}) {
    EXPECT_EQ(Joints(FindDegenerateGeometry(mechanism, seed), DegeneracyKind::kIdleJoints).size(),
              3u)
        << seed;
  }
}

}  // namespace
}  // namespace pocsynth::engine
