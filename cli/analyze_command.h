// `pocsynth analyze`: one mechanism from a file, legs on the command line, a
// pasted query notation or a catalogue row, analysed and reported.
#pragma once

#include <string>

#include "cli/mechanism_input.h"

namespace pocsynth::cli {

struct AnalyzeOptions {
  /// The mechanism: the options every one-mechanism command takes.
  MechanismInput input;
  bool json = false;
  bool verify = false;
  /// Driven joints to check (--actuated), engine::ParseDrivenJoints' forms.
  std::string actuated;
};

/// Analyses and prints; returns the exit status. Throws InvalidMechanism or
/// pocsynth::Error on bad input.
int RunAnalyze(const AnalyzeOptions& options);

}  // namespace pocsynth::cli
