// One self-contained HTML page of catalogue rows, each with its drawing
// inline (SVG), its notation, results and the command that analyses it.
#pragma once

#include <string>
#include <vector>

namespace pocsynth::draw {

struct ReportRow {
  std::string heading;  ///< "#1234  3-R||R||R||P, base coplanar"
  std::string svg;      ///< a DrawMechanism document
  std::vector<std::string> results;  ///< lines: "DOF 3, 1T2R", "numeric: ..."
  std::string command;  ///< the analyze command, shown to copy
};

/// The page: a title, the query it lists, then one figure per row. No
/// external resource (fonts, scripts, styles), so it works offline.
std::string HtmlReport(const std::string& title, const std::string& query,
                       const std::vector<ReportRow>& rows);

}  // namespace pocsynth::draw
