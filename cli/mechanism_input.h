// The mechanism options shared by `draw` and `export`: FILE.json, --leg /
// --legs / --base / --platform, --mechanism NOTATION, or --db X --id N.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "catalog/catalogue_rows.h"
#include "engine/topology.h"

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

/// The mechanism the options name. `command` prefixes messages ("draw: ...").
/// Throws InvalidMechanism for bad or conflicting input, Error for a
/// catalogue that cannot be read or has no such row.
engine::MechanismSpec SpecFromInput(const MechanismInput& input, const std::string& command);

/// The mechanism of a catalogue row (its legs' closed matrices and presets),
/// named by its notation.
engine::MechanismSpec SpecFromEntry(const catalog::CatalogueEntry& entry);

/// Parses a catalogue notation: "3-R||R||R||P, base coplanar",
/// "U-P-S x3 + R_|_R_|_P, platform concurrent", "R||R". Throws
/// InvalidMechanism naming the part that is wrong.
engine::MechanismSpec SpecFromNotation(const std::string& notation);

}  // namespace pocsynth::cli
