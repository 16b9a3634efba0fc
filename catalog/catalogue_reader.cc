// CatalogueReader: SQL for the filters, decoding of packed rows, notation.
#include "catalog/catalogue_reader.h"

#include <fmt/format.h>

#include <map>
#include <unordered_map>
#include <utility>

#include "catalog/database.h"
#include "catalog/motion_label.h"
#include "catalog/notation.h"
#include "catalog/row_codec.h"
#include "catalog/schema.h"
#include "catalog/sqlite_error.h"
#include "catalog/statement.h"
#include "engine/error.h"

namespace pocsynth::catalog {
namespace {

/// Memory map for a reader's own connection (SQLite caps it at 2 GiB here);
/// address space only, pages are the OS's file cache.
constexpr std::int64_t kMmapBytes = std::int64_t{1} << 30;
constexpr int kCacheKibibytes = 16 * 1024;

/// WHERE and ORDER BY for a filter, with the values to bind in order.
struct QuerySql {
  std::string where;
  std::string order;
  std::vector<std::int64_t> values;
};

QuerySql BuildQuery(const Filter& filter) {
  QuerySql query;
  std::vector<std::string> terms;
  const bool motion = filter.t && filter.r;
  if (motion) {
    // Both fixed: one contiguous range of poc_key, already in simplest-first
    // order (joints, then k) in the index.
    const std::int64_t low = PocKey(*filter.t, *filter.r, 0, 0);
    terms.push_back("poc_key BETWEEN ? AND ?");
    query.values.push_back(low);
    query.values.push_back(low + (std::int64_t{1} << code_bits::kR) - 1);
  } else if (filter.t) {
    const std::int64_t low = PocKey(*filter.t, 0, 0, 0);
    terms.push_back("poc_key BETWEEN ? AND ?");
    query.values.push_back(low);
    query.values.push_back(low + (std::int64_t{1} << code_bits::kT) - 1);
  } else if (filter.r) {
    terms.push_back("((code >> 9) & 3) = ?");
    query.values.push_back(*filter.r);
  }
  if (filter.legs) {
    // Written on poc_key when the index is used, so SQLite tests it on the
    // index entry before reading the row.
    terms.push_back(filter.t ? "(poc_key & 7) = ?" : "(code & 7) = ?");
    query.values.push_back(*filter.legs);
  }
  if (filter.dof) {
    terms.push_back("((code >> 13) & 31) = ?");
    query.values.push_back(*filter.dof);
  }
  for (std::size_t i = 0; i < terms.size(); ++i) {
    query.where += (i == 0 ? " WHERE " : " AND ") + terms[i];
  }
  if (filter.order == Order::kId) {
    query.order = " ORDER BY id";
  } else {
    // code & 511 is joints * 8 + k: fewest joints, then fewest legs.
    query.order = motion ? " ORDER BY poc_key, id" : " ORDER BY code & 511, id";
  }
  return query;
}

Database& Checked(Database& db) {
  CheckSchema(db);
  return db;
}

}  // namespace

struct CatalogueReader::Impl {
  explicit Impl(Database& database)
      : db(Checked(database)),
        select_leg(db,
                   "SELECT id, joints, matrix, chain, t, r, leg_invariant FROM legs WHERE id = ?1",
                   true),
        select_leg_set(db, "SELECT legs FROM leg_sets WHERE id = ?1", true) {}

  const LegRow& Leg(std::int64_t id);
  const std::vector<std::int64_t>& LegSet(std::int64_t id);
  void Decode(const Statement& row, CatalogueEntry& entry);

