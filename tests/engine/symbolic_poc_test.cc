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

// The codes of legs whose POC the seed paper's Table 1 and 2 give.
TEST(LegPocCode, ReadsTheSubspacesAndCentresOfKnownLegs) {
  // R||R||R (planar G3): translations in the plane normal to the axes, one
  // rotation along them; a rotation about any point of the plane's normal
  // line mod the translations: a centre.
  const LegPocCode planar = CodeOf("R||R||R");
  ASSERT_TRUE(planar.coded());
  EXPECT_EQ(planar.translations.dim, 2);
  EXPECT_EQ(planar.translations.direction.to[0], Bearing::kParallel);  // normal || a
  EXPECT_EQ(planar.rotations.dim, 1);
  EXPECT_EQ(planar.rotations.direction.to[0], Bearing::kParallel);
  EXPECT_NE(planar.centre, Centre::kNone);
  // R*R*R (spherical S3): no translation, every rotation, about the point
  // where the end joints meet.
  const LegPocCode spherical = CodeOf("R*R*R");
  EXPECT_EQ(spherical.translations.dim, 0);
  EXPECT_EQ(spherical.rotations.dim, 3);
  EXPECT_EQ(spherical.centre, Centre::kAtMeet);
  EXPECT_TRUE(spherical.ends.first_in_point && spherical.ends.last_in_point);
  EXPECT_EQ(spherical.first_point_rotations.dim, 3);
  EXPECT_TRUE(spherical.centre_at_first_point);
  // R-R-R with general axes: three rotations with pitch about every point.
  const LegPocCode general = CodeOf("R-R-R");
  EXPECT_EQ(general.translations.dim, 0);
  EXPECT_EQ(general.rotations.dim, 3);
  EXPECT_EQ(general.centre, Centre::kNone);
  // U-P-S: the S centre is a centre of the whole leg (its translations
  // absorb what the U's rotations drag along).
  const LegPocCode ups = CodeOf("U-P-S");
  EXPECT_EQ(ups.translations.dim, 3);
  EXPECT_EQ(ups.rotations.dim, 3);
  // Equal codes pack equal, different ones differently.
  EXPECT_EQ(PackLegPocCode(planar), PackLegPocCode(CodeOf("R||R||R")));
  EXPECT_NE(PackLegPocCode(planar), PackLegPocCode(spherical));
  EXPECT_NE(PackLegPocCode(spherical), PackLegPocCode(general));
}

// The route's result does not depend on the seed of its end joints and
// placements (a test of genericity, as AnalyzePoc's).
TEST(SymbolicPoc, DoesNotDependOnTheSeed) {
  for (const char* chain : {"R_|_P-S", "R_|_R-P-R_|_R; 1||5; 2||4", "R||R||R", "R*R*R"}) {
    const LegPocCode code = CodeOf(chain);
    for (const ArrangementPreset base : {ArrangementPreset::kGeneral, ArrangementPreset::kCoplanar,
                                         ArrangementPreset::kConcurrent}) {
      const SymbolicPoc one = EvaluateSymbolicPoc(3, base, ArrangementPreset::kGeneral, code, 1);
      const SymbolicPoc other = EvaluateSymbolicPoc(3, base, ArrangementPreset::kGeneral, code, 99);
      EXPECT_EQ(one.status, other.status) << chain;
      EXPECT_EQ(one.dof, other.dof) << chain;
      EXPECT_EQ(one.t, other.t) << chain;
      EXPECT_EQ(one.r, other.r) << chain;
      EXPECT_EQ(one.overconstraints, other.overconstraints) << chain;
    }
  }
}

}  // namespace
}  // namespace pocsynth::engine
