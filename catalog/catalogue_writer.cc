// CatalogueWriter: batched inserts with prepared statements, one transaction
// per batch, the resume point committed with the rows it describes.
#include "catalog/catalogue_writer.h"

#include <sqlite3.h>
#include <fmt/format.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "catalog/database.h"
#include "catalog/notation.h"
#include "catalog/row_codec.h"
#include "catalog/schema.h"
#include "catalog/statement.h"
#include "catalog/transaction.h"
#include "engine/check.h"
#include "engine/error.h"

namespace pocsynth::catalog {
namespace {

static_assert(static_cast<int>(engine::ArrangementPreset::kGeneral) == 0 &&
                  static_cast<int>(engine::ArrangementPreset::kParallel) == 1 &&
                  static_cast<int>(engine::ArrangementPreset::kCoplanar) == 2 &&
                  static_cast<int>(engine::ArrangementPreset::kConcurrent) == 3 &&
                  static_cast<int>(engine::ArrangementPreset::kOrthogonal) == 4,
              "arrangement ids of schema/catalogue.sql");

/// Page cache of the writing connection. Appends touch only the right edge
/// of the tables, so a batch larger than the cache just reaches the WAL
/// early. Small on purpose: a short run fills little of it and a long run
/// all of it, so the cache size is what a long run adds to peak memory
/// (measured: 8 MiB gave 1.39x the peak RSS of a run 10x shorter, 1 MiB 1.13x).
constexpr int kCacheKibibytes = 1024;
/// Page cache while FinishRun builds the query index. SQLite sizes the
/// sorter's in-memory runs by the cache: measured on 1 M rows, 2 MiB builds
/// the index in 0.33 s, 64 MiB in 0.75 s (one huge in-memory merge sort);
/// 1 MiB keeps the build's memory within the writer's.
constexpr int kIndexBuildCacheKibibytes = 1024;
/// WAL pages (4 KiB) before an automatic checkpoint: fewer, larger
/// checkpoints than SQLite's default of 1000 keep inserts streaming.
constexpr int kWalAutocheckpointPages = 16384;
/// A concurrent reader's short lock is waited for rather than failed on.
constexpr int kBusyTimeoutMilliseconds = 10000;
/// Mechanism rows per INSERT statement: one statement execution (cursor,
/// VDBE setup, several mallocs in this SQLite build) serves this many rows.
constexpr int kRowsPerInsert = 64;
/// leg_ref, code, motion, actuation.
constexpr int kColumnsPerRow = 4;
/// A buffered actuation that is NULL (not checked); packed actuation codes
/// are never negative.
constexpr std::int64_t kNullActuation = -1;

std::string MultiRowInsert(int rows) {
  std::string sql = "INSERT INTO mechanisms (leg_ref, code, motion, actuation) VALUES ";
  for (int i = 0; i < rows; ++i) sql += i == 0 ? "(?,?,?,?)" : ",(?,?,?,?)";
  return sql;
}

void BindColumn(Statement& statement, int index, std::int64_t value, int column) {
  if (column == 3 && value == kNullActuation) {
    statement.BindNull(index);
  } else {
    statement.Bind(index, value);
  }
}

/// Environment variable that caps the catalogue at this many pages, for the
/// tests only (tests/cli/catalogue_faults_test.cc): SQLite then fails the
/// write that would grow the file past it with SQLITE_FULL, exactly as on a
/// full disk. An environment variable because PRAGMA max_page_count lasts only
/// as long as the connection, so a test cannot set it in the file.
constexpr const char* kTestMaxPageCountVariable = "POCSYNTH_TEST_MAX_PAGE_COUNT";

void LimitPagesForTests(Database& db) {
  const char* text = std::getenv(kTestMaxPageCountVariable);
  if (text == nullptr) return;
  std::int64_t pages = 0;
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, pages);
  if (error != std::errc() || rest != end || pages < 1) {
    throw Error(fmt::format("{}='{}': expected a positive page count", kTestMaxPageCountVariable,
                            text));
  }
  db.Execute(fmt::format("PRAGMA max_page_count = {}", pages));
}

void Configure(Database& db) {
  db.Execute("PRAGMA journal_mode = WAL");
  db.Execute(fmt::format(
      "PRAGMA synchronous = NORMAL; PRAGMA cache_size = -{}; PRAGMA wal_autocheckpoint = {};"
      " PRAGMA journal_size_limit = {}; PRAGMA foreign_keys = OFF",
      kCacheKibibytes, kWalAutocheckpointPages, std::int64_t{kWalAutocheckpointPages} * 4096));
  LimitPagesForTests(db);
}

void CheckLeg(const LegRow& leg) {
  const auto fail = [&](const std::string& what) {
    throw Error(fmt::format("leg '{}': {}", leg.chain.empty() ? leg.matrix : leg.chain, what));
  };
  if (leg.joints < 1 || leg.joints > kMaxLegJoints) {
    fail(fmt::format("{} joints outside 1..{}", leg.joints, kMaxLegJoints));
  }
  if (leg.t < 0 || leg.t > 3 || leg.r < 0 || leg.r > 3) {
    fail(fmt::format("POC t={} r={} outside 0..3", leg.t, leg.r));
  }
  if (leg.matrix.empty()) fail("empty matrix");
  if (leg.chain.empty()) fail("empty chain");
}

}  // namespace

