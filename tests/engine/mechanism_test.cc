// The mechanism closure: the enumerator's fast construction (legs closed
// once, arrangements stated in one fixpoint) gives exactly the closure of
// stating every relation one by one.
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/mechanism.h"
#include "engine/realisation/geometric_realisation.h"
#include "enumerate/leg_generator.h"

namespace pocsynth::engine {
namespace {

constexpr ArrangementPreset kPresets[] = {
    ArrangementPreset::kGeneral, ArrangementPreset::kParallel, ArrangementPreset::kCoplanar,
    ArrangementPreset::kConcurrent, ArrangementPreset::kOrthogonal};

// Every pair's display code and class layout: two closures with the same
// signature are the same closure.
std::vector<int> Signature(const Closure& closure) {
  std::vector<int> out;
  for (int a = 0; a < closure.size(); ++a) {
    out.push_back(closure.DirectionClass(a));
    out.push_back(closure.LineClass(a));
    out.push_back(closure.PointClass(a));
    out.push_back(closure.PlaneClass(a));
    for (int b = a + 1; b < closure.size(); ++b) {
      out.push_back(static_cast<int>(closure.DisplayCode(a, b)));
    }
  }
  for (const auto& [a, b] : closure.PerpendicularPairs()) {
    out.push_back(a);
    out.push_back(b);
  }
  return out;
}

std::optional<std::vector<int>> SignatureOf(const MechanismSpec& spec,
                                            const std::vector<const ClosedLeg*>* legs) {
  try {
    return Signature(legs ? Mechanism(*legs, spec.base, spec.platform).closure()
                          : Mechanism(spec).closure());
  } catch (const InvalidMechanism&) {
    return std::nullopt;
  }
}

// The preset written as a k x k matrix of one relation on every pair: the
// matrix path states each cell with its own Closure::Add.
Arrangement AsMatrix(ArrangementPreset preset, int k, const std::string& where) {
  Relation relation = Relation::kArbitrary;
  if (preset == ArrangementPreset::kParallel) relation = Relation::kParallel;
  if (preset == ArrangementPreset::kConcurrent) relation = Relation::kCommonPoint;
  if (preset == ArrangementPreset::kOrthogonal) relation = Relation::kPerpendicular;
  Arrangement out{ArrangementPreset::kMatrix, {}, where};
  out.matrix.assign(k, std::vector<int>(k, static_cast<int>(relation)));
  for (int i = 0; i < k; ++i) out.matrix[i][i] = 0;
  return out;
}

class MechanismConstruction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    legs_ = new std::vector<enumerate::GeneratedLeg>(enumerate::GenerateLegs(4));
  }
  static void TearDownTestSuite() { delete legs_; }
  // A deterministic sample of the generated legs (every 7th: all joint
  // counts and relation kinds occur).
  static std::vector<const enumerate::GeneratedLeg*> Sample() {
    std::vector<const enumerate::GeneratedLeg*> out;
    for (std::size_t i = 0; i < legs_->size(); i += 7) out.push_back(&(*legs_)[i]);
    return out;
  }
  static std::vector<enumerate::GeneratedLeg>* legs_;
};

std::vector<enumerate::GeneratedLeg>* MechanismConstruction::legs_ = nullptr;

TEST_F(MechanismConstruction, LegClosuresGiveTheSameClosureAsStatingEveryClause) {
  int compared = 0, invalid = 0;
  for (const auto* leg : Sample()) {
    const ClosedLeg closed = CloseLegOnce(leg->matrix, "leg", leg->t, leg->r);
    for (int k : {2, 3}) {
      for (ArrangementPreset base : kPresets) {
        for (ArrangementPreset platform : kPresets) {
          MechanismSpec spec;
          spec.legs.assign(k, LegFromMatrix(leg->matrix, "leg"));
          spec.base.preset = base;
          spec.platform.preset = platform;
          const std::vector<const ClosedLeg*> parts(k, &closed);
          const auto slow = SignatureOf(spec, nullptr);
          const auto fast = SignatureOf(spec, &parts);
          ASSERT_EQ(slow.has_value(), fast.has_value()) << leg->chain << " k=" << k;
          if (!slow) {
            ++invalid;
            continue;
          }
          EXPECT_EQ(*slow, *fast) << leg->chain << " k=" << k;
          ++compared;
        }
      }
    }
  }
  // Both outcomes must occur, or the comparison proves little.
  EXPECT_GT(compared, 1000);
  EXPECT_GT(invalid, 100);
}

