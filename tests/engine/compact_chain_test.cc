// Chains printed with the letters a designer writes (U, S, C): the expected
// texts, and the same closure as the canonical chain on a sample of legs.
#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::engine {
namespace {

std::string Compact(const std::string& chain) {
  return CompactChain(PrintChain(CloseLeg(ParseChain(chain, "leg 1"))));
}

TEST(CompactChain, WritesUSandC) {
  EXPECT_EQ(Compact("U-P-S"), "U-P-S");
  EXPECT_EQ(Compact("R_|_R-P-R*R*R"), "U-P-S");
  EXPECT_EQ(Compact("R||R||C"), "R||R||C");
  EXPECT_EQ(Compact("R||R||R||P"), "R||R||C");
  EXPECT_EQ(Compact("R_|_R-P-R_|_R; 1||5; 2||4"), "U-P-U; 1||5; 2||4");
  EXPECT_EQ(Compact("R_|_R*R*R"), "R_|_S");  // the S first: it holds the most
  EXPECT_EQ(Compact("P||R||R||R"), "P||R||R||R");  // a P before an R is no C
  EXPECT_EQ(Compact("R-R-R"), "R-R-R");
}

TEST(CompactChain, LeavesTextItCannotReadUnchanged) {
  EXPECT_EQ(CompactChain("R_|_Q"), "R_|_Q");
  EXPECT_EQ(CompactChain(""), "");
}

TEST(CompactChain, ReadsBackToTheSameClosure) {
  for (const char* chain :
       {"U-P-S", "R_|_R_|_P; 1_|_3", "R||R||R||P", "R*R*R; 1_|_2; 2_|_3", "C||R||R",
        "P-R_|_R||R_|_R; 2||5", "R||R_|_R||R_|_R; 2||5", "R#R*R*R", "R*R*R*R", "R/P-R_|_R",
        "R_|_R_|_R_|_R; 1_|_4", "R||R||R-R||R", "S-P-U"}) {
    const Closure closed = CloseLeg(ParseChain(chain, "leg 1"));
    const std::string compact = CompactChain(PrintChain(closed));
    EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(compact, "leg 1"))), ClosedMatrix(closed))
        << chain << " printed " << compact;
  }
}

TEST(ChainParser, ParallelogramsAreNamedAsNotSupported) {
  try {
    ParseChain("P-R-Pa-R", "leg 1");
    FAIL() << "Pa parsed";
  } catch (const InvalidMechanism& e) {
    EXPECT_EQ(std::string(e.what()),
              "leg 1, char 6: parallelogram joints ('Pa') are not supported: the format has R "
              "and P joints (and C, U, S), not closed sub-loops");
  }
}

}  // namespace
}  // namespace pocsynth::engine
