// libFuzzer target: the JSON mechanism reader, then what `analyze` does next:
// close the mechanism, run the POC procedure, print every leg's chain.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/poc/mobility.h"
#include "tests/fuzz/leg_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pocsynth;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const engine::Mechanism mechanism(engine::ParseMechanismJson(text, "fuzz.json"));
    engine::AnalyzePoc(mechanism);
    for (int l = 0; l < mechanism.leg_count(); ++l) {
      fuzz::CheckLegRoundTrips(engine::CloseLeg(mechanism.leg(l)));
    }
  } catch (const Error&) {
  }
  return 0;
}
