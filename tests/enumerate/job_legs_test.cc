// The legs of a job are checked once: the own POC the check reports is the
// one AnalyzePoc finds for the leg alone (the independent computation the
// leg table used to repeat per leg), and a designer's leg is refused with
// its label.
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/poc/mobility.h"
#include "enumerate/item_analysis.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/work_item.h"

namespace pocsynth::enumerate {
namespace {

TEST(JobLegs, CheckedPocIsTheLegsOwnAnalyzePoc) {
  const JobLegs job = BuildJobLegs(4, {"U-P-S"});
  ASSERT_EQ(job.generated.size(), job.table.summaries.size());
  ASSERT_EQ(job.generated.back().label, "--with-leg 1");  // U-P-S, added last
  ASSERT_EQ(job.table.legs.back().spec.label, "--with-leg 1");
  int spatial = 0;
  for (std::size_t i = 0; i < job.generated.size(); ++i) {
    const GeneratedLeg& leg = job.generated[i];
    engine::MechanismSpec single;
    single.legs.push_back(engine::LegFromMatrix(leg.matrix, leg.label));
    // The leg's POC is the POC rules' (first order, the instantaneous
    // figures): a leg whose own motion breaks a relation that a mechanism's
    // closure may keep (leg_invariant 0) moves less on its own.
    const engine::PocResult poc = engine::AnalyzePoc(engine::Mechanism(single));
    const engine::FiniteMobility& rules = poc.mobility;
    ASSERT_EQ(leg.t, rules.instantaneous_t) << leg.chain;
    ASSERT_EQ(leg.r, rules.instantaneous_r) << leg.chain;
    if (leg.leg_invariant) {
      EXPECT_EQ(poc.t, rules.instantaneous_t) << leg.chain;
      EXPECT_EQ(poc.r, rules.instantaneous_r) << leg.chain;
    }
    const LegSummary& summary = job.table.summaries[i];
    EXPECT_EQ(summary.t, leg.t) << leg.chain;
    EXPECT_EQ(summary.r, leg.r) << leg.chain;
    EXPECT_EQ(summary.joints, leg.joint_count) << leg.chain;
    EXPECT_EQ(summary.first_revolute, leg.matrix.front().front() == engine::kRevoluteCode);
    EXPECT_EQ(summary.last_revolute, leg.matrix.back().back() == engine::kRevoluteCode);
    EXPECT_EQ(job.table.legs[i].matrix, leg.matrix);
    spatial += poc.t == 3 && poc.r == 3;
  }
  EXPECT_GT(spatial, 0);  // some legs (U-P-S) are unconstrained
  // A generated leg given again adds nothing.
  EXPECT_EQ(BuildJobLegs(3, {"R||R||R"}).generated.size(), BuildJobLegs(3).generated.size());
}

// A catalogue row's notation analyses to the row's mechanism: the legs of
// the catalogue are their matrices (engine::LegFromMatrix), a designer's are
// chains; for every leg of up to 4 joints, as 3 copies with every base x
// platform preset, both give one closure (or both are refused). Before the
// mechanism read each leg as its closed matrix, 25 of these 41 200 differed
// (R_|_P#P||R; 1#3; 1*4 with a coplanar platform: R4 lies in the leg's
// coplanar class, which the matrix states and the chain derives only when
// no preset has put R4 in another class first).
TEST(JobLegs, AChainAndItsMatrixGiveOneMechanism) {
  const JobLegs job = BuildJobLegs(4);
  int compared = 0;
  for (const GeneratedLeg& leg : job.generated) {
    for (const engine::ArrangementPreset base : kPresets) {
      for (const engine::ArrangementPreset platform : kPresets) {
        engine::MechanismSpec from_matrix, from_chain;
        for (int l = 0; l < 3; ++l) {
          from_matrix.legs.push_back(engine::LegFromMatrix(leg.matrix, "leg"));
          from_chain.legs.push_back(engine::ParseChain(leg.chain, "leg"));
        }
        from_matrix.base.preset = from_chain.base.preset = base;
        from_matrix.platform.preset = from_chain.platform.preset = platform;
        std::optional<engine::Mechanism> a, b;
        try {
          a.emplace(from_matrix);
        } catch (const InvalidMechanism&) {
        }
        try {
          b.emplace(from_chain);
        } catch (const InvalidMechanism&) {
        }
        ASSERT_EQ(a.has_value(), b.has_value()) << leg.chain;
        if (!a) continue;
        ++compared;
        const int n = a->total_joints();
        for (int i = 0; i < n; ++i) {
          for (int j = i + 1; j < n; ++j) {
            ASSERT_EQ(a->closure().DisplayCode(i, j), b->closure().DisplayCode(i, j))
                << leg.chain << ", base " << engine::PresetName(base) << ", platform "
                << engine::PresetName(platform) << ": " << a->closure().name(i) << " - "
                << a->closure().name(j);
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 30000);
}

TEST(JobLegs, ADesignersInvalidLegIsRefusedWithItsLabel) {
  for (const std::string chain : {"R||R||R||R", "R-R-R; 1/3", "X-R"}) {
    try {
      LegOfChain(chain, "--with-leg 2");
      ADD_FAILURE() << chain << " accepted";
    } catch (const InvalidMechanism& e) {
      EXPECT_NE(std::string(e.what()).find("--with-leg 2"), std::string::npos) << e.what();
    }
  }
}

// Each leg is closed once between generation and analysis: building the
// table closes every leg once (its clause closure), and analysing
// mechanisms (POC route with finite mobility, numeric check, actuation)
// closes no leg again, however many mechanisms share it. Counted by
// engine::LegClosingCount, which every leg closer increments.
TEST(JobLegs, EachLegIsClosedOnceBetweenGenerationAndAnalysis) {
  const std::vector<GeneratedLeg> legs = GenerateLegs(3);
  const std::uint64_t before_table = engine::LegClosingCount();
  const LegTable table = LegTableOf(legs);
  EXPECT_EQ(engine::LegClosingCount() - before_table, legs.size());
  const SymmetricSource source(table.summaries, 3, 3);
  const std::uint64_t before_analysis = engine::LegClosingCount();
  int analysed = 0, verified = 0;
  for (std::uint64_t index = 0; index < source.size() && index < 3000; index += 7) {
    const AnalysedItem item = AnalyseItem(source.At(index), table, AnalysisOptions{});
    analysed += item.outcome == Outcome::kAnalysed;
    verified += item.summary.numeric.has_value();
  }
  EXPECT_GT(analysed, 100);
  EXPECT_GT(verified, 10);
  EXPECT_EQ(engine::LegClosingCount(), before_analysis);
}

}  // namespace
}  // namespace pocsynth::enumerate
