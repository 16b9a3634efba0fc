// `pocsynth analyze` end to end: the contract's JSON keys and the human report.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

nlohmann::json AnalyzeJson(const std::string& args) {
  const auto result = RunPocsynth("analyze " + args + " --json");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  return nlohmann::json::parse(result.out);
}

TEST(AnalyzeCommand, TriceptFileHasEveryContractKey) {
  const auto json = AnalyzeJson(ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/tricept.json"));
  EXPECT_EQ(json["name"], "Tricept");
  EXPECT_EQ(json["dof"], 3);
  EXPECT_EQ(json["poc"]["t"], 1);
  EXPECT_EQ(json["poc"]["r"], 2);
  EXPECT_EQ(json["poc"]["label"], "1T2R");
  EXPECT_EQ(json["poc"]["translations"], nlohmann::json({"L4.J3"}));
  EXPECT_EQ(json["poc"]["rotations"], nlohmann::json({"L4.J1", "L4.J2"}));
  ASSERT_EQ(json["legs"].size(), 4u);
  const auto& leg1 = json["legs"][0];
  EXPECT_EQ(leg1["leg"], 1);
  EXPECT_EQ(leg1["joints"], 6);
  EXPECT_EQ(leg1["chain"], "R_|_R-P-R*R*R");
  EXPECT_EQ(leg1["matrix"], nlohmann::json::parse(
      "[[8,2,0,0,0,0],[2,8,0,0,0,0],[0,0,9,0,0,0],[0,0,0,8,4,4],[0,0,0,4,8,4],[0,0,0,4,4,8]]"));
  EXPECT_EQ(leg1["poc"]["label"], "3T3R");
  EXPECT_EQ(json["legs"][3]["poc"]["label"], "1T2R");
  ASSERT_EQ(json["loops"].size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(json["loops"][j]["loop"], j + 1);
    EXPECT_EQ(json["loops"][j]["xi"], 6);
    EXPECT_EQ(json["loops"][j]["xi_t"], 3);
    EXPECT_EQ(json["loops"][j]["xi_r"], 3);
  }
  EXPECT_EQ(json["overconstraints"], 0);
}

TEST(AnalyzeCommand, LegFormEqualsFileForm) {
  const auto from_flags = AnalyzeJson("--leg " + ShellQuote("R||R||R||P") +
                                      " --legs 3 --base coplanar --platform coplanar");
  const auto from_file = AnalyzeJson(ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/3-rrc.json"));
  EXPECT_EQ(from_flags["dof"], 3);
  EXPECT_EQ(from_flags["poc"]["label"], "3T");
  EXPECT_EQ(from_flags["loops"], from_file["loops"]);
  EXPECT_EQ(from_flags["legs"], from_file["legs"]);
  EXPECT_EQ(from_flags["loops"][0]["xi"], 5);
  EXPECT_EQ(from_flags["loops"][1]["xi"], 4);
  EXPECT_EQ(from_flags["overconstraints"], 3);
}

TEST(AnalyzeCommand, MatrixLegOnTheCommandLine) {
  // The seed paper's Table 1(a) U-P leg. Its R1 _|_ P3 holds while R2 does
  // not turn (P3 . R1 = sin q2): the declared topology turns about R1 and
  // slides along P3 (2 DOF, by hand); the closure alone has all 3 joints.
  const auto json = AnalyzeJson("--leg " + ShellQuote("[[8,2,2],[2,8,2],[2,2,9]]"));
  EXPECT_EQ(json["dof"], 2);
  EXPECT_EQ(json["mobility"]["without_relations"]["dof"], 3);
  EXPECT_EQ(json["mobility"]["without_relations"]["label"], "1T2R");
  EXPECT_EQ(json["legs"][0]["poc"]["matrix"], nlohmann::json::parse("[[0,0,1],[1,1,0]]"));
  // Without the relation it is the Tricept's U-P leg, all three joints free.
  const auto free = AnalyzeJson("--leg " + ShellQuote("[[8,2,0],[2,8,2],[0,2,9]]"));
  EXPECT_EQ(free["dof"], 3);
  EXPECT_FALSE(free["mobility"].contains("without_relations"));
}

TEST(AnalyzeCommand, HumanReportNamesDofPocLegsLoopsAndOverconstraints) {
  const auto result = RunPocsynth("analyze " + ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) +
                                                          "/../../examples/tricept.json"));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("DOF: 3"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("1T2R: t || L4.J3; r || L4.J1, L4.J2"), std::string::npos) << result.out;
  // Chains print with U, S, C where the closed relations allow.
  EXPECT_NE(result.out.find("leg 1: U-P-S"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("leg 4: U_|_P"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("loop 3: xi = 6"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Overconstraints: 0"), std::string::npos) << result.out;
}

TEST(AnalyzeCommand, SingleLegIsAccepted) {
  const auto json = AnalyzeJson("--leg " + ShellQuote("P_|_R||R_|_R||R"));
  EXPECT_EQ(json["dof"], 5);
  EXPECT_EQ(json["poc"]["label"], "3T2R");
  EXPECT_TRUE(json["loops"].empty());
}

}  // namespace
}  // namespace pocsynth

namespace pocsynth {
namespace {

TEST(AnalyzeCommand, DirectoryAsFileIsAOneLineInputError) {
  const auto result = testing::RunPocsynth("analyze " + testing::ShellQuote(POCSYNTH_TEST_DATA_DIR));
  EXPECT_EQ(result.status, 2);
  EXPECT_TRUE(result.out.empty());
  EXPECT_NE(result.err.find("is a directory"), std::string::npos) << result.err;
}

TEST(AnalyzeVerify, AddsTheNumericObjectOfTheContract) {
  const auto json = AnalyzeJson("--leg U-P-S --leg U-P-S --leg U-P-S --leg " +
                                testing::ShellQuote("R_|_R_|_P") + " --verify");
  ASSERT_TRUE(json.contains("numeric"));
  const auto& numeric = json["numeric"];
  EXPECT_EQ(numeric["dof"], 3);
  EXPECT_EQ(numeric["t"], 1);
  EXPECT_EQ(numeric["r"], 2);
  EXPECT_EQ(numeric["full_cycle"], true);
  EXPECT_EQ(numeric["agrees"], true);
}

TEST(AnalyzeVerify, WithoutVerifyThereIsNoNumericKey) {
  const auto json = AnalyzeJson("--leg " + testing::ShellQuote("R||R||R||P") +
                                " --legs 3 --base coplanar --platform coplanar");
  EXPECT_FALSE(json.contains("numeric"));
}

TEST(AnalyzeVerify, HumanReportSaysTheEnginesAgree) {
  const auto result = testing::RunPocsynth(
      "analyze --leg " + testing::ShellQuote("R*R*R") +
      " --legs 3 --base concurrent --platform concurrent --verify");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("Numeric check: DOF 3, 3R, regular (full-cycle"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("Engines agree."), std::string::npos) << result.out;
}

// A literature name instead of a notation (issue 26): the example file's
// mechanism, its literature notation printed beside ours.
TEST(AnalyzeCommand, ANameOfExamplesIsTheLiteratureMechanism) {
  const auto json = AnalyzeJson("--mechanism 3-UPU");
  EXPECT_EQ(json["name"], "Tsai 3-UPU translational");
  EXPECT_EQ(json["named"]["literature_notation"], "3-UPU");
  EXPECT_EQ(json["dof"], 3);
  EXPECT_EQ(json["poc"]["label"], "3T");
  const auto text = testing::RunPocsynth("analyze --mechanism Tricept");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Literature notation: 3-UPS + UP; ours: "), std::string::npos)
      << text.out;
  // A short name of several: refused, naming them.
  const auto several = testing::RunPocsynth("analyze --mechanism 3-RRR");
  EXPECT_EQ(several.status, 2);
  EXPECT_NE(several.err.find("names 4 mechanisms of examples/: Planar 3-RRR; Spherical 3-RRR"),
            std::string::npos)
      << several.err;
  // Neither a notation nor a name: both said, on one line.
  const auto neither = testing::RunPocsynth("analyze --mechanism 3-XYZ");
  EXPECT_EQ(neither.status, 2);
  EXPECT_NE(neither.err.find("unknown joint letter 'X' (nor is '3-XYZ' the name of a mechanism"),
            std::string::npos)
      << neither.err;
  EXPECT_EQ(std::count(neither.err.begin(), neither.err.end(), '\n'), 1);
}

// A mechanism with arrangement matrices (the Exechon's coaxial U axes and
// parallel last axes) prints them as relations between legs, and the
// printed notation pasted back is the same mechanism (cli-contract.md,
// "Mixed legs").
TEST(AnalyzeCommand, NotationWithRelationsBetweenLegsPastesBack) {
  const auto named = testing::RunPocsynth("analyze --mechanism Exechon");
  ASSERT_EQ(named.status, 0) << named.err;
  const std::string ours = "; ours: ";
  const std::size_t from = named.out.find(ours) + ours.size();
  const std::string notation = named.out.substr(from, named.out.find(" (examples/", from) - from);
  EXPECT_EQ(notation,
            "R_|_R_|_P_|_R; 2||4 x2 + R*R*R-P_|_R, L1.J1 = L2.J1 coaxial, L1.J4 = L2.J4 parallel");
  const auto file = AnalyzeJson("--mechanism Exechon");
  const auto pasted = AnalyzeJson("--mechanism " + testing::ShellQuote(notation));
  for (const char* key : {"dof", "poc", "loops", "overconstraints"}) {
    EXPECT_EQ(pasted[key], file[key]) << key;
  }
}

// The built schemes lead analyze's list (issue 26): the legs' P of 3-RPS,
// Tsai's 3-UPU and the 6-UPS, the three UPS legs' P of the Tricept, the
// Exechon's three P, the base P of the 3-PRS, the base R of the planar and
// the spherical 3-RRR (the literature's, examples/published.json).
TEST(AnalyzeActuation, TheBuiltSchemeLeadsTheList) {
  const std::pair<const char*, const char*> built[] = {
      {"3-RPS", "L1.J2,L2.J2,L3.J2"},
      {"Tsai 3-UPU", "L1.J3,L2.J3,L3.J3"},
      {"Tricept", "L1.J3,L2.J3,L3.J3"},
      {"Exechon", "L1.J3,L2.J3,L3.J4"},
      {"Planar 3-RRR", "L1.J1,L2.J1,L3.J1"},
      {"3-PRS", "L1.J1,L2.J1,L3.J1"},
      {"6-UPS", "L1.J3,L2.J3,L3.J3,L4.J3,L5.J3,L6.J3"},
      {"Spherical 3-RRR", "L1.J1,L2.J1,L3.J1"}};
  for (const auto& [name, motors] : built) {
    const auto run = testing::RunPocsynth("analyze --mechanism " + testing::ShellQuote(name));
    ASSERT_EQ(run.status, 0) << run.err;
    const std::size_t list = run.out.find("the engineers' choice first, the others by position:\n");
    ASSERT_NE(list, std::string::npos) << run.out;
    const std::size_t line = run.out.find('\n', list) + 1;
    EXPECT_EQ(run.out.substr(line, run.out.find("  (", line) - line), std::string("  ") + motors)
        << name;
  }
}

// The parasitic motion spelled out (issue 26): 3-RPS's centre moves in x and
// y with its tilts, its torsion stays zero; nothing follows in a 3T motion.
TEST(AnalyzeCommand, NamesTheParasiticMotion) {
  const auto text = testing::RunPocsynth(
      "analyze " + testing::ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) +
                                       "/../../examples/3-rps-hunt.json"));
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Parasitic motion: x and y follow rx and ry (driven: z, rx and ry; "),
            std::string::npos)
      << text.out;
  const auto json = AnalyzeJson("--mechanism Tricept");
  const auto& parasitic = json["parasitic"];
  EXPECT_EQ(parasitic["decided"], true);
  EXPECT_EQ(parasitic["frame"], "presentation");
  EXPECT_EQ(parasitic["driving"], nlohmann::json::parse(R"(["z", "rx", "ry"])"));
  EXPECT_EQ(parasitic["following"][2]["coordinate"], "rz");
  EXPECT_EQ(parasitic["following"][2]["on"], nlohmann::json::parse(R"(["rx", "ry"])"));
  EXPECT_TRUE(AnalyzeJson("--mechanism 3-UPU")["parasitic"].is_null());
}

// A row whose first realisations disagree (v6 row 874019 of the 5-joint
// catalogue): the vote over realisations decides it, and analyze says so.
TEST(AnalyzeVerify, SaysWhenAVoteOverRealisationsDecided) {
  const std::string row = "--mechanism " + testing::ShellQuote(
      "3-P_|_R||R-R||R; 1_|_4, base coplanar, platform orthogonal") + " --verify";
  const auto json = AnalyzeJson(row);
  EXPECT_EQ(json["realisation_vote"]["poc"]["samples"], 7);
  EXPECT_EQ(json["realisation_vote"]["numeric"]["samples"], 7);
  EXPECT_GT(2 * json["realisation_vote"]["numeric"]["agreeing"].get<int>(), 7);
  EXPECT_EQ(json["numeric"]["agrees"], true);
  const auto text = testing::RunPocsynth("analyze " + row);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Realisations: the first ones left the result in doubt, a vote over 7 "
                          "decided it"),
            std::string::npos)
      << text.out;
  // An agreeing regular result needs none: samples 1, no line.
  const auto tsai = AnalyzeJson("--leg " + testing::ShellQuote("R*R*R") +
                                " --legs 3 --base concurrent --platform concurrent --verify");
  EXPECT_EQ(tsai["realisation_vote"]["poc"]["samples"], 1);
}

}  // namespace
}  // namespace pocsynth

