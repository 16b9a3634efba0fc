// CatalogueReader: SQL for the filters, decoding of packed rows, notation.
#include "catalog/catalogue_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <unordered_map>
#include <utility>
#include <variant>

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

/// A value bound to a query parameter.
using SqlValue = std::variant<std::int64_t, std::string>;

/// WHERE and ORDER BY for a filter, with the values to bind in order.
struct QuerySql {
  std::string where;
  std::string order;
  std::vector<SqlValue> values;
};

/// A field of mechanisms.code in SQL, "((code >> 13) & 31)".
std::string CodeSql(BitField field) { return FieldSql(field, "code"); }

/// The POC method's overconstraints of a row, 6 (k - 1) - sum xi_Lj (6
/// equations per loop, eq. (6)), from the packed code (the expression of the
/// mechanisms_unpacked view).
std::string OverconstraintsSql() {
  std::string sql = fmt::format("(6 * ({} - 1)", CodeSql(code_bits::kLegCount));
  for (int j = 0; j + 1 < kMaxLegs; ++j) sql += " - " + CodeSql(code_bits::Xi(j));
  return sql + ")";
}

/// Prismatic joints of leg `l` (a legs row): its canonical chain writes every
/// joint as one letter R or P, and the `; i OP j` clauses hold no letter.
std::string PrismaticSql(const std::string& l) {
  return fmt::format("(length({0}.chain) - length(replace({0}.chain, 'P', '')))", l);
}

/// Joint letters of leg `l` base to platform: its canonical chain up to the
/// first ';' with the ASCII operators (- || _|_ / * #) removed.
std::string LettersSql(const std::string& l) {
  std::string head = fmt::format(
      "substr({0}.chain, 1, CASE instr({0}.chain, ';') WHEN 0 THEN length({0}.chain) "
      "ELSE instr({0}.chain, ';') - 1 END)", l);
  for (const char* op : {"-", "|", "_", "/", "*", "#", " "}) {
    head = fmt::format("replace({}, '{}', '')", head, op);
  }
  return head;
}

/// Prismatic joints of a mechanism row: k times its leg's, or the sum over
/// its leg set.
std::string RowPrismaticSql() {
  return fmt::format(
      "(CASE WHEN leg_ref > 0 THEN {1} * (SELECT {0} FROM legs AS l WHERE l.id = "
      "leg_ref) ELSE (SELECT sum({0}) FROM leg_sets AS s, json_each(s.legs) AS j JOIN legs AS "
      "l ON l.id = j.value WHERE s.id = -leg_ref) END)",
      PrismaticSql("l"), CodeSql(code_bits::kLegCount));
}

/// mechanisms.actuation (row_codec.h's actuation_bits; k = code & 7): the
/// scheme count, after the best scheme's 3k (positions) or 6k (mask) bits.
std::string SchemeCountSql() {
  namespace bits = actuation_bits;
  return fmt::format("((actuation >> ({} + (CASE WHEN {} THEN {} ELSE {} END) * {})) & {})",
                     bits::kBest, FieldSql(bits::kMaskForm, "actuation"), bits::kMaskBits,
                     bits::kPositionBits, CodeSql(code_bits::kLegCount),
                     BitField{0, bits::kSchemeBits}.Mask());
}
/// The best scheme drives first joints only (motors on the base): by
/// positions, every leg's position 0 (none) or 1; as a mask, no bit outside
/// the first joints. Bits beyond the scheme (the count) are masked off.
std::string BaseActuatedSql() {
  namespace bits = actuation_bits;
  const std::string k = CodeSql(code_bits::kLegCount);
  return fmt::format(
      "(CASE WHEN {0} = 0 "
      "THEN ((actuation >> {1}) & ((1 << ({2} * {3})) - 1) & {4}) = 0 "
      "ELSE ((actuation >> {1}) & ((1 << ({5} * {3})) - 1) & ~{6}) = 0 END)",
      FieldSql(bits::kMaskForm, "actuation"), bits::kBest, bits::kPositionBits, k,
      bits::kBeyondFirstPositions, bits::kMaskBits, bits::kFirstJointsMask);
}

/// WHERE terms and their bound values, in the order the terms are joined.
struct Terms {
  std::vector<std::string> sql;
  std::vector<SqlValue> values;
  void Add(std::string term) { sql.push_back(std::move(term)); }
  void Add(std::string term, SqlValue value) {
    sql.push_back(std::move(term));
    values.push_back(std::move(value));
  }
};

