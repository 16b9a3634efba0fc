// `pocsynth report`: one offline HTML page of a query's rows, each with its
// drawing, notation, results and the command that analyses it.
#pragma once

#include <string>

#include "cli/query_command.h"

namespace pocsynth::cli {

struct ReportOptions {
  /// query's filters and limit (20 rows unless given): the page shows
  /// exactly the rows `query` lists for them.
  QueryOptions query = [] {
    QueryOptions q;
    q.limit = 20;
    return q;
  }();
  std::string out;  ///< -o report.html
  bool animate = false;
  std::string geometry = "presentation";  ///< --geometry, as draw's
};

/// Writes the page; prints one line. Throws pocsynth::Error.
int RunReport(const ReportOptions& options);

}  // namespace pocsynth::cli
