// The scan for JSON nesting depth and out-of-range numbers.
#include "engine/notation/json_limits.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace pocsynth::engine {

namespace {

bool IsNumberChar(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

/// Longest number text quoted in a message (a literal can be megabytes).
constexpr std::size_t kQuotedNumberChars = 24;

}  // namespace

std::optional<JsonLimitProblem> FindJsonLimitProblem(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      // Skip the string; an unterminated one is the parser's to report.
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return JsonLimitProblem{i, fmt::format("nesting deeper than {}", kMaxJsonDepth)};
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i;
      while (end < text.size() && IsNumberChar(text[end])) ++end;
      const std::string number(text.substr(i, end - i));
      // nlohmann reads integers beyond 64 bits as doubles, and fails with an
      // exception that carries no position on a double that overflows.
      errno = 0;
      const double value = std::strtod(number.c_str(), nullptr);
      if (errno == ERANGE && std::isinf(value)) {
        const std::string shown = number.size() <= kQuotedNumberChars
                                      ? number
                                      : number.substr(0, kQuotedNumberChars) + "...";
        return JsonLimitProblem{i, fmt::format("number {} is out of range", shown)};
      }
      i = end - 1;
    }
  }
  return std::nullopt;
}

}  // namespace pocsynth::engine