// The motion: t and r on poc_key (or r alone on code), leg count, DOF.
void AddMotionTerms(const Filter& filter, Terms& terms) {
  if (filter.t && filter.r) {
    // Both fixed: one contiguous range of poc_key, already in simplest-first
    // order (joints, then k) in the index.
    const std::int64_t low = PocKey(*filter.t, *filter.r, 0, 0);
    terms.Add("poc_key BETWEEN ? AND ?", low);
    terms.values.push_back(low + (std::int64_t{1} << code_bits::kR.shift) - 1);
  } else if (filter.t) {
    const std::int64_t low = PocKey(*filter.t, 0, 0, 0);
    terms.Add("poc_key BETWEEN ? AND ?", low);
    terms.values.push_back(low + (std::int64_t{1} << code_bits::kT.shift) - 1);
  } else if (filter.r) {
    terms.Add(CodeSql(code_bits::kR) + " = ?", std::int64_t{*filter.r});
  }
  if (filter.legs) {
    // Written on poc_key when the index is used, so SQLite tests it on the
    // index entry before reading the row.
    terms.Add(FieldSql(code_bits::kLegCount, filter.t ? "poc_key" : "code") + " = ?",
              std::int64_t{*filter.legs});
  }
  if (filter.dof) terms.Add(CodeSql(code_bits::kDof) + " = ?", std::int64_t{*filter.dof});
}

/// The default listing (engine::MechanismSummary::Listing; the view's
/// hidden_reason IS NULL): finite dof > 0, a generic geometry (POC status
/// not undecided-geometry), and no bit of the undecided flag, the mobility
/// class or the degeneracy kinds set.
std::string ListedSql() {
  namespace bits = motion_bits;
  const std::int64_t unlisted_bits = bits::kClass.Put(bits::kClass.Mask()) |
                                     bits::kUndecided.Put(1) |
                                     bits::kDegeneracy.Put(bits::kDegeneracy.Mask());
  return fmt::format("{} > 0 AND {} <> {} AND (motion & {}) = 0", CodeSql(code_bits::kDof),
                     CodeSql(code_bits::kStatus),
                     static_cast<int>(engine::PocStatus::kUndecidedGeometry), unlisted_bits);
}

// The finite motion's class, the actuation, overconstraints and presets.
void AddRowTerms(const Filter& filter, Terms& terms) {
  // mechanisms.motion, bits of row_codec.h's motion_bits.
  if (filter.listed_only) terms.Add(ListedSql());
  if (filter.pure_only) terms.Add(FieldSql(motion_bits::kPure, "motion") + " = 1");
  // mechanisms.actuation, bits of row_codec.h's actuation_bits: decided, with
  // a valid scheme (a NULL actuation, not checked, fails both).
  if (filter.actuated_any || filter.actuated_base) {
    const std::string undecided = FieldSql(actuation_bits::kUndecided, "actuation");
    terms.Add(fmt::format("{} = 0 AND {} > 0", undecided, SchemeCountSql()));
  }
  if (filter.actuated_base) terms.Add(BaseActuatedSql());
  if (filter.max_overconstraints) {
    terms.Add(OverconstraintsSql() + " <= ?", std::int64_t{*filter.max_overconstraints});
  }
  if (filter.base) {
    terms.Add(CodeSql(code_bits::kBase) + " = ?", static_cast<std::int64_t>(*filter.base));
  }
  if (filter.platform) {
    terms.Add(CodeSql(code_bits::kPlatform) + " = ?",
              static_cast<std::int64_t>(*filter.platform));
  }
}

// Conditions on every leg: on the leg of a symmetric row, on each leg of a
// leg set (the leg terms' values bound once for each branch).
void AddEveryLegTerm(const Filter& filter, Terms& terms) {
  Terms leg;
  if (filter.max_leg_joints) leg.Add("l.joints <= ?", std::int64_t{*filter.max_leg_joints});
  if (filter.max_leg_prismatic) {
    leg.Add(PrismaticSql("l") + " <= ?", std::int64_t{*filter.max_leg_prismatic});
  }
  if (filter.leg_type) leg.Add(LettersSql("l") + " = ?", NormalizeLegType(*filter.leg_type));
  if (filter.leg_matrix) leg.Add("l.matrix = ?", *filter.leg_matrix);
  if (leg.sql.empty()) return;
  std::string every_leg;
  for (std::size_t i = 0; i < leg.sql.size(); ++i) {
    every_leg += (i == 0 ? "" : " AND ") + leg.sql[i];
  }
  terms.Add(fmt::format(
      "(CASE WHEN leg_ref > 0 THEN leg_ref IN (SELECT l.id FROM legs AS l WHERE {0}) "
      "ELSE NOT EXISTS (SELECT 1 FROM leg_sets AS s, json_each(s.legs) AS j JOIN legs AS l "
      "ON l.id = j.value WHERE s.id = -leg_ref AND NOT ({0})) END)",
      every_leg));
  for (int twice = 0; twice < 2; ++twice) {
    terms.values.insert(terms.values.end(), leg.values.begin(), leg.values.end());
  }
}

std::string OrderSql(const Filter& filter) {
  if (filter.order == Order::kId) return " ORDER BY id";
  // The bits below t and r are joints * 8 + k: fewest joints, then fewest
  // legs (the index order when t and r are fixed: SQLite sorts only within
  // each index group, and stops early under a LIMIT). Then the tie-breakers
  // of Order::kSimplestFirst: prismatic joints, overconstraints, agreeing
  // full-cycle rows (checked, full cycle and agrees all set), general base,
  // general platform.
  const BitField joints_then_legs{0, code_bits::kJoints.End()};
  const bool motion = filter.t && filter.r;
  return fmt::format(" ORDER BY {}, {}, {}, {} * {} * {} DESC, {} <> 0, {} <> 0, id",
                     motion ? "poc_key" : CodeSql(joints_then_legs), RowPrismaticSql(),
                     OverconstraintsSql(), CodeSql(code_bits::kChecked),
                     CodeSql(code_bits::kFullCycle), CodeSql(code_bits::kAgrees),
                     CodeSql(code_bits::kBase), CodeSql(code_bits::kPlatform));
}

