// POC labels "<t>T<r>R" read back into (t, r), for queries such as --poc 1T2R.
#pragma once

#include <string>
#include <string_view>

namespace pocsynth::catalog {

struct MotionType {
  int t = 0;  ///< translations, 0..3
  int r = 0;  ///< rotations, 0..3
  friend bool operator==(const MotionType&, const MotionType&) = default;
};

/// Parses "3T", "3R", "1T2R", "3T1R", "0" (also "0T3R" style, lower case,
/// and rotations first: "2R1T", the literature's other order). Throws Error
/// ("bad POC label 'x': ...") for anything else.
MotionType ParseMotionLabel(std::string_view label);

/// "<t>T<r>R" with a zero part left out, "0" when both are zero
/// (engine::MotionLabel).
std::string FormatMotionLabel(int t, int r);

}  // namespace pocsynth::catalog
