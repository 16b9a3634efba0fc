// `pocsynth enumerate` and `pocsynth query` end to end: the families type
// synthesis must find, thread-count independence, refusal and resume after
// Ctrl-C and kill -9, and stored results that `analyze` reproduces.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

class EnumerateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pocsynth_enumerate_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Db(const std::string& name) const { return (dir_ / name).string(); }

  std::string Digest(const std::string& db) {
    const auto result = RunPocsynth("query --all --db " + ShellQuote(db) + " --csv");
    EXPECT_EQ(result.status, 0) << result.err;
    return result.out;
  }

  std::filesystem::path dir_;
};

std::string Canonical(const std::string& chain) {
  return engine::PrintChain(engine::CloseLeg(engine::ParseChain(chain, "leg 1")));
}

// Every pair's display code over all joints: equal closures are the same
// mechanism, which the catalogue stores once (under the first preset pair
// that gives it: planar 3-RRR with "platform parallel" already has a parallel
// base).
std::vector<int> ClosureOf(const std::string& chain, int legs, const std::string& base,
                           const std::string& platform) {
  engine::MechanismSpec spec;
  for (int l = 0; l < legs; ++l) spec.legs.push_back(engine::ParseChain(chain, "leg"));
  spec.base = engine::ParseArrangementText(base, "base");
  spec.platform = engine::ParseArrangementText(platform, "platform");
  const engine::Mechanism m(spec);
  std::vector<int> codes;
  for (int a = 0; a < m.total_joints(); ++a) {
    for (int b = a + 1; b < m.total_joints(); ++b) {
      codes.push_back(static_cast<int>(m.closure().DisplayCode(a, b)));
    }
  }
  return codes;
}

// True when `rows` (query --json) holds three copies of `chain` whose
// closure is that of the given presets.
bool Contains(const nlohmann::json& rows, const std::string& chain, const std::string& base,
              const std::string& platform) {
  const std::string canonical = Canonical(chain);
  const auto wanted = ClosureOf(chain, 3, base, platform);
  for (const auto& row : rows) {
    bool all = row["legs"].size() == 3;
    for (const auto& leg : row["legs"]) all &= leg["chain"] == canonical;
    if (all && ClosureOf(canonical, 3, row["base"], row["platform"]) == wanted) return true;
  }
  return false;
}

nlohmann::json Query(const std::string& db, const std::string& filter) {
  const auto result = RunPocsynth("query --db " + ShellQuote(db) + " " + filter + " --json");
  EXPECT_EQ(result.status, 0) << result.err;
  return nlohmann::json::parse(result.out);
}

TEST_F(EnumerateTest, FindsTheFamiliesOfFourJointLegs) {
  const std::string db = Db("c.db");
  const auto run = RunPocsynth("enumerate --db " + ShellQuote(db) +
                               " --legs 3 --max-joints 4 --verify none");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("mechanisms by POC label"), std::string::npos) << run.out;
  const auto t3 = Query(db, "--poc 3T --legs 3");
  EXPECT_TRUE(Contains(t3, "R||R||R||P", "coplanar", "coplanar"));  // 3-RRC (seed paper)
  EXPECT_TRUE(Contains(t3, "P||R||R||R", "orthogonal", "general"));  // Cartesian 3-PRRR
  const auto planar = Query(db, "--poc 2T1R --legs 3");
  EXPECT_TRUE(Contains(planar, "R||R||R", "parallel", "parallel"));        // planar 3-RRR
  EXPECT_TRUE(Contains(planar, "R_|_P_|_R; 1||3", "parallel", "general"));  // planar 3-RPR
  const auto spherical = Query(db, "--poc 3R --legs 3");
  EXPECT_TRUE(Contains(spherical, "R*R*R", "concurrent", "concurrent"));  // spherical 3-RRR
  const auto schoenflies = Query(db, "--poc 3T1R --legs 3");
  EXPECT_TRUE(Contains(schoenflies, "R||R||R||P", "parallel", "general"));
  // Every row of the 3T answer is a 3T row with DOF >= 3, simplest first.
  int previous_joints = 0;
  for (const auto& row : t3) {
    EXPECT_EQ(row["poc"]["label"], "3T");
    EXPECT_GE(row["joints"].get<int>(), previous_joints);
    previous_joints = row["joints"];
  }
}

