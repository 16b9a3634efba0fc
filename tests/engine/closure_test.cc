// Relation closure: the derivations and contradictions of mechanism-format.md.
#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::engine {
namespace {

Closure Close(const std::string& chain) { return CloseLeg(ParseChain(chain, "leg 1")); }

TEST(Closure, ParallelIsTransitive) {
  const Closure c = Close("R||R-R; 2||3");
  EXPECT_TRUE(c.Parallel(0, 2));
  EXPECT_EQ(c.DisplayCode(0, 2), Relation::kParallel);
}

TEST(Closure, PerpendicularSpreadsOverAParallelClass) {
  const Closure c = Close("R||R_|_R");
  EXPECT_TRUE(c.Perpendicular(0, 2));
}

TEST(Closure, SphericalStaysSphericalWithPerpendicularClauses) {
  // Format section 2: the pairs of R*R*R; 1_|_2; 2_|_3; 1_|_3 show 4.
  const Closure c = Close("R*R*R; 1_|_2; 2_|_3; 1_|_3");
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) {
        EXPECT_EQ(c.DisplayCode(i, j), Relation::kCommonPoint);
      }
    }
  }
  EXPECT_TRUE(c.Perpendicular(0, 1));
}

TEST(Closure, CommonNormalOfTwoDirectionsIsForced) {
  // Format section 2: in R_|_R_|_R; 1_|_3 any axis normal to R1 and R2 is
  // parallel to R3.
  const Closure c = Close("R_|_R_|_R-R; 1_|_3; 4_|_1; 4_|_2");
  EXPECT_TRUE(c.Parallel(2, 3));
}

TEST(Closure, ParallelAxesThroughOnePointAreCoaxial) {
  const Closure c = Close("R*R-R; 1||2");
  EXPECT_TRUE(c.Coaxial(0, 1));
  EXPECT_EQ(c.DisplayCode(0, 1), Relation::kCoaxial);
}

TEST(Closure, CommonPointClassesMergeThroughAnAxis) {
  const Closure c = Close("R*R*R-R; 3*4");
  EXPECT_TRUE(c.CommonPoint(0, 3));
}

TEST(Closure, CoaxialWithPrismaticMeansParallel) {
  const Closure c = Close("R/P");
  EXPECT_TRUE(c.Parallel(0, 1));
  EXPECT_EQ(c.DisplayCode(0, 1), Relation::kParallel);
}

TEST(Closure, ContradictionParallelAndPerpendicular) {
  EXPECT_THROW(Close("R||R_|_R; 1||3"), InvalidMechanism);
}

TEST(Closure, ContradictionFourMutuallyPerpendicularDirections) {
  EXPECT_THROW(Close("R_|_R_|_R_|_R; 1_|_3; 1_|_4; 2_|_4"), InvalidMechanism);
}

TEST(Closure, CommonPointWithPrismaticIsAnError) {
  EXPECT_THROW(Close("R*P"), InvalidMechanism);
}

TEST(Closure, ContradictionNamesTheClause) {
  try {
    Close("R||R_|_R; 1||3");
    FAIL() << "no contradiction";
  } catch (const InvalidMechanism& e) {
    EXPECT_NE(std::string(e.what()).find("leg 1, char 11"), std::string::npos) << e.what();
  }
}

TEST(Closure, CoplanarBaseKeepsLegsApartAcrossTheMechanism) {
  // Format section 4: in a 3-RRC with base coplanar the rotation axes of
  // different legs are known not to be parallel; the P joints of the legs
  // stay normal to the base plane's normal.
  MechanismSpec spec;
  for (int l = 0; l < 3; ++l) spec.legs.push_back(ParseChain("R||R||R||P", "leg"));
  spec.base = ParseArrangementText("coplanar", "base");
  spec.platform = ParseArrangementText("coplanar", "platform");
  const Mechanism m(spec);
  EXPECT_FALSE(m.closure().Parallel(m.Global(0, 1), m.Global(1, 1)));
  EXPECT_EQ(m.closure().DisplayCode(m.Global(0, 3), m.Global(1, 3)), Relation::kCoplanar);
}

