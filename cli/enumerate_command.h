// `pocsynth enumerate`: the batch job (legs -> mechanisms -> analysis ->
// catalogue) per cli-contract.md.
#pragma once

#include <string>
#include <vector>

namespace pocsynth::cli {

struct EnumerateOptions {
  std::string db = "catalogue.db";
  std::string legs = "3";  ///< "3" or "2-4"
  int max_joints = 5;
  std::string target;  ///< "1T2R"; empty for the exhaustive symmetric run
  int threads = 0;     ///< 0: every core
  bool resume = false;
  /// Numeric check: "mobile" (every stored mechanism with DOF > 0), "all",
  /// or "none".
  std::string verify = "mobile";
  /// "i/N": only the i-th (0-based) of N balanced parts of the job; empty
  /// for the whole job.
  std::string shard;
  /// Legs added to the generated ones (chain notation), e.g. "U-P-S".
  std::vector<std::string> with_legs;
  /// The symbolic POC screen: "on" (with --target, drop the candidates it
  /// decides cannot move as the target), "off", or "compare" (analyse every
  /// candidate and compare the decided ones with the twist-space route).
  std::string screen = "on";
  /// Both --legs and --max-joints were given; else the plan (legs, joints,
  /// candidates) is printed before the job starts.
  bool limits_given = true;
};

/// Runs the job; returns the exit status (0 done, 130 interrupted).
/// Throws pocsynth::Error on bad options or an unusable catalogue.
int RunEnumerate(const EnumerateOptions& options);

/// Parses "3" or "2-4" into [min, max] within 1..6. Throws Error.
std::pair<int, int> ParseLegRange(const std::string& text);
/// Parses "i/N" (0 <= i < N). Throws Error.
std::pair<int, int> ParseShard(const std::string& text);

}  // namespace pocsynth::cli
