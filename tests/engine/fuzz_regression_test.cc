// Every finding of the fuzz targets (tests/fuzz), kept as data: the input
// that crashed, and the clean outcome it has now. The same inputs are in the
// fuzz seed corpora (tests/fuzz/corpus/<target>/crash-*).
#include <string>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/twist_space.h"
#include "engine/poc/mobility.h"
#include "engine/numeric/subspace.h"

namespace pocsynth::engine {
namespace {

/// A reader's input and the one-line message it must throw.
struct RejectedInput {
  const char* reader;  ///< "leg", "base" or "file"
  std::string input;
  std::string message;
};

void PrintTo(const RejectedInput& c, std::ostream* os) { *os << c.reader << ": " << c.input; }

void Read(const RejectedInput& c) {
  const std::string reader = c.reader;
  if (reader == "leg") {
    ParseLegText(c.input, "leg 1");
  } else if (reader == "base") {
    ParseArrangementText(c.input, "base");
  } else {
    ParseMechanismJson(c.input, "m.json");
  }
}

class FuzzRegressionRejects : public ::testing::TestWithParam<RejectedInput> {};

TEST_P(FuzzRegressionRejects, WithOneLineNamingWhereAndWhat) {
  const RejectedInput& c = GetParam();
  try {
    Read(c);
    FAIL() << "accepted";
  } catch (const InvalidMechanism& e) {
    EXPECT_EQ(std::string(e.what()), c.message);
  }
  // Any other exception escapes and fails the test: before the fix it was
  // nlohmann's out_of_range, reported by `analyze` as an internal error.
}

INSTANTIATE_TEST_SUITE_P(
    Findings, FuzzRegressionRejects,
    ::testing::Values(
        // matrix_reader: a number beyond a double is nlohmann's out_of_range.406,
        // not a parse_error (the fuzzer's input, then the minimal forms).
        RejectedInput{"leg", "[[9,2],[1e429496729732,4\xe1\xe1]",
                      "leg 1: matrix JSON at char 9: number 1e429496729732 is out of range"},
        RejectedInput{"leg", "[[8,1e400],[1e400,8]]",
                      "leg 1: matrix JSON at char 5: number 1e400 is out of range"},
        RejectedInput{"base", " [[0,-1E+999],[0,0]]",
                      "base: matrix JSON at char 6: number -1E+999 is out of range"},
        RejectedInput{"file", "{\"legs\": [{\"chain\": \"R\"}], \"base\": [[1e400]]}",
                      "m.json:1:38: number 1e400 is out of range"},
        // The same token inside a string earlier is not the number.
        RejectedInput{"file", "{\"name\": \"1e400\",\n \"legs\": [{\"matrix\": [[0.51e400]]}]}",
                      "m.json:2:24: number 0.51e400 is out of range"}));

// mechanism_json: UBSan "applying non-zero offset to null pointer" in Eigen's
// Householder product when a span has rank 0 (Q times an empty block). The
// analysis of this literature mechanism reached it; the sanitizer build runs
// these tests.
TEST(FuzzRegression, RankZeroSpansAreEmpty) {
  EXPECT_EQ(Subspace3::Span(Eigen::Matrix3Xd::Zero(3, 2)).dim(), 0);
  EXPECT_EQ(TwistSpace::Span(Matrix6X::Zero(6, 3)).dim(), 0);
}

TEST(FuzzRegression, AnalysesThe3PuuWhoseRotationSpaceIsEmpty) {
  const Mechanism mechanism(ParseMechanismJson(
      R"({"name": "3-PUU translational", "legs": [{"chain": "P-R_|_R||R_|_R; 2||5",)"
      R"( "count": 3}], "base": "parallel"})",
      "m.json"));
  const PocResult poc = AnalyzePoc(mechanism);
  EXPECT_EQ(poc.label, "3T");
  EXPECT_EQ(poc.dof, 3);
}

// chain_parser: the closed matrix read back closed to another matrix. R3 lies
// in the plane of R1, R2 (parallel to R1, through a point of R2) and is in
// a plane of its own with R4; the matrix states 2*3 before 3#4, and deriving
// the membership then made 3#4 merge the planes (R4 in the plane of R1, R2).
TEST(FuzzRegression, ClosedMatrixReadsBackToItselfWhateverTheClauseOrder) {
  for (const char* chain : {"R#R*R#R; 1||3", "P_|_P_|_R#R*R#R; 5||3"}) {
    const TopologyMatrix closed = ClosedMatrix(CloseLeg(ParseChain(chain, "leg 1")));
    EXPECT_EQ(ClosedMatrix(CloseLeg(LegFromMatrix(closed, "leg 1"))), closed) << chain;
  }
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain("R#R*R#R; 1||3", "leg 1"))),
            (TopologyMatrix{{8, 5, 1, 0}, {5, 8, 4, 0}, {1, 4, 8, 5}, {0, 0, 5, 8}}));
}

// chain_parser: the printed chain closed to another matrix. R2 # R4 is
// shown as _|_ and the printer wrote only shown codes; without 2#4, R4 (in
// no plane) joins the plane of R1, R3 through its common point with R3.
TEST(FuzzRegression, PrintedChainStatesACoplanarityItsCodeHides) {
  const Closure leg = CloseLeg(ParseChain("U_|_S_|_R; 2_|_ 4; 3#1;1_|_ 5;  2#4", "leg 1"));
  const std::string printed = PrintChain(leg);
  EXPECT_EQ(printed, "R_|_R_|_R*R*R_|_R; 1#3; 1_|_5; 2_|_4; 2#4");
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(printed, "leg 1"))), ClosedMatrix(leg));
}

// chain_parser: the chain closed, its closed matrix (which shows 2#4 and 5#6
// as _|_) was rejected. R4 meets R3 and is normal to R2, the normal of the
// plane of R1, R3: it lies in that plane as well as in its own with R2. In
// both planes' general position, R6 (normal to R3 and R4) is parallel to R2,
// so R5 (normal to R6, meeting R3) lies in that plane too, and R4, R5, both
// normal to R1 in it, would be parallel: the S's two axes one line. Both
// readings now reject it, for the same reason. (R4 in two planes alone is no
// contradiction: PrintedChainStatesACoplanarityItsCodeHides has it, closed.)
TEST(FuzzRegression, AxisInTwoPlanesIsGenericInBoth) {
  const std::string reason = "general position within their plane contradicts";
  for (const std::string chain :
       {"U_|_S_|_R; 3_|_ 6; 4_|_ 6; 6#5;1_|_ 4; 2_|_ 4; 3#1;1_|_ 5; 2#4",
        "U_|_S_|_R; 3_|_ 6; 4_|_ 6; 1_|_ 4; 2_|_ 4; 3#1; 1_|_ 5"}) {
    try {
      CloseLeg(ParseChain(chain, "leg 1"));
      ADD_FAILURE() << chain << " closed";
    } catch (const InvalidMechanism& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace pocsynth::engine
