// CatalogueWriter: round trip, deduplication, rollback, refusal of a second
// run, and a resume point that is atomic with its batch (also across a real
// kill -9).
#include "catalog/catalogue_writer.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "catalog/catalogue_reader.h"
#include "catalog/database.h"
#include "catalog/schema.h"
#include "catalog/sqlite_error.h"
#include "catalog/statement.h"
#include "engine/error.h"
#include "tests/catalog/catalogue_fixtures.h"

namespace pocsynth::catalog {
namespace {

using engine::ArrangementPreset;
using testing::Mechanism;

std::int64_t CountRows(Database& db, const std::string& table) {
  Statement count(db, "SELECT count(*) FROM " + table);
  count.Step();
  return count.ColumnInt64(0);
}

std::string ErrorMessage(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

WriterOptions Options(bool resume = false, std::string parameters = R"({"legs":3})") {
  WriterOptions options;
  options.parameters = std::move(parameters);
  options.program_version = "0.1.0-test";
  options.resume = resume;
  return options;
}

/// Every stored row, by id, as the reader returns it.
std::vector<MechanismRow> AllRows(Database& db) {
  CatalogueReader reader(db);
  Filter all;
  all.order = Order::kId;
  std::vector<MechanismRow> rows;
  for (const CatalogueEntry& entry : reader.Query(all)) rows.push_back(entry.mechanism);
  return rows;
}

TEST(CatalogueWriter, RoundTripsLegsAndMechanisms) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t rrrp = writer.AddLeg(testing::RrrpLeg());
  const std::int64_t ups = writer.AddLeg(testing::UpsLeg());
  const std::int64_t rrp = writer.AddLeg(testing::RrpLeg());

  MechanismRow symmetric = Mechanism({rrrp, rrrp, rrrp}, 3, 3, 0, {4, 5},
                                     ArrangementPreset::kCoplanar, ArrangementPreset::kCoplanar);
  symmetric.numeric = testing::Agreeing(symmetric);
  MechanismRow tricept = Mechanism({ups, ups, ups, rrp}, 3, 1, 2, {6, 6, 3});
  tricept.numeric = testing::Agreeing(tricept);
  tricept.numeric->dof = 4;
  tricept.numeric->agrees = false;
  tricept.numeric->status = NumericStatus::kWalkFailed;
  MechanismRow unchecked = Mechanism({rrp}, 3, 1, 2, {});
  unchecked.status = PocStatus::kUndecidedGeometry;

  const std::int64_t first = writer.AddMechanism(symmetric);
  EXPECT_EQ(writer.AddMechanism(tricept), first + 1);
  EXPECT_EQ(writer.AddMechanism(unchecked), first + 2);
  EXPECT_EQ(writer.pending_mechanisms(), 3);
  writer.CommitBatch(3);
  EXPECT_EQ(writer.pending_mechanisms(), 0);

  symmetric.id = first;
  symmetric.joints = 12;
  tricept.id = first + 1;
  tricept.joints = 21;
  unchecked.id = first + 2;
  unchecked.joints = 3;
  EXPECT_EQ(AllRows(writer.database()),
            (std::vector<MechanismRow>{symmetric, tricept, unchecked}));

  CatalogueReader reader(writer.database());
  LegRow expected = testing::UpsLeg();
  expected.id = ups;
  EXPECT_EQ(reader.Leg(ups), expected);
  const std::int64_t tsai = writer.AddLeg(testing::TsaiLeg());
  writer.CommitBatch(3);
  expected = testing::TsaiLeg();
  expected.id = tsai;
  EXPECT_EQ(reader.Leg(tsai), expected);
  EXPECT_FALSE(reader.Leg(tsai).leg_invariant);
  EXPECT_EQ(CountRows(writer.database(), "leg_sets"), 1);
}

TEST(CatalogueWriter, DeduplicatesLegsByMatrix) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t id = writer.AddLeg(testing::RrrpLeg());
  EXPECT_EQ(writer.AddLeg(testing::RrrpLeg()), id);
  LegRow same_matrix = testing::RrrpLeg();
  same_matrix.chain = "another spelling";
  EXPECT_EQ(writer.AddLeg(same_matrix), id);
  EXPECT_NE(writer.AddLeg(testing::UpsLeg()), id);
  writer.CommitBatch(0);
  EXPECT_EQ(CountRows(writer.database(), "legs"), 2);
  // A leg committed by this writer is found again by the same matrix.
  EXPECT_EQ(writer.AddLeg(testing::RrrpLeg()), id);
}

TEST(CatalogueWriter, DeduplicatesLegSetsOfMixedMechanisms) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t ups = writer.AddLeg(testing::UpsLeg());
  const std::int64_t rrp = writer.AddLeg(testing::RrpLeg());
  for (auto base : {ArrangementPreset::kGeneral, ArrangementPreset::kParallel}) {
    writer.AddMechanism(Mechanism({ups, ups, ups, rrp}, 3, 1, 2, {6, 6, 3}, base));
  }
  writer.AddMechanism(Mechanism({rrp, ups, ups, ups}, 3, 1, 2, {6, 6, 3}));
  writer.CommitBatch(3);
  EXPECT_EQ(CountRows(writer.database(), "leg_sets"), 2);
  EXPECT_EQ(CountRows(writer.database(), "mechanisms"), 3);
}