namespace pocsynth {
namespace {

// Issue 13 as a user meets it: the concurrent 6-UPS with its six P driven.
TEST(AnalyzeActuation, ConcurrentSixUpsLeavesThreeRotationsUncontrolled) {
  const auto result = testing::RunPocsynth(
      "analyze --leg U-P-S --legs 6 --platform concurrent --actuated L1.J3,L2.J3,L3.J3,L4.J3,L5.J3,L6.J3");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("Driven L1.J3,L2.J3,L3.J3,L4.J3,L5.J3,L6.J3: invalid: 3 platform DOF "
                            "uncontrolled with them locked (3R: r || any)"),
            std::string::npos)
      << result.out;
  const auto json = nlohmann::json::parse(
      testing::RunPocsynth("analyze --json --leg U-P-S --legs 6 --platform concurrent "
                           "--actuated 3/3/3/3/3/3")
          .out);
  const auto& given = json["actuation"]["given"];
  EXPECT_EQ(given["valid"], false);
  EXPECT_EQ(given["uncontrolled"], 3);
  EXPECT_EQ(given["joints"].size(), 6u);
  EXPECT_EQ(given["uncontrolled_motion"]["label"], "3R");
}

TEST(AnalyzeActuation, TriceptListsItsSchemesBestFirst) {
  const auto result = testing::RunPocsynth(
      "analyze --json " + testing::ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) +
                                              "/../../examples/tricept.json"));
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  const auto& actuation = json["actuation"];
  EXPECT_EQ(actuation["decided"], true);
  // 3 DOF on 4 legs: other shapes, some leg without a motor.
  EXPECT_EQ(actuation["platform_dof"], 3);
  EXPECT_EQ(actuation["per_leg"], false);
  for (const auto& scheme : actuation["schemes"]) EXPECT_EQ(scheme.size(), 3u);
  ASSERT_GT(actuation["schemes"].size(), 1u);
  EXPECT_EQ(actuation["schemes"][0].size(), 3u);
  EXPECT_EQ(actuation["scheme_count"].get<int>() >= static_cast<int>(actuation["schemes"].size()),
            true);
  // The three UPS prismatic joints drive it.
  const auto check = testing::RunPocsynth(
      "analyze --json --actuated L1.J3,L2.J3,L3.J3 " +
      testing::ShellQuote(std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/tricept.json"));
  EXPECT_EQ(nlohmann::json::parse(check.out)["actuation"]["given"]["valid"], true);
}

TEST(AnalyzeActuation, BadDrivenJointsAreOneLineErrorsWithStatusTwo) {
  for (const std::string actuated :
       {"L4.J1", "L1.J9", "L1.J1,L1.J1", "1/1", "x", "L1.J1;L2.J1"}) {
    const auto result = testing::RunPocsynth("analyze --leg 'R||R||R' --legs 3 --base parallel "
                                             "--platform parallel --actuated " +
                                             testing::ShellQuote(actuated));
    EXPECT_EQ(result.status, 2) << actuated;
    EXPECT_TRUE(result.out.empty()) << actuated;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find("--actuated"), std::string::npos) << result.err;
  }
}

}  // namespace
}  // namespace pocsynth
