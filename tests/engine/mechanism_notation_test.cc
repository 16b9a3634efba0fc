// The notation `query` prints, read back: symmetric and mixed legs, presets,
// errors with their position, and the printer and parser as inverses.
#include "engine/notation/mechanism_notation.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::engine {
namespace {

std::vector<TopologyMatrix> Matrices(const MechanismSpec& spec) {
  std::vector<TopologyMatrix> out;
  for (const auto& leg : spec.legs) out.push_back(ClosedMatrix(CloseLeg(leg)));
  return out;
}

TEST(MechanismNotation, SymmetricLegsWithPresets) {
  const MechanismSpec spec = ParseMechanismNotation("3-R||R||R||P, base coplanar");
  ASSERT_EQ(spec.legs.size(), 3u);
  EXPECT_EQ(spec.legs[2].joints.size(), 4u);
  EXPECT_EQ(spec.base.preset, ArrangementPreset::kCoplanar);
  EXPECT_EQ(spec.platform.preset, ArrangementPreset::kGeneral);
  EXPECT_EQ(spec.legs[0].label, "leg 1");
}

TEST(MechanismNotation, MixedLegsInOrder) {
  const MechanismSpec spec =
      ParseMechanismNotation("R_|_R-P-R*R*R x3 + R_|_R_|_P, base concurrent, platform parallel");
  ASSERT_EQ(spec.legs.size(), 4u);
  const auto matrices = Matrices(spec);
  EXPECT_EQ(matrices[0], matrices[2]);
  EXPECT_NE(matrices[2], matrices[3]);
  EXPECT_EQ(matrices[0], ClosedMatrix(CloseLeg(ParseChain("U-P-S", "x"))));
  EXPECT_EQ(spec.base.preset, ArrangementPreset::kConcurrent);
  EXPECT_EQ(spec.platform.preset, ArrangementPreset::kParallel);
}

TEST(MechanismNotation, CompactAndExpandedFormsAreOneMechanism) {
  EXPECT_EQ(Matrices(ParseMechanismNotation("U-P-S x3 + U_|_P")),
            Matrices(ParseMechanismNotation("R_|_R-P-R*R*R x3 + R_|_R_|_P")));
  EXPECT_EQ(Matrices(ParseMechanismNotation("3-R||R||C")),
            Matrices(ParseMechanismNotation("3-R||R||R||P")));
}

TEST(MechanismNotation, FormatThenParseGivesTheSameLegs) {
  for (const std::vector<std::string>& chains :
       {std::vector<std::string>{"U-P-S", "U-P-S", "U-P-S", "R_|_R_|_P; 1_|_3"},
        std::vector<std::string>{"R||R", "R||R||R"},
        std::vector<std::string>(3, "R_|_R-P-R_|_R; 1||5; 2||4"),
        std::vector<std::string>{"S"}}) {
    const std::string text =
        FormatMechanismNotation(chains, ArrangementPreset::kCoplanar, ArrangementPreset::kGeneral);
    const MechanismSpec spec = ParseMechanismNotation(text);
    ASSERT_EQ(spec.legs.size(), chains.size()) << text;
    for (std::size_t l = 0; l < chains.size(); ++l) {
      EXPECT_EQ(ClosedMatrix(CloseLeg(spec.legs[l])),
                ClosedMatrix(CloseLeg(ParseChain(chains[l], "x"))))
          << text;
    }
    EXPECT_EQ(spec.base.preset, ArrangementPreset::kCoplanar) << text;
  }
}

TEST(MechanismNotation, ErrorsNameThePosition) {
  const auto message = [](const std::string& text) {
    try {
      ParseMechanismNotation(text);
    } catch (const InvalidMechanism& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("3-U-P-S, bass coplanar"),
            "notation, char 10: expected 'base PRESET' or 'platform PRESET', found 'bass coplanar'");
  EXPECT_EQ(message("3-U-P-S, base round"),
            "notation, char 10: unknown base preset 'round' (general, parallel, coplanar, "
            "concurrent, orthogonal)");
  EXPECT_EQ(message("U-P-S x9"), "notation, char 7: expected xN with N in 1..6 after the chain");
  EXPECT_EQ(message("7-U-P-S"), "notation, char 1: expected N-CHAIN with N in 1..6, such as 3-U-P-S");
  EXPECT_EQ(message("U-P-S x4 + R x3"), "notation, char 12: more than 6 legs");
  EXPECT_NE(message("3-U-Q-S").find("unknown joint letter 'Q'"), std::string::npos);
  EXPECT_NE(message("3-U-P-S, base parallel, base parallel").find("base given twice"),
            std::string::npos);
}

}  // namespace
}  // namespace pocsynth::engine
