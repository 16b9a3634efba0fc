// A catalogue that survives faults, end to end through the binary: a full
// disk, kill -9 several times, Ctrl-C, damaged and foreign files, and queries
// while a run writes.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "catalog/database.h"
#include "catalog/statement.h"
#include "engine/error.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::RunPocsynth;
using testing::ShellQuote;

/// A run of a few seconds here (241 800 candidates: 1 to 3 legs of up to 4
/// joints, 9 s on 2 threads; 1 to 6 legs became twice that with the
/// platform-orientation legs): long enough
/// to be interrupted at several points and to commit more than once before
/// it ends (every 50 000 rows or every second), short enough for CI.
const std::vector<std::string> kRunArgs = {"--legs", "1-3", "--max-joints", "4", "--verify",
                                           "none", "--threads", "2"};

std::string Joined(const std::vector<std::string>& args) {
  std::string text;
  for (const auto& arg : args) {
    text += ' ';
    text += ShellQuote(arg);
  }
  return text;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Starts `pocsynth <args>` without a shell, stdout and stderr to `log`.
pid_t Spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    static std::string binary = POCSYNTH_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& arg : copy) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Exit status of `pid`, or -signal when a signal ended it.
int Wait(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
}

bool Exited(pid_t pid, int* status) {
  int raw = 0;
  if (::waitpid(pid, &raw, WNOHANG) != pid) return false;
  *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
  return true;
}

/// One value of one SQL query on the catalogue, read-only.
std::string Scalar(const std::string& path, const std::string& sql) {
  catalog::Database db(path, catalog::Database::Mode::kReadOnly);
  catalog::Statement statement(db, sql);
  if (!statement.Step()) return "";
  return statement.ColumnText(0);
}

/// Whether the run's first transaction (schema and run row) is committed.
bool HoldsARun(const std::string& path) {
  try {
    return fs::exists(path) && Scalar(path, "SELECT count(*) FROM runs") == "1";
  } catch (const Error&) {
    return false;  // killed before that commit: nothing to check yet
  }
}

/// The lines of `query --csv` by id (its first field); the header dropped.
std::map<long, std::string> RowsById(const std::string& csv) {
  std::map<long, std::string> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) rows[std::stol(line.substr(0, line.find(',')))] = line;
  return rows;
}

class CatalogueFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pocsynth_faults_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::vector<std::string> Enumerate(const std::string& db, bool resume) const {
    std::vector<std::string> args = {"enumerate", "--db", db};
    args.insert(args.end(), kRunArgs.begin(), kRunArgs.end());
    if (resume) args.push_back("--resume");
    return args;
  }
  CommandResult Run(const std::vector<std::string>& args) const {
    return RunPocsynth(Joined(args).substr(1));
  }
  std::string Digest(const std::string& db) const {
    const auto result = RunPocsynth("query --all --db " + ShellQuote(db) + " --csv");
    EXPECT_EQ(result.status, 0) << result.err;
    return result.out;
  }
  /// The uninterrupted run, and how long it took.
  std::string Whole(double* seconds = nullptr) const {
    const auto start = std::chrono::steady_clock::now();
    const auto run = Run(Enumerate(Path("whole.db"), false));
    EXPECT_EQ(run.status, 0) << run.err;
    if (seconds != nullptr) {
      *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return Digest(Path("whole.db"));
  }
  /// What must hold after any fault: SQLite finds the file intact, and the
  /// stored rows are exactly the first rows (by id) of the whole catalogue.
  void ExpectConsistentPrefix(const std::string& db, const std::string& whole_csv) const {
    EXPECT_EQ(Scalar(db, "PRAGMA integrity_check"), "ok");
    const auto whole = RowsById(whole_csv);
    const auto rows = RowsById(Digest(db));
    EXPECT_LE(rows.size(), whole.size());
    long expected_id = 1;
    for (const auto& [id, line] : rows) {
      ASSERT_EQ(id, expected_id++) << "ids are not 1..n";
      ASSERT_EQ(line, whole.at(id)) << "row " << id << " differs from the whole run's";
    }
  }

  fs::path dir_;
};

int LineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(CatalogueFaultsTest, DiskFullStopsWithOneLineAndResumeCompletes) {
  const std::string whole = Whole();
  const long pages = std::stol(Scalar(Path("whole.db"), "PRAGMA page_count"));
  const std::string db = Path("full.db");
  // Half the finished file's pages: the legs fit, the mechanisms do not.
  ::setenv("POCSYNTH_TEST_MAX_PAGE_COUNT", std::to_string(pages / 2).c_str(), 1);
  const auto full = Run(Enumerate(db, false));
  ::unsetenv("POCSYNTH_TEST_MAX_PAGE_COUNT");
  EXPECT_EQ(full.status, 2) << full.err;
  EXPECT_TRUE(full.out.empty()) << full.out;
  EXPECT_EQ(LineCount(full.err), 1) << full.err;
  EXPECT_NE(full.err.find(db + ": disk full"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("SQLITE_FULL"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("--resume"), std::string::npos) << full.err;

  EXPECT_EQ(Scalar(db, "SELECT status FROM runs"), "running");
  EXPECT_EQ(Scalar(db, "SELECT count(*) FROM legs"), Scalar(Path("whole.db"), "SELECT count(*) FROM legs"));
  EXPECT_LT(std::stol(Scalar(db, "SELECT count(*) FROM mechanisms")),
            std::stol(Scalar(Path("whole.db"), "SELECT count(*) FROM mechanisms")));
  ExpectConsistentPrefix(db, whole);

  const auto resumed = Run(Enumerate(db, true));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Digest(db), whole);
}

TEST_F(CatalogueFaultsTest, KillNineAtRandomPointsFourTimesThenResumeGivesTheWholeCatalogue) {
  double seconds = 0;
  const std::string whole = Whole(&seconds);
  const std::string db = Path("killed.db");
  // Seeded: the same points on every run of the test. Delays are a fraction
  // of the uninterrupted run's time, so that the kills fall inside the run
  // (leg table, batches, the final index build) on a fast or a slow machine.
  std::mt19937 random(20261212);
  std::uniform_real_distribution<double> fraction(0.15, 0.7);
  const double total = std::stod(Scalar(Path("whole.db"), "SELECT resume_point FROM runs"));
  int killed = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    // A resumed run has only what is left to do: the delay is a fraction of
    // that remaining time, or later kills would come after it has finished.
    const double done =
        HoldsARun(db) ? std::stod(Scalar(db, "SELECT resume_point FROM runs")) / total : 0.0;
    const pid_t pid = Spawn(Enumerate(db, attempt > 0), Path("log.txt"));
    std::this_thread::sleep_for(
        std::chrono::duration<double>(fraction(random) * seconds * (1.0 - done)));
    ::kill(pid, SIGKILL);
    const int status = Wait(pid);
    if (status == -SIGKILL) ++killed;
    if (HoldsARun(db)) ExpectConsistentPrefix(db, whole);
  }
  EXPECT_GE(killed, 3) << "most kills must hit a running process";
  const auto resumed = Run(Enumerate(db, true));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Digest(db), whole);
}

TEST_F(CatalogueFaultsTest, CtrlCCommitsTheBatchMarksTheRunInterruptedAndExits130) {
  const std::string whole = Whole();
  const std::string db = Path("stopped.db");
  const std::string log = Path("log.txt");
  const pid_t pid = Spawn(Enumerate(db, false), log);
  // Wait for the first committed rows (a reader sees them) before Ctrl-C.
  int status = 0;
  bool finished = false;
  for (int i = 0; i < 600 && !(finished = Exited(pid, &status)); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto rows = RunPocsynth("query --all --db " + ShellQuote(db) + " --limit 1 --csv");
    if (rows.status == 0 && LineCount(rows.out) > 1) break;
  }
  ASSERT_FALSE(finished) << "the run finished before Ctrl-C";
  ::kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130);

  const std::string err = ReadBytes(log);
  EXPECT_EQ(LineCount(err), 1) << err;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(err, match, std::regex("interrupted after ([0-9]+) of"))) << err;
  EXPECT_EQ(Scalar(db, "SELECT status FROM runs"), "interrupted");
  EXPECT_NE(Scalar(db, "SELECT finished_at FROM runs"), "");
  // Every item the run reports as done is committed: the resume point is
  // the count of the last batch written, not of the last periodic commit.
  EXPECT_EQ(Scalar(db, "SELECT resume_point FROM runs"), match[1].str());
  ExpectConsistentPrefix(db, whole);

  const auto resumed = Run(Enumerate(db, true));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Scalar(db, "SELECT status FROM runs"), "finished");
  EXPECT_EQ(Digest(db), whole);
}

/// A file that is not a catalogue this program can use, and the phrase the
/// refusal must contain besides the file's name.
struct BadFile {
  std::string name;
  std::string bytes;
  std::string phrase;
};

