// A count with its noun in the right number: "1 mechanism", "2 mechanisms".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace pocsynth::cli {

/// "<n> <singular>" for n == 1, else "<n> <plural>" (plural: singular + "s"
/// when not given).
inline std::string CountText(std::uint64_t n, std::string_view singular,
                             std::string_view plural = {}) {
  if (n == 1) return fmt::format("1 {}", singular);
  if (plural.empty()) return fmt::format("{} {}s", n, singular);
  return fmt::format("{} {}", n, plural);
}

}  // namespace pocsynth::cli
