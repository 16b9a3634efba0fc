// `pocsynth report`: one offline HTML page of a query's rows, each with its
// drawing, notation, results and the command that analyses it.
#pragma once

#include <optional>
#include <string>

namespace pocsynth::cli {

struct ReportOptions {
  std::string db = "catalogue.db";
  std::string poc;  ///< motion label filter, "1T2R"
  std::optional<int> dof;
  std::optional<int> legs;
  long long limit = 20;
  std::string out;  ///< -o report.html
  bool animate = false;
};

/// Writes the page; prints one line. Throws pocsynth::Error.
int RunReport(const ReportOptions& options);

}  // namespace pocsynth::cli
