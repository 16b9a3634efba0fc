// Parsing of POC labels.
#include "catalog/motion_label.h"

#include <fmt/format.h>

#include <cctype>

#include "engine/error.h"
#include "engine/model/topology.h"

namespace pocsynth::catalog {

MotionType ParseMotionLabel(std::string_view label) {
  const auto fail = [&]() -> MotionType {
    throw Error(fmt::format(
        "bad POC label '{}': expected <t>T<r>R (or <r>R<t>T) with t, r in 0..3, such as 3T, "
        "3R, 1T2R, 2R1T or 0",
        label));
  };
  if (label == "0") return {};
  MotionType motion;
  bool seen_t = false;
  bool seen_r = false;
  std::size_t i = 0;
  while (i < label.size()) {
    if (i + 1 >= label.size() || label[i] < '0' || label[i] > '3') return fail();
    const int count = label[i] - '0';
    const char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(label[i + 1])));
    // Either order: the literature writes 2R1T as often as 1T2R.
    if (kind == 'T' && !seen_t) {
      motion.t = count;
      seen_t = true;
    } else if (kind == 'R' && !seen_r) {
      motion.r = count;
      seen_r = true;
    } else {
      return fail();
    }
    i += 2;
  }
  if (!seen_t && !seen_r) return fail();
  return motion;
}

std::string FormatMotionLabel(int t, int r) { return engine::MotionLabel(t, r); }

}  // namespace pocsynth::catalog
