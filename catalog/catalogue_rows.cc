// Small helpers of the row types.
#include "catalog/catalogue_rows.h"

#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/error.h"

namespace pocsynth::catalog {

std::string LegMatrixText(const std::vector<std::vector<int>>& matrix) {
  std::vector<std::string> rows;
  rows.reserve(matrix.size());
  for (const std::vector<int>& row : matrix) {
    rows.push_back(fmt::format("[{}]", fmt::join(row, ",")));
  }
  return fmt::format("[{}]", fmt::join(rows, ","));
}

const char* RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning: return "running";
    case RunStatus::kFinished: return "finished";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

std::optional<RunStatus> RunStatusFromName(std::string_view name) {
  for (RunStatus status :
       {RunStatus::kRunning, RunStatus::kFinished, RunStatus::kFailed, RunStatus::kInterrupted}) {
    if (name == RunStatusName(status)) return status;
  }
  return std::nullopt;
}

std::string NormalizeLegType(std::string_view letters) {
  std::string out;
  for (std::size_t i = 0; i < letters.size(); ++i) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(letters[i])));
    switch (c) {
      case 'R': out += "R"; break;
      case 'P': out += "P"; break;
      case 'C': out += "RP"; break;
      case 'U': out += "RR"; break;
      case 'S': out += "RRR"; break;
      case '-': break;
      default:
        if (std::isspace(static_cast<unsigned char>(c))) break;
        throw Error(fmt::format("leg type '{}', char {}: '{}' is not a joint letter (R, P, or C, "
                                "U, S for RP, RR, RRR)",
                                letters, i + 1, letters[i]));
    }
  }
  if (out.empty()) throw Error(fmt::format("leg type '{}': no joint letters", letters));
  return out;
}

}  // namespace pocsynth::catalog