TEST(CatalogueWriter, InvalidRowRollsBackTheBatchAndKeepsCommittedRows) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
  writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
  writer.CommitBatch(1);

  const std::int64_t new_leg = writer.AddLeg(testing::UpsLeg());
  writer.AddMechanism(Mechanism({new_leg, new_leg}, 6, 3, 3, {6}));
  const std::string message =
      ErrorMessage([&] { writer.AddMechanism(Mechanism({leg, 99}, 1, 1, 0, {2})); });
  EXPECT_NE(message.find("leg id 99 is not in the catalogue"), std::string::npos) << message;
  EXPECT_EQ(writer.pending_mechanisms(), 0);
  Database& db = writer.database();
  EXPECT_TRUE(db.autocommit());
  EXPECT_EQ(CountRows(db, "mechanisms"), 1);
  EXPECT_EQ(CountRows(db, "legs"), 1);
  EXPECT_EQ(writer.resume_point(), 1);

  // The leg of the rolled-back batch is gone from the caches too: adding it
  // again inserts it, and rows may use it.
  const std::int64_t again = writer.AddLeg(testing::UpsLeg());
  writer.AddMechanism(Mechanism({again, again}, 6, 3, 3, {6}));
  writer.CommitBatch(2);
  EXPECT_EQ(CountRows(db, "legs"), 2);
  EXPECT_EQ(CountRows(db, "mechanisms"), 2);
}

TEST(CatalogueWriter, SqliteErrorRollsBackTheBatch) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
  writer.CommitBatch(0);
  writer.database().Execute(
      "CREATE TEMP TRIGGER refuse BEFORE INSERT ON main.legs WHEN NEW.chain = 'refused' "
      "BEGIN SELECT RAISE(ABORT, 'refused by test'); END");
  writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
  try {
    writer.AddLeg(testing::Leg(2, "[[8,0],[0,8]]", "refused", 0, 2));
    FAIL() << "trigger did not fire";
  } catch (const SqliteError& error) {
    EXPECT_NE(error.sqlite_message().find("refused by test"), std::string::npos);
  }
  EXPECT_EQ(writer.pending_mechanisms(), 0);
  EXPECT_EQ(CountRows(writer.database(), "mechanisms"), 0);
  writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
  writer.CommitBatch(1);
  EXPECT_EQ(CountRows(writer.database(), "mechanisms"), 1);
}

TEST(CatalogueWriter, ExplicitRollbackDiscardsTheBatch) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
  writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
  writer.Rollback();
  EXPECT_EQ(CountRows(writer.database(), "mechanisms"), 0);
  EXPECT_EQ(CountRows(writer.database(), "legs"), 0);
  EXPECT_THROW(writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5})), Error);
}

TEST(CatalogueWriter, RefusesASecondRunWithoutResume) {
  testing::TempDir dir;
  const std::string path = dir.File("catalogue.db");
  {
    CatalogueWriter writer(path, Options());
    const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
    writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
    writer.CommitBatch(7);
    writer.FinishRun();
  }
  const std::string message = ErrorMessage([&] { CatalogueWriter second(path, Options()); });
  EXPECT_NE(message.find(path + " already holds run 1"), std::string::npos) << message;
  EXPECT_NE(message.find("7 items written"), std::string::npos) << message;
  EXPECT_NE(message.find("--resume"), std::string::npos) << message;
  CatalogueReader reader(path);
  EXPECT_EQ(reader.Runs().size(), 1u);
  EXPECT_EQ(reader.Count({}), 1);
}

TEST(CatalogueWriter, RefusesToResumeWithOtherParameters) {
  testing::TempDir dir;
  const std::string path = dir.File("catalogue.db");
  { CatalogueWriter writer(path, Options(false, R"({"legs": 3, "max_joints": 4})")); }
  // The same JSON with other spacing is the same parameters.
  { CatalogueWriter same(path, Options(true, R"({"legs":3,"max_joints":4})")); }
  const std::string message =
      ErrorMessage([&] { CatalogueWriter other(path, Options(true, R"({"legs":4})")); });
  EXPECT_NE(message.find("needs the same"), std::string::npos) << message;
  EXPECT_NE(message.find(R"({"legs":4})"), std::string::npos) << message;
  EXPECT_NE(ErrorMessage([&] { CatalogueWriter bad(dir.File("b.db"), Options(false, "{oops")); })
                .find("not valid JSON"),
            std::string::npos);
}

