// JSON mechanism files (mechanism-format.md section 1) and the JSON form of
// legs and arrangements.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/topology.h"

namespace pocsynth::engine {

/// Largest mechanism file read. Six legs of six joints with matrices and a
/// long name take a few kilobytes; the limit refuses a wrong file (an image,
/// a log) before reading it, in bounded time and memory.
inline constexpr std::uintmax_t kMaxMechanismFileBytes = std::uintmax_t{1} << 20;

/// Parses a mechanism file's text. `source` names the file in messages;
/// syntax errors give line:column, content errors the JSON path and leg.
MechanismSpec ParseMechanismJson(const std::string& text, const std::string& source);

/// Reads and parses a file. Throws InvalidMechanism if it cannot be read or
/// is larger than kMaxMechanismFileBytes.
MechanismSpec ReadMechanismFile(const std::string& path);

/// A leg given as chain text or as matrix JSON text ("[[8,2],[2,9]]").
LegSpec ParseLegText(const std::string& text, const std::string& leg_label);

/// A mechanism from leg texts (chains or matrix JSON, numbered "leg 1"...)
/// and base/platform texts (preset names or matrix JSON), as on the command
/// line. Throws InvalidMechanism.
MechanismSpec SpecFromTexts(const std::vector<std::string>& legs, const std::string& base,
                            const std::string& platform, const std::string& name = "");

/// An arrangement given as a preset name or a matrix ("[[8,5],[5,8]]").
Arrangement ParseArrangementText(const std::string& text, const std::string& where);

}  // namespace pocsynth::engine
