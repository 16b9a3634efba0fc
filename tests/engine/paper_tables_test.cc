// Table 1 (legs) and Table 2 (sub-chains) of the seed paper: every row's POC
// matrix, from matrix input and from chain input.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

struct PaperCase {
  std::string id;
  TopologyMatrix matrix;
  std::string chain;
  std::vector<int> poc_t;
  std::vector<int> poc_r;
};

std::vector<PaperCase> LoadCases() {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/paper_subchains.json");
  const auto doc = nlohmann::json::parse(in);
  std::vector<PaperCase> cases;
  for (const auto& c : doc["cases"]) {
    cases.push_back({c["id"], c["matrix"].get<TopologyMatrix>(), c["chain"],
                     c["poc"][0].get<std::vector<int>>(), c["poc"][1].get<std::vector<int>>()});
  }
  return cases;
}

LegPoc SingleLegPoc(const LegSpec& leg) {
  MechanismSpec spec;
  spec.legs.push_back(leg);
  const Mechanism mechanism(spec);
  return AnalyzePoc(mechanism).legs.at(0);
}

class PaperTableTest : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperTableTest, MatrixInputGivesPrintedPocMatrix) {
  const PaperCase& c = GetParam();
  const LegPoc poc = SingleLegPoc(LegFromMatrix(c.matrix, "leg 1"));
  EXPECT_EQ(poc.matrix.t, c.poc_t);
  EXPECT_EQ(poc.matrix.r, c.poc_r);
}

TEST_P(PaperTableTest, ChainInputGivesPrintedPocMatrix) {
  const PaperCase& c = GetParam();
  const LegPoc poc = SingleLegPoc(ParseChain(c.chain, "leg 1"));
  EXPECT_EQ(poc.matrix.t, c.poc_t);
  EXPECT_EQ(poc.matrix.r, c.poc_r);
}

TEST_P(PaperTableTest, ChainClosesToThePrintedTopologyMatrix) {
  const PaperCase& c = GetParam();
  EXPECT_EQ(ClosedMatrix(CloseLeg(ParseChain(c.chain, "leg 1"))), c.matrix);
}

TEST_P(PaperTableTest, DimensionsMatchTheMatrixRows) {
  // xi_t and xi_r are the row sums of the printed matrix (rule ⑤).
  const PaperCase& c = GetParam();
  const LegPoc poc = SingleLegPoc(LegFromMatrix(c.matrix, "leg 1"));
  int t = 0, r = 0;
  for (int v : c.poc_t) t += v;
  for (int v : c.poc_r) r += v;
  EXPECT_EQ(poc.xi_t(), t);
  EXPECT_EQ(poc.xi_r(), r);
}

INSTANTIATE_TEST_SUITE_P(SeedPaper, PaperTableTest, ::testing::ValuesIn(LoadCases()),
                         [](const auto& info) {
                           std::string name = info.param.id;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(PaperTable, HasAllFifteenSubChainsAndFourLegs) {
  int table1 = 0, table2 = 0;
  for (const auto& c : LoadCases()) {
    table1 += c.id.rfind("table1", 0) == 0;
    table2 += c.id.rfind("table2", 0) == 0;
  }
  EXPECT_EQ(table1, 4);
  EXPECT_EQ(table2, 15);
}

TEST(LegProcedure, RecognisesTheSubChainsOfThePaperExample) {
  // Paper, "Automatic POC generation of legs": P_|_R||R_|_R||R is one G3
  // (P_|_R||R) and one G2 (R||R).
  const Closure leg = CloseLeg(ParseChain("P_|_R||R_|_R||R; 1||4", "leg 1"));
  const auto chains = RecogniseSubChains(leg, 0, leg.size());
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(chains[0].kind, SubChainKind::kG3);
  EXPECT_EQ(chains[0].first, 0);
  EXPECT_EQ(chains[1].kind, SubChainKind::kG2);
  EXPECT_EQ(chains[1].first, 3);
}

TEST(LegProcedure, RotationParallelToAnEarlierOneBecomesATranslation) {
  // R-R||R: R3 adds no rotation direction; its motion is a translation
  // normal to R2 (rule ④ generalised): 1T2R, 3 independent outputs.
  const LegPoc poc = SingleLegPoc(ParseChain("R-R||R", "leg 1"));
  EXPECT_EQ(poc.xi_t(), 1);
  EXPECT_EQ(poc.xi_r(), 2);
  EXPECT_FALSE(poc.degenerate);
}

TEST(LegProcedure, FourParallelRevolutesAreDegenerate) {
  const LegPoc poc = SingleLegPoc(ParseChain("R||R||R||R", "leg 1"));
  EXPECT_EQ(poc.xi_t() + poc.xi_r(), 3);
  EXPECT_TRUE(poc.degenerate);
}

}  // namespace
}  // namespace pocsynth::engine
