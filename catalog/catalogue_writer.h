// CatalogueWriter: writes one enumeration run into a catalogue file, in
// batches whose commit also records the run's resume point.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "catalog/catalogue_rows.h"

namespace pocsynth::catalog {

class Database;

/// Writes legs and mechanisms of one run. Rows go into the current batch
/// (one transaction); CommitBatch commits them together with
/// runs.resume_point, so after a crash (even kill -9) the catalogue holds
/// exactly the committed batches and the resume point that matches them.
/// Any exception thrown by a member that writes rolls back the current batch
/// (the catalogue stays at the last commit) and leaves the writer usable.
/// Single-threaded; not copyable or movable.
class CatalogueWriter {
 public:
  /// Opens or creates the catalogue `path` (":memory:" for tests) with WAL,
  /// synchronous=NORMAL, and starts a run:
  /// - a new or empty file gets the schema (schema/catalogue.sql) and a run;
  /// - a file that already holds a run is refused with an Error unless
  ///   `options.resume`, which continues its latest run: the parameters must
  ///   be the same JSON (else Error), resume_point() says where to restart;
  ///   a file to be resumed is checked first (PRAGMA quick_check), and a
  ///   damaged one refused (Error);
  /// - any other file, SQLite or not, or another schema version, is refused
  ///   (Error) before anything is written to it.
  /// Throws Error or SqliteError.
  CatalogueWriter(const std::string& path, const WriterOptions& options);
  /// Rolls back rows added since the last CommitBatch; never throws. The run
  /// stays "running" and can be resumed.
  ~CatalogueWriter();
  CatalogueWriter(const CatalogueWriter&) = delete;
  CatalogueWriter& operator=(const CatalogueWriter&) = delete;

  std::int64_t run_id() const;
  /// Generation items fully written: 0 for a new run; for a resumed run the
  /// value of its last committed batch (generation restarts right after).
  std::int64_t resume_point() const;
  /// True when an existing run was continued.
  bool resumed() const;

  /// The id of the leg whose matrix is `leg.matrix`, inserted when new
  /// (legs are deduplicated by the exact matrix text). Throws Error for a
  /// field out of range (joints 1..6, t and r 0..3, empty matrix or chain).
  std::int64_t AddLeg(const LegRow& leg);

  /// Appends a mechanism and returns its id (ids follow insertion order, so
  /// the same rows in the same order give the same ids, resumed or not).
  /// `row.legs` are ids returned by AddLeg; k identical legs are stored as
  /// one reference, mixed legs through a deduplicated leg set. Throws Error
  /// for an unknown leg or a field out of the packed range (row_codec.h).
  std::int64_t AddMechanism(const MechanismRow& row);

  /// Commits the rows added since the last commit and sets
  /// runs.resume_point = `resume_point` in the same transaction.
  /// Precondition: `resume_point` >= resume_point(). Throws SqliteError.
  void CommitBatch(std::int64_t resume_point);

  /// Discards the rows added since the last commit. Never throws.
  void Rollback() noexcept;

  /// Mechanisms added since the last commit.
  std::int64_t pending_mechanisms() const;

  /// Ends the run: sets its status and finished_at, builds the query index
  /// (one transaction), then checkpoints the WAL into the main file.
  /// Preconditions: nothing pending (CommitBatch or Rollback first) and
  /// `status` is not kRunning. Throws SqliteError. Adding rows afterwards is
  /// a bug.
  void FinishRun(RunStatus status = RunStatus::kFinished);

  /// The connection, e.g. for a CatalogueReader on ":memory:" in tests.
  Database& database();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pocsynth::catalog