struct CatalogueWriter::Impl {
  Impl(const std::string& path, const WriterOptions& options);

  void StartRun(const WriterOptions& options);
  void LoadLegs();
  void Prepare();
  void EnsureBatch();
  std::int64_t AddLeg(const LegRow& leg);
  std::int64_t LegSetId(const std::vector<std::int64_t>& legs);
  std::int64_t AddMechanism(const MechanismRow& row);
  void FlushMechanisms();
  void CommitBatch(std::int64_t resume_point);
  void Rollback() noexcept;
  void FinishRun(RunStatus status);

  template <typename Operation>
  auto RollingBackOnError(Operation&& operation) {
    try {
      return operation();
    } catch (...) {
      Rollback();
      throw;
    }
  }

  // Declaration order is destruction order reversed: the open batch rolls
  // back first, then the statements are finalized, then the connection closes.
  Database db;
  std::optional<Statement> insert_mechanism;
  std::optional<Statement> insert_mechanisms;  // kRowsPerInsert rows
  std::optional<Statement> insert_leg;
  std::optional<Statement> find_leg;
  std::optional<Statement> insert_leg_set;
  std::optional<Statement> find_leg_set;
  std::optional<Statement> find_chain;
  std::optional<Statement> update_resume_point;
  std::optional<Transaction> batch;

  std::int64_t run_id = 0;
  std::int64_t resume_point = 0;
  bool resumed = false;
  bool finished = false;

  /// Joints of leg `id` at index id (0 = no such leg): the per-row check and
  /// the joint total without a query.
  std::vector<std::int8_t> leg_joints;
  /// Matrix text -> id, and leg-set JSON -> id, filled as legs are seen.
  std::unordered_map<std::string, std::int64_t> leg_ids;
  std::unordered_map<std::string, std::int64_t> leg_set_ids;
  /// What the current batch added to the caches, undone by Rollback.
  std::vector<std::pair<std::string, std::int64_t>> pending_legs;
  std::vector<std::string> pending_leg_sets;
  std::int64_t pending_mechanisms = 0;
  /// Rows added but not yet inserted: (leg_ref, code, motion, actuation), flushed every
  /// kRowsPerInsert rows and before a commit. Their ids are known already:
  /// the writer holds the write lock for the whole batch, and ids continue
  /// from the largest.
  std::vector<std::int64_t> buffered;
  std::int64_t next_id = 0;
  /// The query index is gone (dropped by a committed batch).
  bool index_dropped = false;
  bool index_dropped_in_batch = false;
};

CatalogueWriter::Impl::Impl(const std::string& path, const WriterOptions& options)
    : db(path, Database::Mode::kReadWriteCreate) {
  sqlite3_busy_timeout(db.handle(), kBusyTimeoutMilliseconds);
  // Look before writing anything: the switch to WAL alone rewrites the header
  // of a foreign file, and a resumed run must not append to a damaged one.
  // An empty file is an empty database (what a run killed right after
  // creating its file leaves): it gets the schema.
  if (!IsEmptyDatabase(db)) {
    CheckSchema(db);
    if (options.resume) CheckIntact(db);
  }
  Configure(db);
  StartRun(options);
  LoadLegs();
  Prepare();
}

