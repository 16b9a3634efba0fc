// The enumeration's writer stage on a catalogue: analysed items become
// catalogue rows, committed in large transactions with the resume point.
// Its own target (pocsynth_catalog_sink): the one place where enumerate's
// pipeline meets the catalogue, so that catalog proper knows nothing of
// enumerate and enumerate nothing of SQLite.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "catalog/catalogue_writer.h"
#include "enumerate/job_legs.h"
#include "enumerate/pipeline.h"

namespace pocsynth::catalog {

/// Adds every leg of the job (the same order on every run, so ids match
/// between runs, shards and resumes); returns the catalogue id per leg.
std::vector<std::int64_t> AddJobLegs(CatalogueWriter& writer, const enumerate::JobLegs& legs);

/// The catalogue row of an analysed item; `leg_ids` maps leg-table indices.
MechanismRow RowOf(const enumerate::AnalysedItem& item, const std::vector<std::int64_t>& leg_ids);

/// Writes each analysed batch; commits when 50 000 rows are pending or a
/// second has passed, with the resume point of the last batch written.
class CatalogueSink : public enumerate::BatchSink {
 public:
  CatalogueSink(CatalogueWriter& writer, const std::vector<std::int64_t>& leg_ids,
                std::uint64_t begin)
      : writer_(writer), leg_ids_(leg_ids), end_(begin) {}

  void WriteBatch(const std::vector<enumerate::AnalysedItem>& items, std::uint64_t begin,
                  std::uint64_t end) override;
  /// Commits what is pending with the resume point of the last batch.
  void Flush() { Commit(end_); }

 private:
  static constexpr std::int64_t kRowsPerCommit = 50000;
  static constexpr std::chrono::milliseconds kMaxCommitDelay{1000};
  void Commit(std::uint64_t end);

  CatalogueWriter& writer_;
  const std::vector<std::int64_t>& leg_ids_;
  std::uint64_t end_;
  std::chrono::steady_clock::time_point last_commit_ = std::chrono::steady_clock::now();
};

}  // namespace pocsynth::catalog
