// `pocsynth query`: mechanisms of a catalogue by platform motion, simplest
// first, as text, JSON or CSV (cli-contract.md "pocsynth query", "Query
// filters and grouping").
#pragma once

#include <optional>
#include <string>

#include "catalog/catalogue_rows.h"

namespace pocsynth::cli {

struct QueryOptions {
  std::string db = "catalogue.db";
  std::string poc;  ///< motion label filter, "3T"
  std::optional<int> dof;
  std::optional<int> legs;
  std::optional<int> max_overconstraints;
  std::optional<int> max_joints;     ///< per leg
  std::optional<int> max_prismatic;  ///< per leg
  std::string leg_type;              ///< "RRPRR"; empty for any
  std::string name;                  ///< a literature mechanism of examples/: its legs
  std::string base;                  ///< preset name; empty for any
  std::string platform;
  /// Every stored row; else only mobile rows free of degenerate geometry.
  bool all = false;
  bool pure = false;  ///< only rows whose platform motion is a displacement subgroup
  /// "base": only rows whose best actuation scheme has every motor on the
  /// base; "any": only rows with a valid scheme; empty: no condition.
  std::string actuated;
  std::string group_by;  ///< "type" or empty
  std::optional<long long> limit;
  bool json = false;
  bool csv = false;
};

/// A stored row's numeric check as `query` prints it: "numeric DOF 3 3T,
/// engines agree", "not compared: ...", "not verified".
std::string RowNumericText(const catalog::MechanismRow& m);
/// A stored row's actuation as `query` prints it: "motors 1/1/1 (64
/// schemes)", "no valid motors", "actuation undecided", "actuation not
/// checked".
std::string RowActuationText(const catalog::MechanismRow& m);

/// The catalogue filter of the options, checked; `command` ("query",
/// "report") prefixes the messages. Throws pocsynth::Error.
catalog::Filter FilterOf(const QueryOptions& options, const std::string& command);
/// `text` as one shell word: as it is where it has only letters, digits and
/// ._/+-, else in single quotes.
std::string ShellQuoted(const std::string& text);
/// "pocsynth query --db X --poc 3T --legs 3 --limit 6": the query command
/// that lists the rows of these options.
std::string QueryCommandText(const QueryOptions& options);

/// Prints the matching mechanisms on stdout. Throws pocsynth::Error.
int RunQuery(const QueryOptions& options);

}  // namespace pocsynth::cli