TEST_F(EnumerateTest, SameCatalogueWithOneAndTwoThreads) {
  const auto one = RunPocsynth("enumerate --db " + ShellQuote(Db("one.db")) +
                               " --legs 2-3 --max-joints 3 --threads 1");
  const auto two = RunPocsynth("enumerate --db " + ShellQuote(Db("two.db")) +
                               " --legs 2-3 --max-joints 3 --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string digest = Digest(Db("one.db"));
  EXPECT_GT(digest.size(), 1000u);
  EXPECT_EQ(digest, Digest(Db("two.db")));
}

TEST_F(EnumerateTest, RefusesASecondRunWithoutResume) {
  const std::string db = Db("c.db");
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) + " --legs 3 --max-joints 2").status, 0);
  const auto again = RunPocsynth("enumerate --db " + ShellQuote(db) + " --legs 3 --max-joints 2");
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(again.out.empty());
  EXPECT_NE(again.err.find("resume"), std::string::npos) << again.err;
  const auto other = RunPocsynth("enumerate --db " + ShellQuote(db) +
                                 " --legs 2 --max-joints 2 --resume");
  EXPECT_EQ(other.status, 2) << "resuming with other parameters must be refused";
}

// Starts `enumerate --db db args` in the background, waits until its first
// batch is committed (rows visible to a reader), sends `signal`, waits.
void InterruptRun(const std::string& db, const std::string& args, const std::string& signal) {
  const std::string bin = POCSYNTH_BINARY;
  const std::string script =
      "(" + bin + " enumerate --db " + ShellQuote(db) + args + " >/dev/null 2>&1 & pid=$!; " +
      "for i in $(seq 600); do sleep 0.05; n=$(" + bin + " query --all --db " + ShellQuote(db) +
      " --csv 2>/dev/null | wc -l); [ \"$n\" -gt 1 ] && break; done; kill -" + signal +
      " $pid; wait $pid) 2>/dev/null";
  std::system(script.c_str());
}

TEST_F(EnumerateTest, KillNineThenResumeGivesTheUninterruptedCatalogue) {
  const std::string args = " --legs 2-4 --max-joints 4 --verify none --threads 2";
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(Db("whole.db")) + args).status, 0);
  InterruptRun(Db("killed.db"), args, "9");
  const auto partial = Query(Db("killed.db"), "");
  const auto whole = Query(Db("whole.db"), "");
  EXPECT_LT(partial.size(), whole.size()) << "the run finished before the kill";
  const auto resumed = RunPocsynth("enumerate --db " + ShellQuote(Db("killed.db")) + args + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Digest(Db("killed.db")), Digest(Db("whole.db")));
}

TEST_F(EnumerateTest, CtrlCStopsCleanlyAndResumes) {
  const std::string args = " --legs 2-4 --max-joints 4 --verify none --threads 2";
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(Db("whole.db")) + args).status, 0);
  InterruptRun(Db("stopped.db"), args, "INT");
  const auto partial = Query(Db("stopped.db"), "");
  const auto whole = Query(Db("whole.db"), "");
  EXPECT_LT(partial.size(), whole.size()) << "the run finished before Ctrl-C";
  const auto resumed = RunPocsynth("enumerate --db " + ShellQuote(Db("stopped.db")) + args + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Digest(Db("stopped.db")), Digest(Db("whole.db")));
}

TEST_F(EnumerateTest, StoredNotationReproducesTheStoredResultInAnalyze) {
  const std::string db = Db("c.db");
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) + " --legs 2-3 --max-joints 3").status, 0);
  const auto rows = Query(db, "");
  ASSERT_GT(rows.size(), 100u);
  for (std::size_t i = 0; i < rows.size(); i += rows.size() / 40) {
    const auto& row = rows[i];
    std::string args = "analyze --json";
    for (const auto& leg : row["legs"]) args += " --leg " + ShellQuote(leg["chain"]);
    args += " --base " + std::string(row["base"]) + " --platform " + std::string(row["platform"]);
    const auto result = RunPocsynth(args);
    ASSERT_EQ(result.status, 0) << args << ": " << result.err;
    const auto analysed = nlohmann::json::parse(result.out);
    EXPECT_EQ(analysed["dof"], row["dof"]) << row["notation"];
    EXPECT_EQ(analysed["poc"]["label"], row["poc"]["label"]) << row["notation"];
  }
}

