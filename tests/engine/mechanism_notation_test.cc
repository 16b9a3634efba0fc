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

// The parser's message for `text`, or "no error".
std::string MessageOf(const std::string& text) {
  try {
    ParseMechanismNotation(text);
  } catch (const InvalidMechanism& e) {
    return std::string(e.what());
  }
  return std::string("no error");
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

// The Exechon (examples/exechon-2-upr-spr.json): its arrangement matrices
// print as relations between legs and read back to the same closure.
TEST(MechanismNotation, RelationsBetweenLegsAreTheArrangementMatrices) {
  const MechanismSpec spec = ParseMechanismNotation(
      "R_|_R_|_P_|_R; 2||4 x2 + R*R*R-P_|_R, L1.J1 = L2.J1 coaxial, L1.J4 = L2.J4 parallel");
  ASSERT_EQ(spec.legs.size(), 3u);
  ASSERT_EQ(spec.base.preset, ArrangementPreset::kMatrix);
  ASSERT_EQ(spec.platform.preset, ArrangementPreset::kMatrix);
  EXPECT_EQ(spec.base.matrix, (std::vector<std::vector<int>>{{0, 3, 0}, {3, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(spec.platform.matrix, (std::vector<std::vector<int>>{{0, 1, 0}, {1, 0, 0}, {0, 0, 0}}));
  const Mechanism read(spec);
  EXPECT_TRUE(read.closure().Coaxial(read.Global(0, 0), read.Global(1, 0)));
  EXPECT_TRUE(read.closure().Parallel(read.Global(0, 3), read.Global(1, 3)));
  EXPECT_FALSE(read.closure().Parallel(read.Global(0, 0), read.Global(2, 0)));

  // Printed: the same text (diagonals, the joint codes, are not written).
  MechanismSpec file = spec;
  file.base.matrix = {{8, 3, 0}, {3, 8, 0}, {0, 0, 8}};
  file.platform.matrix = {{8, 1, 0}, {1, 8, 0}, {0, 0, 8}};
  const std::string text =
      FormatMechanismNotation({"R_|_R_|_P_|_R; 2||4", "R_|_R_|_P_|_R; 2||4", "R*R*R-P_|_R"},
                              {4, 4, 5}, file.base, file.platform);
  EXPECT_EQ(text,
            "R_|_R_|_P_|_R; 2||4 x2 + R*R*R-P_|_R, L1.J1 = L2.J1 coaxial, L1.J4 = L2.J4 parallel");
  // A preset prints as before, and the preset overload still refuses a matrix.
  EXPECT_EQ(FormatMechanismNotation({"U-P-S", "U-P-S", "U-P-S"}, {6, 6, 6},
                                    Arrangement{ArrangementPreset::kCoplanar, {}, "base"},
                                    Arrangement{ArrangementPreset::kGeneral, {}, "platform"}),
            "3-U-P-S, base coplanar");
  EXPECT_EQ(FormatMechanismNotation({"U-P-S"}, ArrangementPreset::kMatrix,
                                    ArrangementPreset::kGeneral),
            "");
}

TEST(MechanismNotation, RelationsBetweenLegsAreCheckedWhereWritten) {
  EXPECT_EQ(MessageOf("3-R||R, L1.J2 = L2.J1 parallel"),
            "notation, char 9: L1.J2 = L2.J1: a relation between legs joins their first joints "
            "(base) or their last joints (platform)");
  EXPECT_EQ(MessageOf("3-R||R, L1.J1 = L4.J1 parallel"), "notation, char 9: L4: the mechanism has 3 legs");
  EXPECT_EQ(MessageOf("3-R||R, L1.J1 = L2.J1 twisted"),
            "notation, char 9: unknown relation 'twisted' between legs (parallel, perpendicular, "
            "coaxial, common point, coplanar)");
  EXPECT_EQ(MessageOf("3-R||R, L1.J1 = L1.J1 parallel"),
            "notation, char 9: a relation between legs relates two different legs");
  EXPECT_EQ(MessageOf("3-R||R, base parallel, L1.J1 = L2.J1 coaxial"),
            "notation, char 24: base given both as a preset and as relations between legs");
  EXPECT_EQ(MessageOf("3-R||R, L1.J1 = L2.J1 coaxial, L2.J1 = L1.J1 parallel"),
            "notation, char 32: L2 and L1: base relation given twice");
  EXPECT_EQ(MessageOf("3-R||R, L1.J1 = L2.J1 common point"), "no error");
  EXPECT_EQ(MessageOf("3-R||R, L1 = L2 parallel"),
            "notation, char 9: expected a relation between legs such as 'L1.J1 = L2.J1 "
            "coaxial', found 'L1 = L2 parallel'");
}

TEST(MechanismNotation, ErrorsNameThePosition) {
  EXPECT_EQ(MessageOf("3-U-P-S, bass coplanar"),
            "notation, char 10: expected 'base PRESET' or 'platform PRESET', found 'bass coplanar'");
  EXPECT_EQ(MessageOf("3-U-P-S, base round"),
            "notation, char 10: unknown base preset 'round' (general, parallel, coplanar, "
            "concurrent, orthogonal)");
  EXPECT_EQ(MessageOf("U-P-S x9"), "notation, char 7: expected xN with N in 1..6 after the chain");
  EXPECT_EQ(MessageOf("7-U-P-S"), "notation, char 1: expected N-CHAIN with N in 1..6, such as 3-U-P-S");
  EXPECT_EQ(MessageOf("U-P-S x4 + R x3"), "notation, char 12: more than 6 legs");
  EXPECT_NE(MessageOf("3-U-Q-S").find("unknown joint letter 'Q'"), std::string::npos);
  EXPECT_NE(MessageOf("3-U-P-S, base parallel, base parallel").find("base given twice"),
            std::string::npos);
}

}  // namespace
}  // namespace pocsynth::engine