void CatalogueWriter::Impl::StartRun(const WriterOptions& options) {
  // One immediate transaction: two writers cannot both see "no run" and
  // both start one.
  Transaction transaction(db, Transaction::Kind::kImmediate);
  if (IsEmptyDatabase(db)) {
    ApplySchema(db);
  } else {
    CheckSchema(db);
  }
  Statement valid(db, "SELECT json_valid(?1)");
  valid.Bind(1, options.parameters).Step();
  if (valid.ColumnInt(0) == 0) {
    throw Error(fmt::format("run parameters are not valid JSON: {}", options.parameters));
  }

  Statement latest(db,
                   "SELECT id, parameters, status, resume_point, started_at, "
                   "json(parameters) = json(?1) FROM runs ORDER BY id DESC LIMIT 1");
  latest.Bind(1, options.parameters);
  if (latest.Step()) {
    const std::int64_t id = latest.ColumnInt64(0);
    if (!options.resume) {
      throw Error(fmt::format(
          "{} already holds run {} (status {}, started {}, {} items written); resume it "
          "(enumerate --resume) or write to a new catalogue file",
          db.path(), id, latest.ColumnText(2), latest.ColumnText(4), latest.ColumnInt64(3)));
    }
    if (latest.ColumnInt(5) == 0) {
      throw Error(fmt::format(
          "{}: run {} was started with parameters {}; a resumed run needs the same, not {}",
          db.path(), id, latest.ColumnText(1), options.parameters));
    }
    run_id = id;
    resume_point = latest.ColumnInt64(3);
    resumed = true;
    Statement reopen(db, "UPDATE runs SET status = 'running', finished_at = NULL WHERE id = ?1");
    reopen.Bind(1, run_id).Run();
  } else {
    Statement insert(db, "INSERT INTO runs (parameters, program_version) VALUES (?1, ?2)");
    insert.Bind(1, options.parameters).Bind(2, options.program_version).Run();
    run_id = db.LastInsertRowid();
  }
  transaction.Commit();
}

void CatalogueWriter::Impl::LoadLegs() {
  Statement legs(db, "SELECT id, joints FROM legs");
  while (legs.Step()) {
    const std::int64_t id = legs.ColumnInt64(0);
    POCSYNTH_CHECK(id > 0);
    if (static_cast<std::size_t>(id) >= leg_joints.size()) leg_joints.resize(id + 1, 0);
    leg_joints[id] = static_cast<std::int8_t>(legs.ColumnInt(1));
  }
}

void CatalogueWriter::Impl::Prepare() {
  constexpr bool kPersistent = true;
  insert_mechanism.emplace(db, MultiRowInsert(1), kPersistent);
  insert_mechanisms.emplace(db, MultiRowInsert(kRowsPerInsert), kPersistent);
  buffered.reserve(kColumnsPerRow * kRowsPerInsert);
  insert_leg.emplace(db,
                     "INSERT INTO legs (joints, matrix, chain, t, r, leg_invariant) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
                     kPersistent);
  find_leg.emplace(db, "SELECT id FROM legs WHERE matrix = ?1", kPersistent);
  insert_leg_set.emplace(db, "INSERT INTO leg_sets (legs, notation) VALUES (?1, ?2)",
                         kPersistent);
  find_chain.emplace(db, "SELECT chain FROM legs WHERE id = ?1", kPersistent);
  find_leg_set.emplace(db, "SELECT id FROM leg_sets WHERE legs = ?1", kPersistent);
  update_resume_point.emplace(db, "UPDATE runs SET resume_point = ?1 WHERE id = ?2", kPersistent);
}

void CatalogueWriter::Impl::EnsureBatch() {
  POCSYNTH_CHECK(!finished);
  if (batch) return;
  batch.emplace(db, Transaction::Kind::kImmediate);
  {
    Statement last(db, "SELECT max(id) FROM mechanisms");
    last.Step();
    next_id = last.ColumnInt64(0) + 1;
  }
  if (!index_dropped) {
    // Maintaining the index row by row would cost more than the insert
    // itself and leave its pages half full; FinishRun rebuilds it sorted.
    db.Execute(fmt::format("DROP INDEX IF EXISTS {}", kQueryIndexName));
    index_dropped_in_batch = true;
  }
}