TEST(CatalogueWriter, RefusesFilesThatAreNotCatalogues) {
  testing::TempDir dir;
  const std::string other = dir.File("other.db");
  {
    Database db(other);
    db.Execute("CREATE TABLE stuff (x)");
  }
  EXPECT_NE(ErrorMessage([&] { CatalogueWriter writer(other, Options()); })
                .find("is not a pocsynth catalogue"),
            std::string::npos);

  const std::string newer = dir.File("newer.db");
  { CatalogueWriter writer(newer, Options()); }
  {
    Database db(newer);
    db.Execute("UPDATE meta SET value = 8 WHERE key = 'schema_version'");
  }
  EXPECT_NE(ErrorMessage([&] { CatalogueWriter writer(newer, Options(true)); })
                .find("has catalogue schema version 8; this program reads version 7"),
            std::string::npos);

  // Version 1 stored first-order mobility: refused with the way to rebuild.
  const std::string older = dir.File("older.db");
  { CatalogueWriter writer(older, Options()); }
  {
    Database db(older);
    db.Execute("UPDATE meta SET value = 1 WHERE key = 'schema_version'");
  }
  const std::string message =
      ErrorMessage([&] { CatalogueWriter writer(older, Options(true)); });
  EXPECT_NE(message.find("has catalogue schema version 1 (first-order mobility); this program "
                         "reads version 7: rebuild it with `pocsynth enumerate"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("runs.parameters"), std::string::npos) << message;

  // Version 2 stored no actuation, version 3 the mechanism's motion where
  // only an operation mode keeps the declared relations: refused the same
  // way, each with what it lacks.
  const std::pair<int, const char*> older_versions[] = {
      {2, "no actuation schemes"},
      {3, "no operation modes of the declared relations"},
      {4, "no stored degenerate geometry, which the listing needs"},
      {5, "motions that break the declared relations stored as the answer"},
      {6, "doubtful results decided on one realisation, without a vote over realisations"}};
  for (const auto& [version, what] : older_versions) {
    {
      Database db(older);
      db.Execute(fmt::format("UPDATE meta SET value = {} WHERE key = 'schema_version'", version));
    }
    const std::string refused =
        ErrorMessage([&] { CatalogueWriter writer(older, Options(true)); });
    EXPECT_NE(refused.find(fmt::format("has catalogue schema version {} ({}); this program reads "
                                       "version 7: rebuild it with `pocsynth enumerate",
                                       version, what)),
              std::string::npos)
        << refused;
  }

  const std::string text = dir.File("text.db");
  std::ofstream(text) << "plain text, certainly not an SQLite database header at all\n";
  // Named in the user's terms, not SQLite's ("file is not a database" on
  // the first statement), and left as it was.
  EXPECT_NE(ErrorMessage([&] { CatalogueWriter writer(text, Options()); })
                .find(text + " is not a pocsynth catalogue (not an SQLite database)"),
            std::string::npos);
  std::ifstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "plain text, certainly not an SQLite database header at all");
}

TEST(CatalogueWriter, ResumePointIsAtomicWithTheBatch) {
  testing::TempDir dir;
  const std::string path = dir.File("catalogue.db");
  const auto row = [](std::int64_t leg, int item) {
    return Mechanism({leg, leg, leg}, item % 7, 3, 0, {4, 5});
  };
  // Uninterrupted reference: 4 batches of 5 items, 2 rows per item.
  testing::TempDir reference_dir;
  const std::string reference = reference_dir.File("reference.db");
  {
    CatalogueWriter writer(reference, Options());
    const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
    for (int item = 0; item < 20; ++item) {
      writer.AddMechanism(row(leg, item));
      writer.AddMechanism(row(leg, item + 100));
      if (item % 5 == 4) writer.CommitBatch(item + 1);
    }
    writer.FinishRun();
  }
  {
    CatalogueWriter writer(path, Options());
    const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
    for (int item = 0; item < 13; ++item) {  // interrupted inside batch 3
      writer.AddMechanism(row(leg, item));
      writer.AddMechanism(row(leg, item + 100));
      if (item % 5 == 4) writer.CommitBatch(item + 1);
    }
    EXPECT_FALSE(HasQueryIndex(writer.database()));
    // Destroyed without committing the third batch or finishing the run.
  }
  {
    CatalogueReader reader(path);
    ASSERT_TRUE(reader.LatestRun().has_value());
    EXPECT_EQ(reader.LatestRun()->resume_point, 10);
    EXPECT_EQ(reader.LatestRun()->status, RunStatus::kRunning);
    EXPECT_EQ(reader.Count({}), 20);
  }
  {
    CatalogueWriter writer(path, Options(true));
    EXPECT_TRUE(writer.resumed());
    ASSERT_EQ(writer.resume_point(), 10);
    const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
    for (int item = static_cast<int>(writer.resume_point()); item < 20; ++item) {
      writer.AddMechanism(row(leg, item));
      writer.AddMechanism(row(leg, item + 100));
      if (item % 5 == 4) writer.CommitBatch(item + 1);
    }
    writer.FinishRun();
  }
  Database resumed(path, Database::Mode::kReadOnly);
  Database uninterrupted(reference, Database::Mode::kReadOnly);
  EXPECT_EQ(AllRows(resumed), AllRows(uninterrupted));
  CatalogueReader reader(resumed);
  EXPECT_EQ(reader.LatestRun()->resume_point, 20);
  EXPECT_EQ(reader.LatestRun()->status, RunStatus::kFinished);
  EXPECT_TRUE(reader.HasQueryIndex());
}

