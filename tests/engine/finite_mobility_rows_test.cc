// Finite mobility on the rows that schema v1 stored with first-order results
// and marked not full-cycle (tests/data/v1_not_full_cycle_rows.json, drawn
// from a v1 catalogue; its "source" says how): the two routes agree on the
// finite result wherever both decide it.
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

TEST(FiniteMobilityRows, RoutesAgreeOnTheRowsV1MarkedNotFullCycle) {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/v1_not_full_cycle_rows.json");
  const auto doc = nlohmann::json::parse(in);
  std::map<std::string, int> by_class;
  int compared = 0, agree = 0, lower = 0;
  for (const auto& row : doc["rows"]) {
    const std::string text = row["notation"];
    const Mechanism m(SpecFromTexts(row["legs"].get<std::vector<std::string>>(), row["base"],
                                    row["platform"]));
    const PocResult poc = AnalyzePoc(m);
    const NumericResult numeric = CheckNumerically(m);
    // v1's figures were the first-order ones.
    EXPECT_EQ(poc.mobility.instantaneous_dof, row["v1_dof"].get<int>()) << text;
    ++by_class[MobilityClassName(poc.mobility.mobility_class)];
    if (poc.mobility.mobility_class != MobilityClass::kRegular) {
      // Not regular: the finite DOF is below the first-order one.
      EXPECT_LT(poc.dof, poc.mobility.instantaneous_dof) << text;
      ++lower;
    }
    if (!EnginesComparable(poc, numeric)) continue;
    ++compared;
    if (EnginesAgree(poc, numeric)) {
      ++agree;
    } else {
      ADD_FAILURE() << fmt::format("{}: POC DOF {} {} ({}), numeric DOF {} {} ({})", text,
                                   poc.dof, poc.label,
                                   MobilityClassName(poc.mobility.mobility_class), numeric.dof,
                                   numeric.label, MobilityClassName(numeric.finite.mobility_class));
    }
  }
  std::string classes;
  for (const auto& [name, n] : by_class) classes += fmt::format(" {}:{}", name, n);
  std::printf("v1 not-full-cycle rows: %d compared, %d agree; POC-route classes:%s; %d with a "
              "finite DOF below v1's\n",
              compared, agree, classes.c_str(), lower);
  // The rest are shaky rows whose sampled motion breaks a declared relation
  // (coplanar classes that the closure joins across legs): not compared.
  EXPECT_GE(compared, 40);
  // The sample holds shaky rows: v1 stored them as mobile.
  EXPECT_GE(by_class["shaky"], 5);
}

}  // namespace
}  // namespace pocsynth::engine
