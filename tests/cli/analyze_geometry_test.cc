// `analyze --json` carries `geometry`: the realisation the numeric results
// are computed on (same seed; its axes give the same numbers again).
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/notation/mechanism_json.h"
#include "engine/numeric/screw_check.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

const std::string kTricept = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/tricept.json";

Eigen::Vector3d Vector(const nlohmann::json& v) {
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

TEST(AnalyzeGeometry, SeedIsTheNumericCheckSeed) {
  const auto run = RunPocsynth("analyze " + ShellQuote(kTricept) + " --json --verify");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_TRUE(json.contains("geometry"));
  EXPECT_EQ(json["geometry"]["seed"], json["numeric"]["seed"]);
  EXPECT_EQ(json["geometry"]["frame"], "base");
  EXPECT_EQ(json["geometry"]["joints"].size(), 21u);
  EXPECT_EQ(json["geometry"]["base"].size(), 4u);
  EXPECT_EQ(json["geometry"]["platform"].size(), 4u);
  EXPECT_EQ(json["geometry"]["joints"][0]["joint"], "L1.J1");
  EXPECT_EQ(json["geometry"]["joints"][2]["type"], "P");
}

TEST(AnalyzeGeometry, AxesGiveTheNumericResultAgain) {
  // Read the printed axes back into a realisation: the screw check on it
  // gives the printed numeric DOF and motion (the geometry is the one the
  // results come from, to the printed precision).
  const auto run = RunPocsynth("analyze " + ShellQuote(kTricept) + " --json --verify");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  const engine::Mechanism m(engine::ReadMechanismFile(kTricept));
  engine::Realisation realisation;
  realisation.seed = json["geometry"]["seed"];
  for (const auto& joint : json["geometry"]["joints"]) {
    engine::Axis axis;
    axis.point = Vector(joint["point"]);
    axis.direction = Vector(joint["direction"]);
    EXPECT_NEAR(axis.direction.norm(), 1.0, 1e-12);
    realisation.axes.push_back(axis);
  }
  const engine::NumericResult numeric = engine::CheckRealisation(m, realisation);
  EXPECT_EQ(numeric.dof, json["numeric"]["dof"]);
  EXPECT_EQ(numeric.t, json["numeric"]["t"]);
  EXPECT_EQ(numeric.r, json["numeric"]["r"]);
  // Base attachments are the first joints' points, platform ones the last.
  EXPECT_EQ(json["geometry"]["base"][3]["point"], json["geometry"]["joints"][18]["point"]);
}

TEST(AnalyzeGeometry, PresentWithoutVerifyToo) {
  const auto with = nlohmann::json::parse(
      RunPocsynth("analyze " + ShellQuote(kTricept) + " --json --verify").out);
  const auto without =
      nlohmann::json::parse(RunPocsynth("analyze " + ShellQuote(kTricept) + " --json").out);
  EXPECT_EQ(with["geometry"], without["geometry"]);
}

}  // namespace
}  // namespace pocsynth