QuerySql BuildQuery(const Filter& filter) {
  Terms terms;
  AddMotionTerms(filter, terms);
  AddRowTerms(filter, terms);
  AddEveryLegTerm(filter, terms);
  QuerySql query;
  for (std::size_t i = 0; i < terms.sql.size(); ++i) {
    query.where += (i == 0 ? " WHERE " : " AND ") + terms.sql[i];
  }
  query.values = std::move(terms.values);
  query.order = OrderSql(filter);
  return query;
}

void BindAll(Statement& statement, const std::vector<SqlValue>& values, int& index) {
  for (const SqlValue& value : values) {
    if (const auto* number = std::get_if<std::int64_t>(&value)) {
      statement.Bind(index++, *number);
    } else {
      statement.Bind(index++, std::string_view(std::get<std::string>(value)));
    }
  }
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
  // After the legs: the layout's field widths depend on the leg count.
  UnpackActuationCode(row.ColumnOptionalInt64(4), mechanism);
  // Assigned in place: the strings of the previous entry are reused.
  entry.legs.resize(mechanism.legs.size());
  for (std::size_t i = 0; i < mechanism.legs.size(); ++i) {
    if (entry.legs[i].id != mechanism.legs[i]) entry.legs[i] = Leg(mechanism.legs[i]);
  }
  entry.label = FormatMotionLabel(mechanism.t, mechanism.r);
  entry.notation = MechanismNotation(entry.legs, mechanism.base, mechanism.platform);
  entry.display_notation = DisplayNotation(entry.legs, mechanism.base, mechanism.platform);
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

void CatalogueReader::Scan(const Filter& filter,
                           const std::function<bool(const CatalogueEntry&)>& visit) {
  const QuerySql query = BuildQuery(filter);
  std::string sql =
      "SELECT id, leg_ref, code, motion, actuation FROM mechanisms" + query.where + query.order;
  if (filter.limit) sql += " LIMIT ?";
  Statement select(impl_->db, sql);
  int index = 1;
  BindAll(select, query.values, index);
  if (filter.limit) select.Bind(index++, *filter.limit);
  CatalogueEntry entry;
  try {
    while (select.Step()) {
      impl_->Decode(select, entry);
      if (!visit(entry)) return;
    }
  } catch (const SqliteError& e) {
    // A damaged page is found only when a scan reaches it.
    ThrowUnreadable(e, impl_->db.path());
  }
}

void CatalogueReader::ForEach(const Filter& filter,
                              const std::function<void(const CatalogueEntry&)>& visit) {
  // Scan's SQL applies the limit.
  Scan(filter, [&](const CatalogueEntry& entry) {
    visit(entry);
    return true;
  });
}

std::vector<TypeEntry> CatalogueReader::Types(const Filter& filter) {
  std::vector<TypeEntry> types;
  std::unordered_map<std::string, std::size_t> index_of;
  Filter every = filter;
  every.limit.reset();  // the limit counts types, and every row counts
  Scan(every, [&](const CatalogueEntry& entry) {
    // The legs up to order (equal ids: equal closed leg matrices) and the
    // POC result: rows of one type differ only by their presets.
    const MechanismRow& m = entry.mechanism;
    std::vector<std::int64_t> legs = m.legs;
    std::sort(legs.begin(), legs.end());
    std::string key = fmt::format("{} {} {} {}", m.dof, m.t, m.r, static_cast<int>(m.status));
    for (const std::int64_t leg : legs) key += fmt::format(" {}", leg);
    const auto [found, inserted] = index_of.emplace(std::move(key), types.size());
    if (inserted) types.push_back({entry, 0});
    ++types[found->second].count;
    return true;
  });
  if (filter.limit && static_cast<std::int64_t>(types.size()) > *filter.limit) {
    types.resize(static_cast<std::size_t>(*filter.limit));
  }
  return types;
}

std::optional<CatalogueEntry> CatalogueReader::Entry(std::int64_t id) {
  Statement select(impl_->db, "SELECT id, leg_ref, code, motion, actuation FROM mechanisms WHERE id = ?1");
  select.Bind(1, id);
  try {
    if (!select.Step()) return std::nullopt;
    CatalogueEntry entry;
    impl_->Decode(select, entry);
    return entry;
  } catch (const SqliteError& e) {
    ThrowUnreadable(e, impl_->db.path());
  }
}

std::int64_t CatalogueReader::Count(const Filter& filter) {
  const QuerySql query = BuildQuery(filter);
  Statement count(impl_->db, "SELECT count(*) FROM mechanisms" + query.where);
  int index = 1;
  BindAll(count, query.values, index);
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
    const int t = static_cast<int>(code_bits::kT.Get(key));
    const int r = static_cast<int>(code_bits::kR.Get(key));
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
