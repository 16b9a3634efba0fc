// Known limits (tests/data/known_limits.json): the POC result says it could
// not decide, and the numeric check says why, instead of guessing.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

TEST(KnownLimits, EveryExampleIsMarkedUndecided) {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/known_limits.json");
  const auto doc = nlohmann::json::parse(in);
  int examples = 0;
  for (const auto& limit : doc["limits"]) {
    ASSERT_FALSE(limit["reason"].get<std::string>().empty());
    for (const auto& example : limit["examples"]) {
      const Mechanism m(ParseMechanismJson(example.dump(), "known limit"));
      EXPECT_EQ(AnalyzePoc(m).status, PocStatus::kUndecidedGeometry) << example.dump();
      EXPECT_EQ(CheckNumerically(m).status, NumericStatus::kNoGeometry) << example.dump();
      ++examples;
    }
  }
  EXPECT_GE(examples, 2);
}

}  // namespace
}  // namespace pocsynth::engine
