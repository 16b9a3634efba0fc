// Limits on JSON input that nlohmann's parser does not enforce itself:
// nesting depth and numbers beyond the range of a double.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace pocsynth::engine {

/// Deepest nesting of arrays and objects accepted. A mechanism file nests 5
/// deep (file, legs, leg, matrix, row); anything far deeper is not a
/// mechanism, and refusing it bounds the parser's memory.
inline constexpr int kMaxJsonDepth = 32;

/// Where a JSON text passes a limit: `byte` is the 0-based offset of the
/// offending token's first character, `detail` says what ("nesting deeper
/// than 32", "number 1e999 is out of range").
struct JsonLimitProblem {
  std::size_t byte = 0;
  std::string detail;
};

/// The first place where `text` passes a limit, or nullopt. One linear scan;
/// syntax errors are left to the parser (the scan only skips strings).
std::optional<JsonLimitProblem> FindJsonLimitProblem(std::string_view text);

}  // namespace pocsynth::engine
