// Output directions named by the base or platform plane (before "generic"):
// Hunt's 3-RPS translates along the normal of its base plane (its R axes lie
// in that plane, tangent to the base circle), which no joint axis gives.
#include "engine/poc/arrangement_directions.h"

#include <gtest/gtest.h>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_notation.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

PocResult Poc(const std::string& notation) {
  return AnalyzePoc(Mechanism(ParseMechanismNotation(notation)));
}

TEST(ArrangementDirections, ThreeRpsTranslatesNormalToTheBasePlane) {
  const PocResult poc = Poc("3-R_|_P-S, base coplanar");
  EXPECT_EQ(poc.label, "1T2R");
  EXPECT_EQ(poc.translations.refs, std::vector<std::string>{"\u22a5base plane"});
  // Its two rotation axes move with the dimensions: named generic.
  EXPECT_EQ(poc.rotations.refs, std::vector<std::string>{"generic"});
}

TEST(ArrangementDirections, ThePlatformPlaneToo) {
  // The same legs reversed: S-P-R with the R axes in the platform plane.
  const PocResult poc = Poc("3-S-P_|_R, platform coplanar");
  EXPECT_EQ(poc.label, "1T2R");
  EXPECT_EQ(poc.translations.refs, std::vector<std::string>{"\u22a5platform plane"});
}

TEST(ArrangementDirections, JointAxesComeFirst) {
  // 3-PRS with parallel guides: the translation is along the guides.
  const PocResult poc = Poc("3-P_|_R-S, base parallel");
  EXPECT_EQ(poc.translations.refs, std::vector<std::string>{"L1.J1"});
}

TEST(ArrangementDirections, NoPlaneWithoutACoplanarEnd) {
  const Mechanism mechanism(ParseMechanismNotation("3-R_|_P-S"));
  const Realisation geometry = RealiseGeometry(mechanism, 1);
  EXPECT_EQ(NameByArrangement(Subspace3::Span(std::vector<Eigen::Vector3d>{Eigen::Vector3d::UnitZ()}),
                              mechanism, geometry),
            "");
}

}  // namespace
}  // namespace pocsynth::engine