TEST_F(EnumerateTest, QueryJsonHasTheContractKeys) {
  const std::string db = Db("c.db");
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) + " --legs 3 --max-joints 3").status, 0);
  // --all: with legs of up to 3 joints every 3T row is a P-P-P variant,
  // which the default listing hides (legs of prismatic joints only).
  EXPECT_TRUE(Query(db, "--poc 3T").empty());
  const auto rows = Query(db, "--all --poc 3T --limit 3");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    for (const char* key : {"id", "dof", "poc", "base", "platform", "notation", "legs"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
    EXPECT_TRUE(row["legs"][0].contains("chain"));
    EXPECT_TRUE(row["legs"][0].contains("matrix"));
    ASSERT_TRUE(row.contains("numeric"));  // mobile rows are verified by default
    EXPECT_EQ(row["numeric"]["agrees"], true);
  }
  // The human listing counts in the right number.
  for (const auto& [limit, count] : {std::pair{"1", "\n1 mechanism\n"}, std::pair{"2", "\n2 mechanisms\n"}}) {
    const auto text =
        RunPocsynth("query --db " + ShellQuote(db) + " --all --poc 3T --limit " + limit);
    EXPECT_NE(text.out.find(count), std::string::npos) << text.out;
  }
}

TEST_F(EnumerateTest, TargetCatalogueIsTheSameWithAndWithoutTheScreen) {
  // --target stores the target's rows only; the screen drops, before any
  // realisation, candidates whose first-order POC has fewer rotations or
  // translations, and the catalogue stays the same (issue 24).
  std::map<std::string, std::string> digest;
  for (const std::string screen : {"on", "off"}) {
    const std::string db = Db(screen + ".db");
    const auto run = RunPocsynth("enumerate --db " + ShellQuote(db) +
                                 " --target 1R2T --legs 3 --max-joints 3 --screen " + screen);
    ASSERT_EQ(run.status, 0) << run.err;
    std::smatch dropped;
    ASSERT_TRUE(std::regex_search(
        run.out, dropped,
        std::regex("by the target 2T1R: [0-9]+ stored \\(their platform motion is 2T1R\\), "
                   "[0-9]+ of another motion not stored, ([0-9]+) dropped by the symbolic screen")))
        << run.out;
    EXPECT_EQ(dropped[1] == "0", screen == "off") << run.out;
    digest[screen] = Digest(db);
    const auto rows = Query(db, "--all");
    EXPECT_GT(rows.size(), 10u);  // 25 at this writing
    for (const auto& row : rows) EXPECT_EQ(row["poc"]["label"], "2T1R") << row;
  }
  EXPECT_EQ(digest["on"], digest["off"]);
  const auto bad = RunPocsynth("enumerate --db " + ShellQuote(Db("bad.db")) +
                               " --legs 3 --max-joints 2 --screen maybe");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--screen 'maybe': expected on, off or compare"), std::string::npos)
      << bad.err;
}

