// `pocsynth analyze`: one mechanism from a file, legs on the command line, a
// pasted query notation or a catalogue row, analysed and reported.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pocsynth::cli {

struct AnalyzeOptions {
  std::string file;
  std::vector<std::string> legs;
  int leg_count = 0;
  bool leg_count_given = false;
  std::string base = "general";
  std::string platform = "general";
  std::string name;
  /// The notation `query` prints, "3-R||R||R||P, base coplanar".
  std::string mechanism;
  /// A catalogue row: --db X --id N.
  std::string db;
  std::optional<std::int64_t> id;
  bool json = false;
  bool verify = false;
  /// Driven joints to check (--actuated), engine::ParseDrivenJoints' forms.
  std::string actuated;
};

/// Analyses and prints; returns the exit status. Throws InvalidMechanism or
/// pocsynth::Error on bad input.
int RunAnalyze(const AnalyzeOptions& options);

}  // namespace pocsynth::cli