std::int64_t CatalogueWriter::Impl::AddLeg(const LegRow& leg) {
  CheckLeg(leg);
  if (const auto found = leg_ids.find(leg.matrix); found != leg_ids.end()) return found->second;
  // Not seen by this writer: committed earlier (a resumed run), or new.
  find_leg->Bind(1, leg.matrix);
  const bool exists = find_leg->Step();
  const std::int64_t existing = exists ? find_leg->ColumnInt64(0) : 0;
  find_leg->Reset();
  if (exists) {
    leg_ids.emplace(leg.matrix, existing);
    return existing;
  }
  EnsureBatch();
  insert_leg->Bind(1, leg.joints)
      .Bind(2, leg.matrix)
      .Bind(3, leg.chain)
      .Bind(4, leg.t)
      .Bind(5, leg.r)
      .Bind(6, int{leg.leg_invariant})
      .Run();
  const std::int64_t id = db.LastInsertRowid();
  if (static_cast<std::size_t>(id) >= leg_joints.size()) leg_joints.resize(id + 1, 0);
  leg_joints[id] = static_cast<std::int8_t>(leg.joints);
  leg_ids.emplace(leg.matrix, id);
  pending_legs.emplace_back(leg.matrix, id);
  return id;
}

std::int64_t CatalogueWriter::Impl::LegSetId(const std::vector<std::int64_t>& legs) {
  std::string key = FormatLegSet(legs);
  if (const auto found = leg_set_ids.find(key); found != leg_set_ids.end()) return found->second;
  find_leg_set->Bind(1, key);
  const bool exists = find_leg_set->Step();
  const std::int64_t existing = exists ? find_leg_set->ColumnInt64(0) : 0;
  find_leg_set->Reset();
  if (exists) {
    leg_set_ids.emplace(std::move(key), existing);
    return existing;
  }
  // A new set is rare (a few per leg combination): its notation is written
  // once, from the chains, so that SQL reads it without grouping legs.
  std::vector<LegRow> chains(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    chains[i].id = legs[i];
    find_chain->Bind(1, legs[i]);
    POCSYNTH_CHECK(find_chain->Step());  // AddMechanism checked the ids
    chains[i].chain = find_chain->ColumnText(0);
    find_chain->Reset();
  }
  const std::string notation = MechanismNotation(chains, engine::ArrangementPreset::kGeneral,
                                                 engine::ArrangementPreset::kGeneral);
  EnsureBatch();
  insert_leg_set->Bind(1, key).Bind(2, notation).Run();
  const std::int64_t id = db.LastInsertRowid();
  leg_set_ids.emplace(key, id);
  pending_leg_sets.push_back(std::move(key));
  return id;
}

std::int64_t CatalogueWriter::Impl::AddMechanism(const MechanismRow& row) {
  const int k = row.leg_count();
  if (k < 1 || k > kMaxLegs) {
    throw Error(fmt::format("mechanism row: {} legs outside 1..{}", k, kMaxLegs));
  }
  int joints = 0;
  bool symmetric = true;
  for (const std::int64_t leg : row.legs) {
    if (leg <= 0 || static_cast<std::size_t>(leg) >= leg_joints.size() || leg_joints[leg] == 0) {
      throw Error(fmt::format("mechanism row: leg id {} is not in the catalogue", leg));
    }
    joints += leg_joints[leg];
    symmetric = symmetric && leg == row.legs.front();
  }
  const std::int64_t code = PackMechanismCode(row, joints);
  const std::int64_t leg_ref = symmetric ? row.legs.front() : -LegSetId(row.legs);
  EnsureBatch();
  const std::int64_t id = next_id++;
  ++pending_mechanisms;
  buffered.push_back(leg_ref);
  buffered.push_back(code);
  buffered.push_back(PackMotionCode(row));
  buffered.push_back(PackActuationCode(row).value_or(kNullActuation));
  if (buffered.size() == kColumnsPerRow * kRowsPerInsert) FlushMechanisms();
  return id;
}

