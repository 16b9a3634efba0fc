// The literature reference set (tests/data/reference_mechanisms.json, each
// entry with its source): both engines give the published DOF and (t, r).
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

struct Reference {
  std::string name;
  std::string json;  // the entry, readable as a mechanism file
  int dof, t, r;
};

std::vector<Reference> LoadReferences() {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/reference_mechanisms.json");
  const auto doc = nlohmann::json::parse(in);
  std::vector<Reference> refs;
  for (const auto& entry : doc) {
    nlohmann::json file = {{"name", entry["name"]}, {"legs", entry["legs"]}};
    if (entry.contains("base")) file["base"] = entry["base"];
    if (entry.contains("platform")) file["platform"] = entry["platform"];
    refs.push_back({entry["name"], file.dump(), entry["dof"], entry["t"], entry["r"]});
  }
  return refs;
}

class ReferenceTest : public ::testing::TestWithParam<Reference> {};

TEST_P(ReferenceTest, PocEngineGivesThePublishedMobility) {
  const Reference& ref = GetParam();
  const Mechanism m(ParseMechanismJson(ref.json, ref.name));
  const PocResult poc = AnalyzePoc(m);
  EXPECT_EQ(poc.dof, ref.dof);
  EXPECT_EQ(poc.t, ref.t);
  EXPECT_EQ(poc.r, ref.r);
  EXPECT_EQ(poc.status == PocStatus::kDecided || poc.status == PocStatus::kDegenerateLeg, true)
      << PocStatusName(poc.status);
}

TEST_P(ReferenceTest, NumericCheckGivesThePublishedMobility) {
  const Reference& ref = GetParam();
  const Mechanism m(ParseMechanismJson(ref.json, ref.name));
  const NumericResult numeric = CheckNumerically(m);
  ASSERT_NE(numeric.status, NumericStatus::kAmbiguousRank) << numeric.detail;
  EXPECT_EQ(numeric.dof, ref.dof);
  EXPECT_EQ(numeric.t, ref.t);
  EXPECT_EQ(numeric.r, ref.r);
}

TEST_P(ReferenceTest, EnginesAgreeOnLoops) {
  const Reference& ref = GetParam();
  const Mechanism m(ParseMechanismJson(ref.json, ref.name));
  const PocResult poc = AnalyzePoc(m);
  NumericOptions options;
  options.full_cycle = false;
  const NumericResult numeric = CheckNumerically(m, options);
  ASSERT_EQ(numeric.loops.size(), poc.loops.size());
  for (std::size_t j = 0; j < poc.loops.size(); ++j) {
    EXPECT_EQ(numeric.loops[j], poc.loops[j].xi()) << "loop " << j + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Literature, ReferenceTest, ::testing::ValuesIn(LoadReferences()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name + "_" + std::to_string(info.index);
                         });

TEST(ReferenceSet, HasTheRequiredFamiliesWithSources) {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/reference_mechanisms.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_GE(doc.size(), 20u);
  for (const auto& entry : doc) {
    EXPECT_FALSE(entry["source"].get<std::string>().empty()) << entry["name"];
  }
}

}  // namespace
}  // namespace pocsynth::engine
