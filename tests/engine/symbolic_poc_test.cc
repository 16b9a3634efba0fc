// The symbolic POC route (engine/poc/symbolic_poc.h) on the literature's
// symmetric mechanisms of examples/published.json (DOF and motion with their
// sources), and the leg codes it reads.
#include "engine/poc/symbolic_poc.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/closed_leg.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/named_mechanisms.h"
#include "engine/poc/leg_poc_code.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

ClosedLeg Closed(const LegSpec& leg) {
  return CloseLegOnce(ClosedMatrix(CloseLeg(leg)), leg.label, 0, 0);
}

LegPocCode CodeOf(const std::string& chain) {
  return LegPocCodeOf(Closed(ParseChain(chain, "leg")), kDefaultPocSeed);
}

// Every symmetric published mechanism (equal legs, preset arrangements):
// the published DOF, t and r (examples/published.json, with the source of
// each) where the codes decide, which they do on all 22. The published figures are
// of the finite motion, which is the first-order one on each of these.
TEST(SymbolicPoc, DecidesThePublishedSymmetricMechanisms) {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/published.json");
  std::map<std::string, nlohmann::json> published;
  for (const auto& entry : nlohmann::json::parse(in)) published[entry["file"]] = entry;
  int symmetric = 0;
  int decided = 0;
  for (const NamedMechanism& named : NamedMechanisms()) {
    const MechanismSpec& spec = named.spec;
    if (spec.base.preset == ArrangementPreset::kMatrix ||
        spec.platform.preset == ArrangementPreset::kMatrix) {
      continue;
    }
    const ClosedLeg first = Closed(spec.legs[0]);
    bool equal = true;
    for (const LegSpec& leg : spec.legs) equal &= Closed(leg).matrix == first.matrix;
    if (!equal) continue;
    ++symmetric;
    const SymbolicPoc symbolic =
        EvaluateSymbolicPoc(static_cast<int>(spec.legs.size()), spec.base.preset,
                            spec.platform.preset, LegPocCodeOf(first, kDefaultPocSeed),
                            kDefaultPocSeed);
    const nlohmann::json& expected = published.at(named.file);
    std::printf("%-45s %s\n", named.name.c_str(), SymbolicStatusName(symbolic.status));
    SCOPED_TRACE(named.name + ": " + SymbolicStatusName(symbolic.status));
    if (!symbolic.decided()) continue;
    ++decided;
    EXPECT_EQ(symbolic.dof, expected["dof"].get<int>());
    EXPECT_EQ(symbolic.t, expected["t"].get<int>());
    EXPECT_EQ(symbolic.r, expected["r"].get<int>());
  }
  EXPECT_EQ(symmetric, 22);
  EXPECT_EQ(decided, 22);  // measured 2026-12-25: every one
}

}  // namespace
}  // namespace pocsynth::engine