void CatalogueWriter::Impl::FlushMechanisms() {
  if (buffered.empty()) return;
  if (buffered.size() == kColumnsPerRow * kRowsPerInsert) {
    for (int i = 0; i < kColumnsPerRow * kRowsPerInsert; ++i) {
      BindColumn(*insert_mechanisms, i + 1, buffered[i], i % kColumnsPerRow);
    }
    insert_mechanisms->Run();
  } else {
    for (std::size_t i = 0; i < buffered.size(); i += kColumnsPerRow) {
      for (int c = 0; c < kColumnsPerRow; ++c) {
        BindColumn(*insert_mechanism, c + 1, buffered[i + c], c);
      }
      insert_mechanism->Run();
    }
  }
  buffered.clear();
  // The ids handed out by AddMechanism are the ones SQLite gave.
  POCSYNTH_CHECK(db.LastInsertRowid() == next_id - 1);
}

void CatalogueWriter::Impl::CommitBatch(std::int64_t point) {
  POCSYNTH_CHECK(point >= resume_point);
  EnsureBatch();
  FlushMechanisms();
  update_resume_point->Bind(1, point).Bind(2, run_id).Run();
  batch->Commit();
  batch.reset();
  resume_point = point;
  pending_legs.clear();
  pending_leg_sets.clear();
  pending_mechanisms = 0;
  index_dropped = index_dropped || index_dropped_in_batch;
  index_dropped_in_batch = false;
}

void CatalogueWriter::Impl::Rollback() noexcept {
  batch.reset();
  buffered.clear();
  for (const auto& [matrix, id] : pending_legs) {
    leg_ids.erase(matrix);
    leg_joints[id] = 0;
  }
  for (const std::string& key : pending_leg_sets) leg_set_ids.erase(key);
  pending_legs.clear();
  pending_leg_sets.clear();
  pending_mechanisms = 0;
  index_dropped_in_batch = false;
}

void CatalogueWriter::Impl::FinishRun(RunStatus status) {
  POCSYNTH_CHECK(!batch);
  POCSYNTH_CHECK(status != RunStatus::kRunning);
  POCSYNTH_CHECK(!finished);
  {
    db.Execute(fmt::format("PRAGMA cache_size = -{}", kIndexBuildCacheKibibytes));
    Transaction transaction(db, Transaction::Kind::kImmediate);
    ApplySchema(db);  // rebuilds the query index, in one sorted pass
    Statement finish(db,
                     "UPDATE runs SET status = ?1, "
                     "finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?2");
    finish.Bind(1, RunStatusName(status)).Bind(2, run_id).Run();
    transaction.Commit();
  }
  db.Execute(fmt::format("PRAGMA cache_size = -{}", kCacheKibibytes));
  index_dropped = false;
  finished = true;
  // Fold the WAL into the main file so that the catalogue is one file again.
  // A reader holding an old snapshot can make this fail; the data is safe in
  // the WAL either way, so the result does not matter.
  sqlite3_wal_checkpoint_v2(db.handle(), nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
}

CatalogueWriter::CatalogueWriter(const std::string& path, const WriterOptions& options)
    : impl_(std::make_unique<Impl>(path, options)) {}

CatalogueWriter::~CatalogueWriter() = default;

std::int64_t CatalogueWriter::run_id() const { return impl_->run_id; }
std::int64_t CatalogueWriter::resume_point() const { return impl_->resume_point; }
bool CatalogueWriter::resumed() const { return impl_->resumed; }
std::int64_t CatalogueWriter::pending_mechanisms() const { return impl_->pending_mechanisms; }
Database& CatalogueWriter::database() { return impl_->db; }

std::int64_t CatalogueWriter::AddLeg(const LegRow& leg) {
  return impl_->RollingBackOnError([&] { return impl_->AddLeg(leg); });
}

std::int64_t CatalogueWriter::AddMechanism(const MechanismRow& row) {
  return impl_->RollingBackOnError([&] { return impl_->AddMechanism(row); });
}

void CatalogueWriter::CommitBatch(std::int64_t resume_point) {
  impl_->RollingBackOnError([&] { impl_->CommitBatch(resume_point); });
}

void CatalogueWriter::Rollback() noexcept { impl_->Rollback(); }

void CatalogueWriter::FinishRun(RunStatus status) { impl_->FinishRun(status); }

}  // namespace pocsynth::catalog