TEST(CatalogueWriter, KillNineLosesNothingCommitted) {
  testing::TempDir dir;
  const std::string path = dir.File("catalogue.db");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child writes 3 committed batches of 1000 rows, starts a fourth,
    // and dies without any cleanup.
    CatalogueWriter writer(path, Options());
    const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
    for (int batch = 0; batch < 4; ++batch) {
      for (int i = 0; i < 1000; ++i) writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
      if (batch < 3) writer.CommitBatch((batch + 1) * 1000);
    }
    kill(getpid(), SIGKILL);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  CatalogueWriter writer(path, Options(true));
  EXPECT_EQ(writer.resume_point(), 3000);
  EXPECT_EQ(CountRows(writer.database(), "mechanisms"), 3000);
  Statement last(writer.database(), "SELECT max(id) FROM mechanisms");
  last.Step();
  EXPECT_EQ(last.ColumnInt64(0), 3000);
}

TEST(CatalogueWriter, FinishRunRecordsStatusAndBuildsTheIndex) {
  CatalogueWriter writer(":memory:", Options());
  const std::int64_t leg = writer.AddLeg(testing::RrrpLeg());
  writer.AddMechanism(Mechanism({leg, leg, leg}, 3, 3, 0, {4, 5}));
  writer.CommitBatch(1);
  EXPECT_FALSE(HasQueryIndex(writer.database()));
  writer.FinishRun(RunStatus::kInterrupted);
  EXPECT_TRUE(HasQueryIndex(writer.database()));
  CatalogueReader reader(writer.database());
  const std::optional<RunInfo> run = reader.LatestRun();
  ASSERT_TRUE(run);
  EXPECT_EQ(run->status, RunStatus::kInterrupted);
  EXPECT_TRUE(run->finished_at.has_value());
  EXPECT_EQ(run->parameters, R"({"legs":3})");
  EXPECT_EQ(run->program_version, "0.1.0-test");
  EXPECT_EQ(run->resume_point, 1);
}

TEST(CatalogueWriter, ResumingAFinishedRunReopensIt) {
  testing::TempDir dir;
  const std::string path = dir.File("catalogue.db");
  {
    CatalogueWriter writer(path, Options());
    writer.CommitBatch(5);
    writer.FinishRun();
  }
  {
    CatalogueWriter writer(path, Options(true));
    EXPECT_EQ(writer.resume_point(), 5);
    CatalogueReader reader(writer.database());
    EXPECT_EQ(reader.LatestRun()->status, RunStatus::kRunning);
    EXPECT_FALSE(reader.LatestRun()->finished_at.has_value());
    // Nothing left to write: the index was never dropped.
    EXPECT_TRUE(reader.HasQueryIndex());
    writer.FinishRun();
  }
  CatalogueReader reader(path);
  EXPECT_EQ(reader.LatestRun()->status, RunStatus::kFinished);
}

TEST(CatalogueWriter, UsesWalOnFiles) {
  testing::TempDir dir;
  CatalogueWriter writer(dir.File("catalogue.db"), Options());
  Statement mode(writer.database(), "PRAGMA journal_mode");
  mode.Step();
  EXPECT_EQ(mode.ColumnText(0), "wal");
  Statement synchronous(writer.database(), "PRAGMA synchronous");
  synchronous.Step();
  EXPECT_EQ(synchronous.ColumnInt(0), 1);  // NORMAL
}

}  // namespace
}  // namespace pocsynth::catalog
