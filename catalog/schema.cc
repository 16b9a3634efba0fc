// Creation and version check of the catalogue schema.
#include "catalog/schema.h"

#include <sqlite3.h>
#include <fmt/format.h>

#include <algorithm>

#include "catalog/database.h"
#include "catalog/schema_sql.h"
#include "catalog/sqlite_error.h"
#include "catalog/statement.h"
#include "engine/error.h"

namespace pocsynth::catalog {
namespace {

// SQLite opens any file lazily and reports one that is no database, or a
// damaged one, on the first statement that reads it, with that statement's
// text; the user needs the file named and what is wrong with it.
template <typename Read>
auto Readable(Database& db, Read&& read) {
  try {
    return read();
  } catch (const SqliteError& e) {
    ThrowUnreadable(e, db.path());
  }
}

// " (runs.parameters: {...})" of the first run, or "" when none is readable.
std::string RunParametersText(Database& db) {
  try {
    Statement select(db, "SELECT parameters FROM runs ORDER BY id LIMIT 1");
    if (select.Step()) return fmt::format(" (runs.parameters: {})", select.ColumnText(0));
  } catch (const SqliteError&) {
    // No runs table in this version: the message stands without it.
  }
  return "";
}

}  // namespace

std::string_view SchemaSql() { return generated::kSchemaSql; }

void ApplySchema(Database& db) { db.Execute(std::string(SchemaSql())); }

void ThrowUnreadable(const SqliteError& error, const std::string& path) {
  if (error.primary_code() == SQLITE_NOTADB) {
    throw Error(fmt::format("{} is not a pocsynth catalogue (not an SQLite database)", path));
  }
  if (error.primary_code() == SQLITE_CORRUPT) {
    throw Error(fmt::format("{} is damaged (truncated or corrupt): {}", path,
                            error.sqlite_message()));
  }
  throw error;
}

bool IsEmptyDatabase(Database& db) {
  return Readable(db, [&] {
    Statement count(db, "SELECT count(*) FROM sqlite_schema");
    count.Step();
    return count.ColumnInt64(0) == 0;
  });
}

std::optional<int> ReadSchemaVersion(Database& db) {
  return Readable(db, [&]() -> std::optional<int> {
    Statement has_meta(
        db, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'meta'");
    has_meta.Step();
    if (has_meta.ColumnInt64(0) == 0) return std::nullopt;
    Statement version(db, "SELECT value FROM meta WHERE key = 'schema_version'");
    if (!version.Step()) return std::nullopt;
    return version.ColumnInt(0);
  });
}

void CheckSchema(Database& db) {
  const std::optional<int> version = ReadSchemaVersion(db);
  if (!version) {
    throw Error(fmt::format("{} is not a pocsynth catalogue ({})", db.path(),
                            IsEmptyDatabase(db) ? "an empty database"
                                                : "no schema_version in a meta table"));
  }
  if (*version < kSchemaVersion) {
    // Version 1 stored first-order (instantaneous) mobility as the result,
    // version 2 no actuation, version 3 the mechanism's motion where only an
    // operation mode keeps the declared relations, version 4 no listing
    // decision (the degenerate geometry was computed at query time), version
    // 5 the closure's motion where it breaks a declared relation at a
    // regular configuration, version 6 results that one realisation left in
    // doubt (the routes disagreeing, or a motion at a non-regular reference
    // configuration) decided on that realisation; none can be migrated
    // without analysing the rows again.
    const char* what = *version == 1   ? "first-order mobility"
                       : *version == 2 ? "no actuation schemes"
                       : *version == 3 ? "no operation modes of the declared relations"
                       : *version == 4 ? "no stored degenerate geometry, which the listing needs"
                       : *version == 5 ? "motions that break the declared relations stored as "
                                         "the answer"
                                       : "doubtful results decided on one realisation, without "
                                         "a vote over realisations";
    throw Error(fmt::format(
        "{} has catalogue schema version {} ({}); this program reads version "
        "{}: rebuild it with `pocsynth enumerate --db NEW.db` and the parameters of its run{}",
        db.path(), *version, what, kSchemaVersion, RunParametersText(db)));
  }
  if (*version != kSchemaVersion) {
    throw Error(fmt::format("{} has catalogue schema version {}; this program reads version {}",
                            db.path(), *version, kSchemaVersion));
  }
}

void CheckIntact(Database& db) {
  Readable(db, [&] {
    // One row "ok", or up to this many rows naming the problems.
    Statement check(db, "PRAGMA quick_check(1)");
    check.Step();
    std::string verdict = check.ColumnText(0);
    if (verdict != "ok") {
      // SQLite puts "*** in database main ***" on a line of its own.
      std::replace(verdict.begin(), verdict.end(), '\n', ' ');
      throw Error(fmt::format("{} is damaged (truncated or corrupt): {}", db.path(), verdict));
    }
  });
}

bool HasQueryIndex(Database& db) {
  Statement find(db, "SELECT count(*) FROM sqlite_schema WHERE type = 'index' AND name = ?1");
  find.Bind(1, kQueryIndexName);
  find.Step();
  return find.ColumnInt64(0) != 0;
}

}  // namespace pocsynth::catalog
