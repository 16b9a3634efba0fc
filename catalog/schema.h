// The embedded catalogue schema (schema/catalogue.sql): version, creation and
// the check that a file is a catalogue this program can read.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace pocsynth::catalog {

class Database;
class SqliteError;

/// meta.schema_version written by schema/catalogue.sql.
inline constexpr int kSchemaVersion = 7;
/// The query index, dropped while a run writes and rebuilt when it finishes.
inline constexpr const char* kQueryIndexName = "mechanisms_by_poc";

/// The text of schema/catalogue.sql, embedded at build time.
std::string_view SchemaSql();

/// Creates every table, view and index of the schema that is missing (the
/// script is idempotent). Throws SqliteError.
void ApplySchema(Database& db);

/// True when the database holds no table, view or index at all (a new file,
/// or an empty one: SQLite reads a 0-byte file as an empty database). Throws
/// Error naming the file when SQLite cannot read it as a database: "<path>
/// is not a pocsynth catalogue (not an SQLite database)", "<path> is damaged
/// (truncated or corrupt): ...".
bool IsEmptyDatabase(Database& db);

/// meta.schema_version, or nullopt when there is no meta table.
std::optional<int> ReadSchemaVersion(Database& db);

/// Throws Error unless `db` is a catalogue of kSchemaVersion: "<path> is not
/// a pocsynth catalogue" (also for a file that is no SQLite database at all),
/// "<path> is damaged ..." when SQLite finds it truncated or corrupt, or
/// "<path> has catalogue schema version 2; this program reads version 1".
/// Reads only the schema and meta; never writes.
void CheckSchema(Database& db);

/// Throws Error "<path> is damaged (...)" unless SQLite's structural check
/// (PRAGMA quick_check: every page, b-tree and record; not index contents)
/// finds the file intact. Reads the whole file: for a writer about to
/// continue a catalogue, not for every query.
void CheckIntact(Database& db);

/// Throws `error` in the user's terms when SQLite says that `path` is no
/// database (Error "<path> is not a pocsynth catalogue (not an SQLite
/// database)") or is damaged (Error "<path> is damaged (truncated or
/// corrupt): <SQLite message>"); otherwise throws `error` itself.
[[noreturn]] void ThrowUnreadable(const SqliteError& error, const std::string& path);

/// Whether the query index exists (absent while a run is being written).
bool HasQueryIndex(Database& db);

}  // namespace pocsynth::catalog
