// Habits of the program: --version, --help with defaults and an example,
// the plan of an enumeration run on default limits, one-line errors for what
// the format cannot express.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

TEST(ProgramHabits, VersionPrintsTheVersion) {
  const auto result = RunPocsynth("--version");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(std::regex_search(result.out, std::regex("^pocsynth [0-9]+\\.[0-9]+")))
      << result.out;
}

TEST(ProgramHabits, EveryHelpShowsDefaultsAndAnExample) {
  for (const std::string command :
       {"", "analyze", "enumerate", "query", "merge", "bench", "draw", "export", "report"}) {
    const auto result = RunPocsynth(command + " --help");
    EXPECT_EQ(result.status, 0) << command;
    // Each command's examples are its own, not another command's.
    EXPECT_TRUE(std::regex_search(
        result.out, std::regex("Examples?:\n  pocsynth " + (command.empty() ? "" : command + " "))))
        << command << result.out;
  }
  const auto enumerate = RunPocsynth("enumerate --help").out;
  EXPECT_NE(enumerate.find("catalogue.db"), std::string::npos) << enumerate;  // --db default
  EXPECT_NE(enumerate.find("mobile"), std::string::npos) << enumerate;        // --verify default
  const auto query = RunPocsynth("query --help").out;
  EXPECT_NE(query.find("default: the listed rows: their declared relations kept by a motion, "
                       "mobile, of a generic geometry, decided, regular"),
            std::string::npos)
      << query;
}

TEST(ProgramHabits, EnumerateOnDefaultLimitsSaysWhatItRuns) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pocsynth_habits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string db = (dir / "c.db").string();
  // --legs left at its default (3): the plan comes first, with the counts the
  // summary reports afterwards.
  const auto run = RunPocsynth("enumerate --db " + ShellQuote(db) + " --max-joints 2");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run.status, 0) << run.err;
  std::smatch plan;
  ASSERT_TRUE(std::regex_search(
      run.out, plan,
      std::regex("^pocsynth enumerate: --legs 3 --max-joints 2: ([0-9]+) legs of 1..2 joints, "
                 "([0-9]+) candidates")))
      << run.out;
  std::smatch summary;
  ASSERT_TRUE(std::regex_search(run.out, summary, std::regex("this run: ([0-9]+) candidates")));
  EXPECT_EQ(plan[2], summary[1]);
  EXPECT_NE(run.out.find(": " + std::string(plan[1]) + " legs ("), std::string::npos) << run.out;
  // With both limits given, nothing is announced.
  const auto quiet = RunPocsynth("enumerate --db " + ShellQuote(db + "2") +
                                 " --legs 2 --max-joints 2");
  std::filesystem::remove(db + "2");
  EXPECT_EQ(quiet.out.find("pocsynth enumerate:"), std::string::npos) << quiet.out;
}

TEST(ProgramHabits, ParallelogramsAreNamedAsNotSupported) {
  for (const std::string args : {"analyze --leg P-R-Pa-R", "analyze --mechanism '3-P-R-Pa-R'"}) {
    const auto result = RunPocsynth(args);
    EXPECT_EQ(result.status, 2) << args;
    EXPECT_TRUE(result.out.empty());
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find("parallelogram joints ('Pa') are not supported"), std::string::npos)
        << result.err;
  }
}

TEST(ProgramHabits, AQueryRowPastedIntoLegIsItsNotation) {
  for (const std::string notation :
       {"3-R||R||R||P, base coplanar", "R_|_R-P-R*R*R x3 + R_|_R_|_P", "U-P-S x3 + U_|_P"}) {
    const auto pasted = RunPocsynth("analyze --json --leg " + ShellQuote(notation));
    const auto given = RunPocsynth("analyze --json --mechanism " + ShellQuote(notation));
    ASSERT_EQ(pasted.status, 0) << notation << ": " << pasted.err;
    ASSERT_EQ(given.status, 0) << notation << ": " << given.err;
    EXPECT_EQ(pasted.out, given.out) << notation;
  }
  const auto tricept = RunPocsynth("analyze --json --leg " + ShellQuote("U-P-S x3 + U_|_P"));
  EXPECT_NE(tricept.out.find("\"label\": \"1T2R\""), std::string::npos) << tricept.out;
  const auto both = RunPocsynth("analyze --leg " + ShellQuote("3-U-P-S") + " --base coplanar");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("whole mechanism notation"), std::string::npos) << both.err;
}

TEST(ProgramHabits, AnalyzeTakesOneSource) {
  const auto result = RunPocsynth("analyze --leg R --mechanism 3-R");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("give one of FILE, --leg, --mechanism or --db with --id"),
            std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace pocsynth
