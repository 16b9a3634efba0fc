// examples/: every literature mechanism of tests/data/reference_mechanisms.json
// is a mechanism file there, listed with its source in examples/published.json,
// and analyses to the published DOF and motion in both engines.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

nlohmann::json Load(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(Examples, EveryReferenceMechanismIsAnExampleWithItsPublishedMobility) {
  const auto references = Load(std::string(POCSYNTH_TEST_DATA_DIR) + "/reference_mechanisms.json");
  const auto published = Load(kExamples + "/published.json");
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& entry : published) by_name[entry["name"]] = entry;
  ASSERT_EQ(references.size(), 28u);
  EXPECT_EQ(published.size(), references.size());
  for (const auto& reference : references) {
    const std::string name = reference["name"];
    ASSERT_EQ(by_name.count(name), 1u) << name << " missing from examples/published.json";
    const auto& listed = by_name[name];
    EXPECT_EQ(listed["source"], reference["source"]) << name;
    EXPECT_EQ(listed["dof"], reference["dof"]) << name;
    const std::string file = kExamples + "/" + std::string(listed["file"]);
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const Mechanism mechanism(ReadMechanismFile(file));
    EXPECT_EQ(mechanism.name(), name);
    const PocResult poc = AnalyzePoc(mechanism);
    EXPECT_EQ(poc.dof, reference["dof"]) << name;
    EXPECT_EQ(poc.t, reference["t"]) << name;
    EXPECT_EQ(poc.r, reference["r"]) << name;
    EXPECT_EQ(poc.label, reference["label"]) << name;
    const NumericResult numeric = CheckNumerically(mechanism);
    EXPECT_TRUE(EnginesAgree(poc, numeric)) << name << ": " << numeric.detail;
  }
}

}  // namespace
}  // namespace pocsynth::engine
