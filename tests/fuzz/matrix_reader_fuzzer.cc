// libFuzzer target: matrix texts as the command line gives them, read both as
// a leg (--leg) and as a base arrangement (--base); what reads is closed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/poc/mobility.h"
#include "tests/fuzz/leg_round_trip.h"

namespace {

using namespace pocsynth;

void ReadAsLeg(const std::string& text) {
  try {
    const engine::LegSpec leg = engine::ParseLegText(text, "leg 1");
    if (leg.joints.size() > fuzz::kMaxClosedJoints) return;
    fuzz::CheckLegRoundTrips(engine::CloseLeg(leg));
  } catch (const Error&) {
  }
}

// One single-joint leg per matrix row (its diagonal code chooses R or P), so
// that the arrangement's own checks and relations are what gets exercised.
void ReadAsBase(const std::string& text) {
  try {
    engine::MechanismSpec spec;
    spec.base = engine::ParseArrangementText(text, "base");
    const std::size_t legs =
        spec.base.preset == engine::ArrangementPreset::kMatrix ? spec.base.matrix.size() : 3;
    if (legs > 6) return;  // Mechanism's limit; more rows would only be rejected
    for (std::size_t i = 0; i < legs; ++i) {
      const bool prismatic = i < spec.base.matrix.size() && !spec.base.matrix[i].empty() &&
                             spec.base.matrix[i][0] == engine::kPrismaticCode;
      engine::LegSpec leg;
      leg.joints = {prismatic ? engine::JointType::kPrismatic : engine::JointType::kRevolute};
      leg.label = "leg " + std::to_string(i + 1);
      spec.legs.push_back(std::move(leg));
    }
    const engine::Mechanism mechanism(std::move(spec));
    engine::AnalyzePoc(mechanism);
  } catch (const Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ReadAsLeg(text);
  ReadAsBase(text);
  return 0;
}
