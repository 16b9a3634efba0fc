// Chain notation: expansion, Unicode operators, and the round trip
// chain -> closed matrix -> chain -> closed matrix (a seeded property test).
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::engine {
namespace {

TEST(ChainNotation, ExpandsUniversalSphericalAndCylindrical) {
  const LegSpec leg = ParseChain("U-P-S", "leg 1");
  ASSERT_EQ(leg.joints.size(), 6u);
  const Closure c = CloseLeg(leg);
  EXPECT_EQ(ClosedMatrix(c), (TopologyMatrix{{8, 2, 0, 0, 0, 0},
                                             {2, 8, 0, 0, 0, 0},
                                             {0, 0, 9, 0, 0, 0},
                                             {0, 0, 0, 8, 4, 4},
                                             {0, 0, 0, 4, 8, 4},
                                             {0, 0, 0, 4, 4, 8}}));
  EXPECT_EQ(PrintChain(c), "R_|_R-P-R*R*R");
}

TEST(ChainNotation, OperatorNextToExpandedLetterRelatesItsNeighbourJoint) {
  // R||C: the || is between the R and C's R.
  const Closure c = CloseLeg(ParseChain("R||C", "leg 1"));
  EXPECT_TRUE(c.Parallel(0, 1));
  EXPECT_TRUE(c.Parallel(1, 2));
}

TEST(ChainNotation, UnicodeAndAsciiAreTheSame) {
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain("R\u2225R\u22a5P; 1\u22a53", "leg 1"))),
            ClosedMatrix(CloseLeg(ParseChain("R||R_|_P; 1_|_3", "leg 1"))));
  EXPECT_EQ(PrintChain(CloseLeg(ParseChain("R||R_|_P", "leg 1")), OperatorStyle::kUnicode),
            "R\u2225R\u22a5P");
}

TEST(ChainNotation, WhitespaceAndCaseAreIgnored) {
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(" r || r _|_ p ; 1 _|_ 3 ", "leg 1"))),
            ClosedMatrix(CloseLeg(ParseChain("R||R_|_P;1_|_3", "leg 1"))));
}

TEST(ChainNotation, PrinterKeepsNonNeighbourRelations) {
  const Closure c = CloseLeg(ParseChain("R_|_R-P-R_|_R; 1||5; 2||4", "leg 1"));
  EXPECT_EQ(PrintChain(c), "R_|_R-P-R_|_R; 1||5; 2||4");
}

TEST(ChainNotation, PrinterHandlesSubsetsTheClosureRejects) {
  // Found by the leg generator: a valid closed leg whose relation subsets can
  // look contradictory under the generic-plane assumption.
  const TopologyMatrix matrix = {{8, 2, 1, 2, 5}, {2, 9, 2, 2, 0}, {1, 2, 9, 2, 5},
                                 {2, 2, 2, 8, 2}, {5, 0, 5, 2, 8}};
  const Closure leg = CloseLeg(LegFromMatrix(matrix, "leg 1"));
  ASSERT_EQ(ClosedMatrix(leg), matrix);
  const std::string printed = PrintChain(leg);
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(printed, "leg 1"))), matrix) << printed;
}

// Random chains over every letter and operator, plus random clauses; the
// valid ones must round-trip through the closed matrix.
TEST(ChainNotationProperty, RoundTripIsIdentityOnTheClosedMatrix) {
  std::mt19937_64 rng(20261212);
  const char* letters[] = {"R", "P", "C", "U", "S"};
  const char* ops[] = {"-", "||", "_|_", "/", "*", "#"};
  int valid = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string chain;
    const int count = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < count; ++i) {
      if (i > 0) chain += ops[rng() % 6];
      chain += letters[rng() % (rng() % 3 == 0 ? 5 : 2)];
    }
    LegSpec leg;
    try {
      leg = ParseChain(chain, "leg 1");
      if (leg.joints.size() > 6) continue;
      const int f = static_cast<int>(leg.joints.size());
      const int clauses = static_cast<int>(rng() % 3);
      for (int k = 0; k < clauses && f > 2; ++k) {
        const int a = static_cast<int>(rng() % f);
        const int b = static_cast<int>(rng() % f);
        if (a != b) chain += "; " + std::to_string(a + 1) + ops[rng() % 6] + std::to_string(b + 1);
      }
      leg = ParseChain(chain, "leg 1");
      const TopologyMatrix closed = ClosedMatrix(CloseLeg(leg));
      ++valid;
      const std::string printed = PrintChain(CloseLeg(leg));
      EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(printed, "leg 1"))), closed)
          << chain << " printed as " << printed;
      EXPECT_EQ(ClosedMatrix(CloseLeg(LegFromMatrix(closed, "leg 1"))), closed) << chain;
    } catch (const InvalidMechanism&) {
      continue;  // contradictions are expected among random inputs
    }
  }
  EXPECT_GT(valid, 1000);
}

}  // namespace
}  // namespace pocsynth::engine
