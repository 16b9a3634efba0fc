// SqliteError's message.
#include "catalog/sqlite_error.h"

#include <sqlite3.h>
#include <fmt/format.h>

namespace pocsynth::catalog {

SqliteError::SqliteError(int code, const std::string& where, const std::string& message)
    : Error(fmt::format("{}: {} (SQLite code {})", where, message, code)),
      code_(code),
      sqlite_message_(message) {}

bool SqliteError::disk_full() const { return primary_code() == SQLITE_FULL; }

}  // namespace pocsynth::catalog
