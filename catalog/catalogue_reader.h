// CatalogueReader: queries a catalogue (mechanisms by POC label, DOF, leg
// count; simplest first) and reads its runs.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "catalog/catalogue_rows.h"

namespace pocsynth::catalog {

class Database;

/// Reads a catalogue; single-threaded. Query order (Filter::order):
/// kSimplestFirst (see Order) uses the query index when both t and r are
/// given; kId is the generation order. Without the index (a run still being
/// written) queries scan. Every filter is SQL: the default listing was decided
/// when the rows were written (Filter::listed_only).
class CatalogueReader {
 public:
  /// Opens `path` read-only. Throws SqliteError when it cannot be opened,
  /// Error when it is not a catalogue of this schema version.
  explicit CatalogueReader(const std::string& path);
  /// Reads through an open connection (e.g. CatalogueWriter::database() on
  /// ":memory:"), which must outlive the reader. Throws Error like above.
  explicit CatalogueReader(Database& db);
  ~CatalogueReader();
  CatalogueReader(const CatalogueReader&) = delete;
  CatalogueReader& operator=(const CatalogueReader&) = delete;

  /// The matching mechanisms, in the filter's order, up to its limit.
  std::vector<CatalogueEntry> Query(const Filter& filter);
  /// The same, one entry at a time, without holding them all (for a full
  /// listing of a large catalogue). The entry is valid during the call.
  void ForEach(const Filter& filter, const std::function<void(const CatalogueEntry&)>& visit);
  /// Number of matching mechanisms (the limit is ignored).
  std::int64_t Count(const Filter& filter);
  /// The types of the matching mechanisms (TypeEntry), each with its
  /// first row in the filter's order as representative and its number of
  /// matching rows, in the order of their representatives; the limit counts
  /// types. Reads every matching row.
  std::vector<TypeEntry> Types(const Filter& filter);
  /// The mechanism with this id; nullopt when there is none.
  std::optional<CatalogueEntry> Entry(std::int64_t id);
  /// Mechanisms per platform motion of the POC rules, by t then r.
  std::vector<LabelCount> CountByLabel();

  /// The leg with this id; throws Error when there is none.
  LegRow Leg(std::int64_t id);
  /// Every leg, by id.
  std::vector<LegRow> Legs();

  /// Every run, by id, and the latest one (nullopt when there is none).
  std::vector<RunInfo> Runs();
  std::optional<RunInfo> LatestRun();

  /// Whether the query index exists (built when a run finishes).
  bool HasQueryIndex();

 private:
  // Matching rows in order, up to the limit; stops when `visit` returns false.
  void Scan(const Filter& filter, const std::function<bool(const CatalogueEntry&)>& visit);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pocsynth::catalog
