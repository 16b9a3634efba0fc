// Limits on input: legs too long, too many legs, huge
// files, deep nesting, long chains, huge numbers. Each is refused with one
// line naming where and what, exit 2, in bounded time (ctest's timeout) and
// memory (the children's peak RSS).
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

namespace fs = std::filesystem;
using testing::RunPocsynth;
using testing::ShellQuote;

/// Peak memory of any refusal above the program's own start-up footprint
/// (`pocsynth --version`: 6 MiB in release, several tens of MiB under
/// AddressSanitizer, whose shadow memory and instrumented globals grow with
/// the binary); reading a 100 MB file whole, or a quadratic parse, would
/// pass it by far.
constexpr long kMaxExtraPeakKibibytes = 64 * 1024;

struct LimitCase {
  std::string name;
  std::string args;       ///< after "pocsynth", already quoted; {FILE} = the file
  std::string file_text;  ///< written to {FILE} when not empty
  std::vector<std::string> phrases;
};

void PrintTo(const LimitCase& c, std::ostream* os) { *os << c.name; }

std::string Repeat(const std::string& text, int times) {
  std::string out;
  out.reserve(text.size() * times);
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

std::vector<LimitCase> Cases() {
  const std::string seven = "R-R-R-R-R-R-R";
  const std::string row7 = "[8,0,0,0,0,0,0]";
  std::string matrix7 = "[";
  for (int i = 0; i < 7; ++i) matrix7 += (i ? "," : "") + row7;
  matrix7 += "]";
  return {
      // R1 -2 R3 -4 R5 -6 R7 -8 R9 -10 R11 -12 R13: the seventh joint
      {"SevenJointLegCli", "analyze --leg " + ShellQuote(seven), "", {"leg 1, char 13", "at most 6"}},
      // R1 -2 R3 -4 R5 -6 R7 -8 S9: the S brings 4 joints to 7
      {"SphericalPassesTheLimit", "analyze --leg 'R-R-R-R-S'", "", {"leg 1, char 9", "at most 6"}},
      {"SevenJointLegFile", "analyze {FILE}", R"({"legs":[{"chain":"R"},{"chain":")" + seven + R"("}]})",
       {"leg 2, char 13", "at most 6"}},
      {"SevenByScanMatrix", "analyze --leg " + ShellQuote(matrix7), "", {"leg 1", "7 rows", "at most 6"}},
      // refused before the catalogue is opened (the directory does not exist)
      {"SevenJointWithLeg", "enumerate --db /nonexistent/x.db --legs 2 --max-joints 2 --with-leg " +
                                ShellQuote(seven),
       "", {"--with-leg 1, char 13", "at most 6"}},
      {"SevenLegsCli", "analyze" + Repeat(" --leg R", 7), "", {"7 legs", "at most 6"}},
      {"SevenLegsByCount", "analyze {FILE}", R"({"legs":[{"chain":"R","count":4},{"chain":"R","count":3}]})",
       {"legs[1]", "more than 6 legs"}},
      {"LegsOptionHuge", "analyze --leg R --legs 99999999999999999999", "", {"--legs"}},
      // 100 000 joints on the command line: stopped at the seventh
      {"VeryLongChainCli", "analyze --leg " + ShellQuote(Repeat("R-", 50000) + "R"), "",
       {"leg 1, char 13", "at most 6"}},
      {"DeeplyNestedFile", "analyze {FILE}", Repeat("[", 100000), {"{FILE}:1:33:", "nesting deeper than 32"}},
      {"DeeplyNestedLeg", "analyze {FILE}",
       R"({"legs":[{"matrix":)" + Repeat("[", 50000) + Repeat("]", 50000) + "}]}",
       {"{FILE}:1:", "nesting deeper than 32"}},
      {"DeeplyNestedCli", "analyze --leg " + ShellQuote(Repeat("[", 1000)), "",
       {"leg 1: matrix JSON at char 33", "nesting deeper than 32"}},
      // {"legs":[{"chain":"R","count":1e999}]}: the number starts at column 31
      {"HugeFloatFile", "analyze {FILE}", R"({"legs":[{"chain":"R","count":1e999}]})",
       {"{FILE}:1:31:", "1e999 is out of range"}},
      {"HugeIntegerFile", "analyze {FILE}", R"({"legs":[{"chain":"R","count":)" + Repeat("9", 5000) + "}]}",
       {"{FILE}:1:31:", "out of range"}},
      {"HugeIntegerCount", "analyze {FILE}", R"({"legs":[{"chain":"R","count":99999999999999999999999}]})",
       {"'count' must be an integer 1..6"}},
      {"HugeFloatBaseCli", "analyze --leg R --base '[[1e999]]'", "", {"base: matrix JSON at char 3", "out of range"}},
      {"HugeMatrixEntryCli", "analyze --leg '[[8,99999999999999999999999]]'", "",
       {"leg 1, matrix row 1, column 2", "not an integer"}},
      {"HugeClauseIndex", "analyze --leg 'R-R; 1||99999999999999999999'", "",
       {"leg 1, char 9", "out of range 1..2"}},
      {"NegativeQueryLimit", "query --db {FILE} --limit -5", "x", {"--limit -5"}},
      {"NegativeThreads", "enumerate --db /nonexistent/x.db --threads -3", "", {"--threads -3"}},
      {"DeviceAsFile", "analyze /dev/zero", "", {"/dev/zero", "more than 1048576 bytes"}},
  };
}

class InputLimitsTest : public ::testing::TestWithParam<LimitCase> {};

std::string Replace(std::string text, const std::string& path) {
  for (std::size_t at; (at = text.find("{FILE}")) != std::string::npos;) text.replace(at, 6, path);
  return text;
}

long ChildrenPeakKibibytes() {
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss;
}

/// The largest child so far is the footprint of a run that does nothing:
/// call before the case's run, whose peak then counts only if it is larger.
long StartUpKibibytes() {
  const auto result = RunPocsynth("--version");
  EXPECT_EQ(result.status, 0) << result.err;
  return ChildrenPeakKibibytes();
}

TEST_P(InputLimitsTest, RefusedWithOneLineAndExitTwo) {
  const LimitCase& c = GetParam();
  const std::string path = (fs::temp_directory_path() /
                            ("pocsynth_limits_" + std::to_string(::getpid()) + "_" + c.name + ".json"))
                               .string();
  if (!c.file_text.empty()) std::ofstream(path, std::ios::binary) << c.file_text;
  const long start_up = StartUpKibibytes();
  const auto result = RunPocsynth(Replace(c.args, ShellQuote(path)));
  fs::remove(path);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out.substr(0, 200);
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err.substr(0, 400);
  for (const std::string& phrase : c.phrases) {
    EXPECT_NE(result.err.find(Replace(phrase, path)), std::string::npos)
        << "'" << phrase << "' not in: " << result.err.substr(0, 400);
  }
  EXPECT_LT(ChildrenPeakKibibytes(), start_up + kMaxExtraPeakKibibytes);
}

INSTANTIATE_TEST_SUITE_P(Limits, InputLimitsTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(InputLimits, HundredMegabyteFileIsRefusedBySizeBeforeReading) {
  const std::string path =
      (fs::temp_directory_path() / ("pocsynth_limits_big_" + std::to_string(::getpid()) + ".json"))
          .string();
  { std::ofstream(path) << R"({"legs":[{"chain":"R"}],"name":")"; }
  fs::resize_file(path, 100u << 20);  // sparse: no 100 MB written to disk
  const long start_up = StartUpKibibytes();
  const auto result = RunPocsynth("analyze " + ShellQuote(path));
  fs::remove(path);
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find(path + ": 104857600 bytes; a mechanism file has at most 1048576"),
            std::string::npos)
      << result.err;
  EXPECT_LT(ChildrenPeakKibibytes(), start_up + kMaxExtraPeakKibibytes);
}

TEST(InputLimits, ManyClausesInALargeFileTakeLinearTime) {
  // 150 000 repeated clauses, just under 1 MiB: accepted (a repeated
  // relation is no error), in well under ctest's timeout.
  const std::string path =
      (fs::temp_directory_path() / ("pocsynth_limits_clauses_" + std::to_string(::getpid()) + ".json"))
          .string();
  std::ofstream(path) << R"({"legs":[{"chain":"R-R)" << Repeat("; 1||2", 150000) << R"("}]})";
  const auto result = RunPocsynth("analyze --json " + ShellQuote(path));
  fs::remove(path);
  EXPECT_EQ(result.status, 0) << result.err.substr(0, 400);
  EXPECT_NE(result.out.find("\"dof\": 2"), std::string::npos) << result.out.substr(0, 400);
}

}  // namespace
}  // namespace pocsynth
