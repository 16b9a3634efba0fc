// libFuzzer target: the chain notation parser; every chain that parses and
// closes must round-trip through the printer and the closed matrix.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/check.h"
#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"
#include "tests/fuzz/leg_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pocsynth;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const engine::LegSpec leg = engine::ParseChain(text, "leg 1");
    POCSYNTH_CHECK(!leg.joints.empty());
    if (leg.joints.size() > fuzz::kMaxClosedJoints) return 0;
    fuzz::CheckLegRoundTrips(engine::CloseLeg(leg));
  } catch (const Error&) {
    // Bad input, reported cleanly: anything else escapes and is a finding.
  }
  return 0;
}