TEST_F(MechanismConstruction, QuietConstructionAndRealisationAreTheThrowingOnesWithoutTheException) {
  // The enumerator's path (Mechanism::TryOf, TryRealiseGeometry) must fail
  // exactly where the throwing one does, with its message, and otherwise give
  // the same closure and the same realisation. k = 4 reaches the orthogonal
  // preset's leg limit, a fourth kind of refusal.
  int compared = 0, contradictions = 0, no_geometry = 0;
  for (const auto* leg : Sample()) {
    const ClosedLeg closed = CloseLegOnce(leg->matrix, "leg", leg->t, leg->r);
    for (int k : {2, 3, 4}) {
      const std::vector<const ClosedLeg*> parts(k, &closed);
      for (ArrangementPreset base : kPresets) {
        for (ArrangementPreset platform : kPresets) {
          const Arrangement b{base, {}, "base"}, p{platform, {}, "platform"};
          std::string thrown;
          std::optional<Mechanism> loud;
          try {
            loud.emplace(parts, b, p);
          } catch (const InvalidMechanism& e) {
            thrown = e.what();
          }
          std::string why;
          const std::optional<Mechanism> quiet = Mechanism::TryOf(parts, b, p, {}, &why);
          ASSERT_EQ(loud.has_value(), quiet.has_value()) << leg->chain << " k=" << k;
          EXPECT_EQ(quiet.has_value(), Mechanism::TryOf(parts, b, p).has_value());
          if (!quiet) {
            EXPECT_EQ(why, thrown) << leg->chain;
            ++contradictions;
            continue;
          }
          ASSERT_EQ(Signature(quiet->closure()), Signature(loud->closure())) << leg->chain;
          std::string no_geometry_why;
          const std::optional<Realisation> realised =
              TryRealiseGeometry(*quiet, 0x5eed, &no_geometry_why);
          try {
            const Realisation loud_realised = RealiseGeometry(*loud, 0x5eed);
            ASSERT_TRUE(realised.has_value()) << leg->chain;
            ASSERT_EQ(realised->axes.size(), loud_realised.axes.size());
            for (std::size_t j = 0; j < realised->axes.size(); ++j) {
              EXPECT_EQ(realised->axes[j].direction, loud_realised.axes[j].direction);
              EXPECT_EQ(realised->axes[j].point, loud_realised.axes[j].point);
            }
            ++compared;
          } catch (const InvalidMechanism& e) {
            EXPECT_FALSE(realised.has_value()) << leg->chain;
            EXPECT_EQ(no_geometry_why, e.what());
            ++no_geometry;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(contradictions, 100);
  EXPECT_GT(no_geometry, 0);
}

TEST_F(MechanismConstruction, PresetsStatedAtOnceEqualTheirMatrixStatedCellByCell) {
  int compared = 0;
  for (const auto* leg : Sample()) {
    for (int k : {2, 3}) {
      for (ArrangementPreset base : kPresets) {
        for (ArrangementPreset platform : kPresets) {
          // The coplanar preset also requires non-parallel axes, which no
          // matrix code says: it has no matrix equivalent.
          if (base == ArrangementPreset::kCoplanar || platform == ArrangementPreset::kCoplanar) {
            continue;
          }
          MechanismSpec preset;
          preset.legs.assign(k, LegFromMatrix(leg->matrix, "leg"));
          preset.base.preset = base;
          preset.platform.preset = platform;
          MechanismSpec matrix = preset;
          if (base != ArrangementPreset::kGeneral) matrix.base = AsMatrix(base, k, "base");
          if (platform != ArrangementPreset::kGeneral) {
            matrix.platform = AsMatrix(platform, k, "platform");
          }
          const auto a = SignatureOf(preset, nullptr);
          const auto b = SignatureOf(matrix, nullptr);
          ASSERT_EQ(a.has_value(), b.has_value()) << leg->chain << " k=" << k;
          if (a) {
            EXPECT_EQ(*a, *b) << leg->chain << " k=" << k;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(Mechanism, ArrangementContradictionNamesTheArrangement) {
  MechanismSpec spec;
  const LegSpec leg{{JointType::kRevolute, JointType::kPrismatic}, {}, "leg"};
  spec.legs.assign(3, leg);
  spec.platform.preset = ArrangementPreset::kConcurrent;  // last joints are P
  try {
    Mechanism mechanism(spec);
    FAIL() << "a common point with a prismatic joint was accepted";
  } catch (const InvalidMechanism& error) {
    EXPECT_NE(std::string(error.what()).find("platform (concurrent)"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace pocsynth::engine