TEST_F(EnumerateTest, TargetDrivenSynthesisFindsTheTricept) {
  // Generated legs of up to 3 joints plus the designer's U-P-S (6 joints; all
  // 6-joint legs would take minutes to generate): 3 x U-P-S + R_|_R_|_P is
  // among the 1T2R mechanisms, DOF 3, and verified by the screw check.
  const std::string db = Db("t.db");
  const auto run = RunPocsynth("enumerate --db " + ShellQuote(db) +
                               " --target 1T2R --legs 4 --max-joints 3 --with-leg U-P-S");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = Query(db, "--poc 1T2R --legs 4");
  const std::string ups = Canonical("U-P-S"), up = Canonical("R_|_R_|_P");
  bool found = false;
  for (const auto& row : rows) {
    const auto& legs = row["legs"];
    if (legs[0]["chain"] == ups && legs[1]["chain"] == ups && legs[2]["chain"] == ups &&
        legs[3]["chain"] == up) {
      found = true;
      EXPECT_EQ(row["dof"], 3);
      EXPECT_EQ(row["numeric"]["agrees"], true);
      // The mixed-leg notation pastes back, and the row analyses again.
      EXPECT_EQ(std::string(row["notation"]).rfind("U-P-S x3 + U_|_P", 0), 0u) << row["notation"];
      for (const std::string& args :
           {"--mechanism " + ShellQuote(row["notation"]),
            "--db " + ShellQuote(db) + " --id " + std::to_string(row["id"].get<int>())}) {
        const auto again = RunPocsynth("analyze --json " + args);
        ASSERT_EQ(again.status, 0) << args << ": " << again.err;
        const auto analysed = nlohmann::json::parse(again.out);
        EXPECT_EQ(analysed["dof"], 3) << args;
        EXPECT_EQ(analysed["poc"]["label"], "1T2R") << args;
        EXPECT_EQ(analysed["loops"].size(), 3u) << args;
      }
    }
    // Every mixed row is 1T2R by the POC rules (the query's filter).
    EXPECT_EQ(row["poc"]["label"], "1T2R");
  }
  EXPECT_TRUE(found);
}

/// Issue 12's platform-orientation legs and the base preset of their 3T
/// mechanisms (the peer catalogue's).
const std::pair<const char*, const char*> kOrientationLegs[] = {
    {"P-R||R_|_R_|_R; 2||5", "parallel"}, {"P_|_R_|_R||R||R; 1||3", "coplanar"}};

TEST_F(EnumerateTest, PlatformOrientationLegsGiveTranslationalMechanisms) {
  // Issue 12's two 5-joint legs, whose non-neighbour relation holds while
  // the platform keeps its orientation (leg_invariant = 0): as designer legs
  // beside the generated ones of up to 2 joints (the whole 5-joint job is
  // FiveJointFamilies), they give 3-leg 3T mechanisms, the first with a
  // parallel base, the second with a coplanar one (with a parallel base it
  // is 3T1R), verified by the screw check. The default query hides them: one
  // joint per leg never moves (degenerate geometry), so --all.
  const std::string db = Db("orientation.db");
  const auto run = RunPocsynth("enumerate --db " + ShellQuote(db) +
                               " --legs 3 --max-joints 2 --with-leg 'P-R||R_|_R_|_R; 2||5'"
                               " --with-leg 'P_|_R_|_R||R||R; 1||3'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = Query(db, "--poc 3T --legs 3 --all");
  for (const auto& [chain, base] : kOrientationLegs) {
    EXPECT_TRUE(Contains(rows, chain, base, "general")) << chain << ", base " << base;
  }
  for (const auto& row : rows) EXPECT_EQ(row["numeric"]["agrees"], true) << row["notation"];
}

TEST_F(EnumerateTest, FiveJointFamilies) {
  if (std::getenv("POCSYNTH_LONG_TESTS") == nullptr) {
    GTEST_SKIP() << "the 3-leg, 5-joint catalogue takes minutes: set POCSYNTH_LONG_TESTS=1";
  }
  const std::string db = Db("c5.db");
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) +
                        " --legs 3 --max-joints 5 --verify none").status, 0);
  EXPECT_TRUE(Contains(Query(db, "--poc 3T --legs 3"), "R_|_R-P-R_|_R; 1||5; 2||4", "coplanar",
                       "coplanar"));  // Tsai's 3-UPU
  EXPECT_TRUE(Contains(Query(db, "--poc 1T2R --legs 3"), "R_|_P-S", "coplanar", "general"));  // 3-RPS
  // Platform-orientation legs are generated.
  const auto translational = Query(db, "--poc 3T --legs 3 --all");
  for (const auto& [chain, base] : kOrientationLegs) {
    EXPECT_TRUE(Contains(translational, chain, base, "general")) << chain << ", base " << base;
  }
}

}  // namespace
}  // namespace pocsynth