TEST_F(CatalogueFaultsTest, DamagedOrForeignFilesAreRefusedByNameAndLeftUntouched) {
  const std::string good = Path("good.db");
  // A shard (0 of 1), so that merge gets past its checks of the run record
  // and reads the rows of the damaged files too.
  const std::string job = " --legs 2-3 --max-joints 3 --verify none --shard 0/1";
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(good) + job).status, 0);
  const std::string catalogue = ReadBytes(good);
  ASSERT_GT(catalogue.size(), 64u * 1024);
  const std::string root = Scalar(good, "SELECT rootpage FROM sqlite_schema WHERE name = 'mechanisms'");
  const long page_size = std::stol(Scalar(good, "PRAGMA page_size"));

  std::vector<BadFile> files;
  files.push_back({"text.db", "mechanisms: 3-RRC, 3-UPU\n", "is not a pocsynth catalogue"});
  files.push_back({"truncated.db", catalogue.substr(0, catalogue.size() / 2), "is damaged"});
  std::string corrupt = catalogue;
  corrupt.replace((std::stol(root) - 1) * page_size, page_size, page_size, '\xff');
  files.push_back({"corrupt.db", corrupt, "is damaged"});
  {
    catalog::Database other(Path("other.db"));
    other.Execute("CREATE TABLE notes (id INTEGER PRIMARY KEY, text TEXT)");
  }
  files.push_back({"other.db", ReadBytes(Path("other.db")), "is not a pocsynth catalogue"});
  fs::copy_file(good, Path("version.db"));
  {
    catalog::Database version(Path("version.db"), catalog::Database::Mode::kReadWrite);
    version.Execute("UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  }
  // A version 1 catalogue (first-order results) is refused by every command
  // with the way to rebuild it.
  files.push_back({"version.db", ReadBytes(Path("version.db")),
                   "schema version 1 (first-order mobility); this program reads version 7: "
                   "rebuild it with `pocsynth enumerate"});

  for (const BadFile& file : files) {
    SCOPED_TRACE(file.name);
    const std::string path = Path(file.name);
    WriteBytes(path, file.bytes);
    const std::vector<std::string> commands = {
        "query --db " + ShellQuote(path) + " --csv",
        "query --db " + ShellQuote(path) + " --poc 3T --limit 5",
        "enumerate --db " + ShellQuote(path) + job + " --resume",
        "merge " + ShellQuote(Path("merged_" + file.name)) + " " + ShellQuote(path)};
    for (const std::string& command : commands) {
      SCOPED_TRACE(command);
      const auto result = RunPocsynth(command);
      EXPECT_EQ(result.status, 2) << result.err;
      EXPECT_EQ(LineCount(result.err), 1) << result.err;
      EXPECT_NE(result.err.find(path), std::string::npos) << result.err;
      EXPECT_NE(result.err.find(file.phrase), std::string::npos) << result.err;
      EXPECT_TRUE(ReadBytes(path) == file.bytes) << "the file was modified";
    }
  }

  // An empty file is an empty SQLite database: no catalogue to query, but
  // a run may start in it (a run killed right after creating its file
  // leaves one, and --resume then starts afresh).
  const std::string empty = Path("empty.db");
  WriteBytes(empty, "");
  const auto query = RunPocsynth("query --db " + ShellQuote(empty));
  EXPECT_EQ(query.status, 2);
  EXPECT_NE(query.err.find(empty + " is not a pocsynth catalogue (an empty database)"),
            std::string::npos)
      << query.err;
  EXPECT_EQ(ReadBytes(empty), "");
  const auto started = RunPocsynth("enumerate --db " + ShellQuote(empty) + job + " --resume");
  ASSERT_EQ(started.status, 0) << started.err;
  EXPECT_EQ(Digest(empty), Digest(good));
}

TEST_F(CatalogueFaultsTest, QueriesWhileARunWritesSeeCommittedPrefixes) {
  // 82 400 candidates: more than one 50 000-row commit, whatever the speed.
  const std::string db = Path("live.db");
  const pid_t pid = Spawn({"enumerate", "--db", db, "--legs", "2-3", "--max-joints", "4",
                           "--verify", "none", "--threads", "2"},
                          Path("log.txt"));
  std::vector<std::string> snapshots;
  int status = 0;
  bool finished = false;
  bool readable = false;
  while (!(finished = Exited(pid, &status))) {
    const auto result = RunPocsynth("query --all --db " + ShellQuote(db) + " --csv");
    // Until the run's first commit there is no catalogue to read yet.
    if (!readable && result.status != 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    readable = true;
    EXPECT_EQ(result.status, 0) << result.err;
    if (result.status == 0) snapshots.push_back(result.out);
  }
  ASSERT_EQ(status, 0) << ReadBytes(Path("log.txt"));
  const auto final_rows = RowsById(Digest(db));
  std::size_t previous = 0;
  int partial = 0;
  for (const std::string& snapshot : snapshots) {
    const auto rows = RowsById(snapshot);
    EXPECT_GE(rows.size(), previous) << "a later query saw fewer rows";
    previous = rows.size();
    partial += rows.size() > 0 && rows.size() < final_rows.size();
    long expected_id = 1;
    for (const auto& [id, line] : rows) {
      ASSERT_EQ(id, expected_id++) << "a query saw a gap in the ids";
      ASSERT_EQ(line, final_rows.at(id)) << "a query saw row " << id << " unlike the final one";
    }
  }
  EXPECT_GT(snapshots.size(), 1u);
  RecordProperty("snapshots", static_cast<int>(snapshots.size()));
  RecordProperty("partial_snapshots", partial);
}

}  // namespace
}  // namespace pocsynth