TEST(Closure, CoplanarPresetForcedParallelIsAContradiction) {
  MechanismSpec spec;
  for (int l = 0; l < 3; ++l) spec.legs.push_back(ParseChain("R||R", "leg"));
  spec.base = ParseArrangementText("coplanar", "base");
  spec.platform = ParseArrangementText("parallel", "platform");
  try {
    const Mechanism m(spec);
    ADD_FAILURE() << "no contradiction";
  } catch (const InvalidMechanism& e) {
    EXPECT_EQ(std::string(e.what()),
              "platform: parallel between L1.J2 and L2.J2, L1.J2 and L3.J2 contradicts the "
              "other relations (L1.J1 and L2.J1 must not be parallel)");
  }
}

TEST(Closure, ConcurrentPresetMakesASphericalMechanism) {
  MechanismSpec spec;
  for (int l = 0; l < 3; ++l) spec.legs.push_back(ParseChain("R*R*R", "leg"));
  spec.base = ParseArrangementText("concurrent", "base");
  spec.platform = ParseArrangementText("concurrent", "platform");
  const Mechanism m(spec);
  for (int g = 1; g < m.total_joints(); ++g) EXPECT_TRUE(m.closure().CommonPoint(0, g));
}

// What the closers below were compared on: closed, refused, and which
// contradiction messages the refusals showed.
struct CloserComparison {
  int closed = 0;
  int refused = 0;
  bool self_perpendicular = false;
  bool point_with_prismatic = false;

  // TryCloseLeg and CloseLeg on `leg`: they fail together with one message
  // or close to one matrix.
  void Compare(const LegSpec& leg, const std::string& text) {
    std::string why;
    const std::optional<Closure> quiet = TryCloseLeg(leg, &why);
    try {
      const Closure loud = CloseLeg(leg);
      ASSERT_TRUE(quiet.has_value()) << text << ": " << why;
      EXPECT_EQ(ClosedMatrix(*quiet), ClosedMatrix(loud)) << text;
      ++closed;
    } catch (const InvalidMechanism& e) {
      ASSERT_FALSE(quiet.has_value()) << text;
      EXPECT_EQ(why, e.what()) << text;
      self_perpendicular |= why.find("perpendicular to itself") != std::string::npos;
      point_with_prismatic |= why.find("prismatic joint has no meaning") != std::string::npos;
      ++refused;
    }
  }
};

// The non-throwing closer is the throwing one without the exception: random
// chains (every letter, operator and random clauses), and every subset of
// the clauses of a leg whose subsets the generic-plane assumption can
// refuse (the printer's case below). Together they meet each kind of
// contradiction a leg alone can show, so each of those message paths is
// compared (a lost non-parallel needs a preset: see the mechanism test
// below).
TEST(ClosureProperty, TryCloseLegIsCloseLegWithoutTheException) {
  CloserComparison comparison;
  std::mt19937_64 rng(20261218);
  const char* letters[] = {"R", "P", "C", "U", "S"};
  const char* ops[] = {"-", "||", "_|_", "/", "*", "#"};
  for (int trial = 0; trial < 4000; ++trial) {
    std::string chain;
    const int count = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < count; ++i) {
      if (i > 0) chain += ops[rng() % 6];
      chain += letters[rng() % (rng() % 3 == 0 ? 5 : 2)];
    }
    int f = 0;
    for (char c : chain) f += c == 'S' ? 3 : c == 'U' || c == 'C' ? 2 : c == 'R' || c == 'P';
    if (f > kMaxLegJoints) continue;  // ParseChain refuses it
    for (int k = 0, clauses = static_cast<int>(rng() % 4); k < clauses && f > 2; ++k) {
      const int a = static_cast<int>(rng() % f);
      const int b = static_cast<int>(rng() % f);
      if (a != b) chain += "; " + std::to_string(a + 1) + ops[rng() % 6] + std::to_string(b + 1);
    }
    comparison.Compare(ParseChain(chain, "leg 1"), chain);
  }
  const LegSpec full = LegFromMatrix({{8, 2, 1, 2, 5}, {2, 9, 2, 2, 0}, {1, 2, 9, 2, 5},
                                      {2, 2, 2, 8, 2}, {5, 0, 5, 2, 8}},
                                     "leg 1");
  const std::size_t clauses = full.clauses.size();
  for (std::uint32_t subset = 0; subset < (1U << clauses); ++subset) {
    LegSpec leg = full;
    leg.clauses.clear();
    for (std::size_t k = 0; k < clauses; ++k) {
      if ((subset >> k) & 1U) leg.clauses.push_back(full.clauses[k]);
    }
    comparison.Compare(leg, "clause subset " + std::to_string(subset));
  }
  EXPECT_GT(comparison.closed, 1000);
  EXPECT_GT(comparison.refused, 100);
  EXPECT_TRUE(comparison.self_perpendicular);
  EXPECT_TRUE(comparison.point_with_prismatic);
}

