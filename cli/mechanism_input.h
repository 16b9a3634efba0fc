// The one input resolver of every command that takes one mechanism (analyze,
// draw, export): FILE.json, --leg / --legs / --base / --platform, --mechanism
// NOTATION (or that notation pasted into --leg), or --db X --id N.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "catalog/catalogue_rows.h"
#include "engine/model/topology.h"
#include "engine/notation/named_mechanisms.h"

namespace pocsynth::cli {

struct MechanismInput {
  std::string file;
  std::vector<std::string> legs;
  std::optional<int> leg_count;
  std::string base = "general";
  std::string platform = "general";
  std::string name;
  std::string notation;  ///< --mechanism, as `query` prints it
  std::string db;
  std::optional<std::int64_t> id;
};

/// Adds the options above to `command`.
void AddMechanismInputOptions(CLI::App& command, MechanismInput& input);

/// The mechanism the options name, and the catalogue row it came from.
struct ResolvedMechanism {
  engine::MechanismSpec spec;
  /// Set for --db X --id N: the row, read by id (its spec is
  /// catalog::SpecOfEntry's, named "catalogue row N").
  std::optional<catalog::CatalogueEntry> row;
  /// Set for --mechanism NAME: the literature mechanism of examples/ it
  /// names (its spec is the example file's, named by its published name).
  const engine::NamedMechanism* named = nullptr;
};

/// What a resolved spec is named where the input gives no name of its own:
/// analyze prints --name (a catalogue row: "catalogue row N"); a picture or a
/// model is captioned with the notation it was drawn from (--mechanism, or
/// the row's notation).
enum class SpecName : std::uint8_t { kGiven, kNotation };

/// Resolves the options. `command` prefixes messages ("draw: ..."). A
/// --mechanism notation is read by engine::ParseMechanismNotation, also when
/// pasted into a single --leg (a leg count, '+' or a ", base"/", platform"
/// part make it one). Throws InvalidMechanism for bad or conflicting input,
/// Error for a catalogue that cannot be read or has no such row.
ResolvedMechanism ResolveMechanism(const MechanismInput& input, const std::string& command,
                                   SpecName name = SpecName::kGiven);

/// ResolveMechanism(input, command, SpecName::kNotation).spec: draw's and
/// export's mechanism.
engine::MechanismSpec SpecFromInput(const MechanismInput& input, const std::string& command);

}  // namespace pocsynth::cli
