// SqliteError: a failed SQLite call (tier 2), carrying SQLite's code and message.
#pragma once

#include <string>

#include "engine/error.h"

namespace pocsynth::catalog {

/// A SQLite call failed. `what()` is one line: "<where>: <SQLite message>
/// (SQLite code <n>)", e.g. "catalogue.db: insert leg: UNIQUE constraint
/// failed: legs.matrix (SQLite code 2067)".
class SqliteError : public Error {
 public:
  /// `code` is the (extended) SQLite result code, `where` names the file and
  /// the operation, `message` is SQLite's own message.
  SqliteError(int code, const std::string& where, const std::string& message);

  /// Extended result code (SQLITE_CONSTRAINT_UNIQUE, SQLITE_BUSY, ...).
  int code() const { return code_; }
  /// Primary result code: code() & 0xff.
  int primary_code() const { return code_ & 0xff; }
  const std::string& sqlite_message() const { return sqlite_message_; }
  /// SQLITE_FULL: the disk (or the file's page limit) is full.
  bool disk_full() const;

 private:
  int code_;
  std::string sqlite_message_;
};

}  // namespace pocsynth::catalog