// TryCloseMatrix is CloseLeg(LegFromMatrix(matrix)) without the exception,
// on random symmetric matrices (well formed, then malformed ones, whose
// message is MatrixProblem's, the one LegFromMatrix throws).
TEST(ClosureProperty, TryCloseMatrixIsTheMatrixReadAndClosed) {
  std::mt19937_64 rng(18122026);
  int closed = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int f = 1 + static_cast<int>(rng() % 5);
    TopologyMatrix matrix(f, std::vector<int>(f, 0));
    for (int i = 0; i < f; ++i) {
      matrix[i][i] = rng() % 2 ? kRevoluteCode : kPrismaticCode;
      for (int j = i + 1; j < f; ++j) {
        matrix[i][j] = matrix[j][i] = rng() % 3 == 0 ? static_cast<int>(rng() % 6) : 0;
      }
    }
    std::string why;
    const std::optional<Closure> quiet = TryCloseMatrix(matrix, &why);
    try {
      const Closure loud = CloseLeg(LegFromMatrix(matrix, "leg"));
      ASSERT_TRUE(quiet.has_value()) << why;
      EXPECT_EQ(ClosedMatrix(*quiet), ClosedMatrix(loud));
      ++closed;
    } catch (const InvalidMechanism& e) {
      ASSERT_FALSE(quiet.has_value());
      EXPECT_FALSE(why.empty());
      ++refused;
    }
  }
  EXPECT_GT(closed, 1000);
  EXPECT_GT(refused, 100);
  const TopologyMatrix malformed[] = {
      {}, {{8, 1}, {1, 8, 0}}, {{7}}, {{8, 6}, {6, 8}}, {{8, 1}, {2, 8}},
      TopologyMatrix(7, std::vector<int>(7, 0))};
  for (const TopologyMatrix& matrix : malformed) {
    std::string why;
    EXPECT_FALSE(TryCloseMatrix(matrix, &why).has_value());
    const std::string problem = MatrixProblem(matrix, "leg");
    EXPECT_FALSE(problem.empty());
    EXPECT_EQ(why, problem);
    try {
      LegFromMatrix(matrix, "leg");
      ADD_FAILURE() << problem << ": read";
    } catch (const InvalidMechanism& e) {
      EXPECT_EQ(std::string(e.what()), problem);
    }
  }
  EXPECT_EQ(MatrixProblem({{8, 1}, {2, 8}}, "leg 2"),
            "leg 2, matrix row 1, column 2: matrix is not symmetric (1 here, 2 at row 2, "
            "column 1)");
}

}  // namespace
}  // namespace pocsynth::engine
