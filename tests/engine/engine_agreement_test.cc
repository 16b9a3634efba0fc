// Seeded property test: on random valid mechanisms the POC engine and the
// numeric screw check agree; results are invariant under leg order, the
// realisation seed and a rigid change of the base frame.
#include <map>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"
#include "engine/analysis/engine_agreement.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {
namespace {

constexpr int kMechanisms = 1000;

// A random chain of 1..6 joints with random operators and clauses; relations
// are drawn with weights that make structured legs (parallel, concurrent)
// as common as general ones.
std::string RandomChain(std::mt19937_64& rng) {
  static const char* kOps[] = {"-", "||", "_|_", "/", "*", "#", "||", "_|_", "*"};
  static const char* kLetters[] = {"R", "P", "R", "U", "S", "C"};
  std::string chain;
  int joints = 0;
  const int target = 1 + static_cast<int>(rng() % 6);
  while (joints < target) {
    const char* letter = kLetters[rng() % 6];
    const int size = letter[0] == 'S' ? 3 : (letter[0] == 'U' || letter[0] == 'C') ? 2 : 1;
    if (joints + size > 6) continue;
    if (joints > 0) chain += kOps[rng() % 9];
    chain += letter;
    joints += size;
  }
  const int clauses = static_cast<int>(rng() % 3);
  for (int c = 0; c < clauses && joints > 2; ++c) {
    const int a = 1 + static_cast<int>(rng() % joints);
    const int b = 1 + static_cast<int>(rng() % joints);
    if (std::abs(a - b) > 1) chain += fmt::format("; {}{}{}", a, kOps[rng() % 9], b);
  }
  return chain;
}

struct Sample {
  MechanismSpec spec;
  std::string text;
};

std::vector<Sample> RandomMechanisms(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  static const char* kPresets[] = {"general", "parallel", "coplanar", "concurrent", "orthogonal"};
  std::vector<Sample> samples;
  while (static_cast<int>(samples.size()) < count) {
    const int legs = 2 + static_cast<int>(rng() % 3);
    const bool symmetric = rng() % 2 == 0;
    Sample sample;
    std::vector<std::string> chains;
    const std::string first = RandomChain(rng);
    for (int l = 0; l < legs; ++l) chains.push_back(symmetric || l == 0 ? first : RandomChain(rng));
    const std::string base = kPresets[rng() % 5];
    const std::string platform = kPresets[rng() % 5];
    try {
      for (int l = 0; l < legs; ++l) {
        sample.spec.legs.push_back(ParseChain(chains[l], fmt::format("leg {}", l + 1)));
      }
      sample.spec.base = ParseArrangementText(base, "base");
      sample.spec.platform = ParseArrangementText(platform, "platform");
      // Valid: closes without contradiction and admits a geometry (the
      // closure does not catch every impossible one; realising does).
      AnalyzePoc(Mechanism(sample.spec));
    } catch (const InvalidMechanism&) {
      continue;
    }
    sample.text = fmt::format("{} | base {} | platform {}", fmt::join(chains, " + "), base, platform);
    samples.push_back(std::move(sample));
  }
  return samples;
}

TEST(EngineAgreement, PocAndNumericAgreeOnRandomMechanisms) {
  const auto samples = RandomMechanisms(kMechanisms, 20261212);
  int agree = 0, compared = 0, undecided = 0, no_geometry = 0, finite_undecided = 0;
  std::map<std::string, int> by_label;
  std::map<std::string, int> by_class;  // "POC route class/numeric route class"
  std::vector<std::string> disagreements;
  NumericOptions options;
  options.full_cycle = false;  // agreement is about the generic pose
  for (const auto& sample : samples) {
    const Mechanism m(sample.spec);
    const PocResult poc = AnalyzePoc(m);
    const NumericResult numeric = CheckNumerically(m, options);
    if (numeric.status == NumericStatus::kNoGeometry ||
        poc.status == PocStatus::kUndecidedGeometry) {
      // Both must then say so: the relations leave a choice.
      EXPECT_EQ(poc.status, PocStatus::kUndecidedGeometry) << sample.text;
      if (no_geometry < 8) std::printf("  undecided geometry: %s (%s)\n", sample.text.c_str(), numeric.detail.c_str());
      ++no_geometry;
      continue;
    }
    ASSERT_EQ(numeric.status, NumericStatus::kOk) << sample.text << ": " << numeric.detail;
    ++by_class[fmt::format("{}/{}", MobilityClassName(poc.mobility.mobility_class),
                           MobilityClassName(numeric.finite.mobility_class))];
    if (!EnginesComparable(poc, numeric)) {
      // Both are the declared topology's motion: only an undecided finite
      // analysis leaves them uncompared.
      EXPECT_TRUE(!poc.mobility.decided || !numeric.finite.decided) << sample.text;
      ++finite_undecided;
      continue;
    }
    ++compared;
    ++by_label[poc.label];
    // Finite with finite (design.md section 7).
    if (poc.dof == numeric.dof && poc.t == numeric.t && poc.r == numeric.r) {
      ++agree;
    } else {
      disagreements.push_back(fmt::format("{}: POC dof {} {} vs numeric dof {} {}", sample.text,
                                          poc.dof, poc.label, numeric.dof, numeric.label));
    }
    undecided += poc.status != PocStatus::kDecided;
  }
  std::string labels;
  for (const auto& [label, n] : by_label) labels += fmt::format(" {}:{}", label, n);
  std::printf("engine agreement: %d / %d compared (%.2f%%), %d with undecided geometry, %d "
              "degenerate-leg; labels:%s\n",
              agree, compared, 100.0 * agree / std::max(compared, 1), no_geometry, undecided,
              labels.c_str());
  std::string classes;
  for (const auto& [name, n] : by_class) classes += fmt::format(" {}:{}", name, n);
  std::printf("finite mobility classes (POC/numeric):%s; %d not compared (a finite mobility "
              "undecided)\n",
              classes.c_str(), finite_undecided);
  for (const auto& d : disagreements) std::printf("  disagreement: %s\n", d.c_str());
  EXPECT_TRUE(disagreements.empty());
  EXPECT_GE(compared, kMechanisms * 9 / 10);
  // The sample must exercise more than immobile mechanisms.
  EXPECT_GE(by_label.size(), 6u);
}

TEST(EngineAgreement, InvariantUnderLegOrderSeedAndBaseFrame) {
  const auto samples = RandomMechanisms(150, 77);
  for (const auto& sample : samples) {
    const Mechanism m(sample.spec);
    const PocResult poc = AnalyzePoc(m);
    if (poc.status == PocStatus::kUndecidedGeometry) continue;
    // Leg order: reverse the legs (base/platform presets are symmetric).
    MechanismSpec reversed = sample.spec;
    std::reverse(reversed.legs.begin(), reversed.legs.end());
    const PocResult poc_reversed = AnalyzePoc(Mechanism(reversed));
    EXPECT_EQ(poc_reversed.dof, poc.dof) << sample.text;
    EXPECT_EQ(poc_reversed.label, poc.label) << sample.text;
    // Seed of the POC engine's generic realisation.
    const PocResult poc_seeded = AnalyzePoc(m, 987654321);
    EXPECT_EQ(poc_seeded.dof, poc.dof) << sample.text;
    EXPECT_EQ(poc_seeded.label, poc.label) << sample.text;
    // Numeric: another seed and a random rigid base frame.
    NumericOptions options;
    options.full_cycle = false;
    options.seed = 4242;
    options.random_base_frame = true;
    const NumericResult moved = CheckNumerically(m, options);
    ASSERT_EQ(moved.status, NumericStatus::kOk) << sample.text;
    if (!EnginesComparable(poc, moved)) continue;  // a finite mobility undecided
    EXPECT_EQ(moved.dof, poc.dof) << sample.text;
    EXPECT_EQ(moved.label, poc.label) << sample.text;
  }
}

}  // namespace
}  // namespace pocsynth::engine