  std::unique_ptr<Database> owned;
  Database& db;
  Statement select_leg;
  Statement select_leg_set;
  std::unordered_map<std::int64_t, LegRow> legs;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> leg_sets;
};

const LegRow& CatalogueReader::Impl::Leg(std::int64_t id) {
  if (const auto found = legs.find(id); found != legs.end()) return found->second;
  Statement& select = select_leg;
  select.Bind(1, id);
  if (!select.Step()) {
    select.Reset();
    throw Error(fmt::format("{}: no leg with id {} in the catalogue", db.path(), id));
  }
  LegRow leg;
  leg.id = select.ColumnInt64(0);
  leg.joints = select.ColumnInt(1);
  leg.matrix = select.ColumnText(2);
  leg.chain = select.ColumnText(3);
  leg.t = select.ColumnInt(4);
  leg.r = select.ColumnInt(5);
  leg.leg_invariant = select.ColumnInt(6) != 0;
  select.Reset();
  return legs.emplace(id, std::move(leg)).first->second;
}

const std::vector<std::int64_t>& CatalogueReader::Impl::LegSet(std::int64_t id) {
  if (const auto found = leg_sets.find(id); found != leg_sets.end()) return found->second;
  Statement& select = select_leg_set;
  select.Bind(1, id);
  if (!select.Step()) {
    select.Reset();
    throw Error(fmt::format("{}: no leg set with id {} in the catalogue", db.path(), id));
  }
  std::vector<std::int64_t> legs_of_set = ParseLegSet(select.ColumnText(0));
  select.Reset();
  return leg_sets.emplace(id, std::move(legs_of_set)).first->second;
}

void CatalogueReader::Impl::Decode(const Statement& row, CatalogueEntry& entry) {
  MechanismRow& mechanism = entry.mechanism;
  mechanism.id = row.ColumnInt64(0);
  const std::int64_t leg_ref = row.ColumnInt64(1);
  const int k = UnpackMechanismCode(row.ColumnInt64(2), mechanism);
  UnpackMotionCode(row.ColumnInt64(3), mechanism);
  if (leg_ref > 0) {
    mechanism.legs.assign(k, leg_ref);
  } else {
    mechanism.legs = LegSet(-leg_ref);
    if (mechanism.leg_count() != k) {
      throw Error(fmt::format("{}: mechanism {} has {} legs but its leg set {} lists {}", db.path(),
                              mechanism.id, k, -leg_ref, mechanism.legs.size()));
    }
  }
  // Assigned in place: the strings of the previous entry are reused.
  entry.legs.resize(mechanism.legs.size());
  for (std::size_t i = 0; i < mechanism.legs.size(); ++i) {
    if (entry.legs[i].id != mechanism.legs[i]) entry.legs[i] = Leg(mechanism.legs[i]);
  }
  entry.label = FormatMotionLabel(mechanism.t, mechanism.r);
  entry.notation = MechanismNotation(entry.legs, mechanism.base, mechanism.platform);
}

CatalogueReader::CatalogueReader(const std::string& path) {
  auto database = std::make_unique<Database>(path, Database::Mode::kReadOnly);
  database->Execute("PRAGMA busy_timeout = 10000");
  // The schema check comes first: it names a file that is no catalogue, where
  // the memory-map pragma would only fail with SQLite's bare message.
  impl_ = std::make_unique<Impl>(*database);
  // Index-ordered queries read table pages in random order: mapped pages
  // cost no read() call each, and a larger cache keeps the upper levels.
  database->Execute(fmt::format("PRAGMA mmap_size = {}; PRAGMA cache_size = -{}", kMmapBytes,
                                kCacheKibibytes));
  impl_->owned = std::move(database);
}

CatalogueReader::CatalogueReader(Database& db) : impl_(std::make_unique<Impl>(db)) {}

CatalogueReader::~CatalogueReader() = default;

std::vector<CatalogueEntry> CatalogueReader::Query(const Filter& filter) {
  std::vector<CatalogueEntry> entries;
  ForEach(filter, [&](const CatalogueEntry& entry) { entries.push_back(entry); });
  return entries;
}

void CatalogueReader::ForEach(const Filter& filter,
                              const std::function<void(const CatalogueEntry&)>& visit) {
  const QuerySql query = BuildQuery(filter);
  std::string sql =
      "SELECT id, leg_ref, code, motion FROM mechanisms" + query.where + query.order;
  if (filter.limit) sql += " LIMIT ?";
  Statement select(impl_->db, sql);
  int index = 1;
  for (const std::int64_t value : query.values) select.Bind(index++, value);
  if (filter.limit) select.Bind(index++, *filter.limit);
  CatalogueEntry entry;
  try {
    while (select.Step()) {
      impl_->Decode(select, entry);
      visit(entry);
    }
  } catch (const SqliteError& e) {
    // A damaged page is found only when a scan reaches it.
    ThrowUnreadable(e, impl_->db.path());
  }
}

std::int64_t CatalogueReader::Count(const Filter& filter) {
  const QuerySql query = BuildQuery(filter);
  Statement count(impl_->db, "SELECT count(*) FROM mechanisms" + query.where);
  int index = 1;
  for (const std::int64_t value : query.values) count.Bind(index++, value);
  count.Step();
  return count.ColumnInt64(0);
}

std::vector<LabelCount> CatalogueReader::CountByLabel() {
  // Grouped on the bare poc_key so that SQLite reads only the index; the
  // few thousand keys are summed per (t, r) here.
  Statement select(impl_->db, "SELECT poc_key, count(*) FROM mechanisms GROUP BY poc_key");
  std::map<std::pair<int, int>, std::int64_t> counts;
  while (select.Step()) {
    const std::int64_t key = select.ColumnInt64(0);
    const int t = static_cast<int>((key >> code_bits::kT) & 3);
    const int r = static_cast<int>((key >> code_bits::kR) & 3);
    counts[{t, r}] += select.ColumnInt64(1);
  }
  std::vector<LabelCount> result;
  for (const auto& [motion, count] : counts) {
    result.push_back({motion.first, motion.second, FormatMotionLabel(motion.first, motion.second),
                      count});
  }
  return result;
}

LegRow CatalogueReader::Leg(std::int64_t id) { return impl_->Leg(id); }

std::vector<LegRow> CatalogueReader::Legs() {
  Statement select(impl_->db, "SELECT id FROM legs ORDER BY id");
  std::vector<LegRow> result;
  while (select.Step()) result.push_back(impl_->Leg(select.ColumnInt64(0)));
  return result;
}

std::vector<RunInfo> CatalogueReader::Runs() {
  Statement select(impl_->db,
                   "SELECT id, parameters, program_version, started_at, finished_at, "
                   "resume_point, status FROM runs ORDER BY id");
  std::vector<RunInfo> runs;
  while (select.Step()) {
    RunInfo run;
    run.id = select.ColumnInt64(0);
    run.parameters = select.ColumnText(1);
    run.program_version = select.ColumnText(2);
    run.started_at = select.ColumnText(3);
    run.finished_at = select.ColumnOptionalText(4);
    run.resume_point = select.ColumnInt64(5);
    const std::string status = select.ColumnText(6);
    const std::optional<RunStatus> parsed = RunStatusFromName(status);
    if (!parsed) {
      throw Error(fmt::format("{}: run {} has unknown status '{}'", impl_->db.path(), run.id,
                              status));
    }
    run.status = *parsed;
    runs.push_back(std::move(run));
  }
  return runs;
}

std::optional<RunInfo> CatalogueReader::LatestRun() {
  std::vector<RunInfo> runs = Runs();
  if (runs.empty()) return std::nullopt;
  return std::move(runs.back());
}

bool CatalogueReader::HasQueryIndex() { return catalog::HasQueryIndex(impl_->db); }

}  // namespace pocsynth::catalog
