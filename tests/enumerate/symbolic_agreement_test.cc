// The symbolic POC route against the twist-space route (issue 24): on every
// symmetric 3-leg candidate of a job, where the codes decide, the DOF, t, r,
// each loop's xi_t and xi_r and the overconstraints equal those of the POC
// rules on the mechanism's own generic realisation (AnalyzePoc at first
// order: the engine the catalogue's instantaneous figures come from). The
// undecided rows are counted by class; their share is asserted against the
// figures measured when the route landed, so that a change that makes the
// codes decide less (or more) is seen.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "engine/analysis/mechanism_analysis.h"
#include "engine/poc/symbolic_poc.h"
#include "enumerate/item_analysis.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/symbolic_screen.h"

namespace pocsynth::enumerate {
namespace {

struct Agreement {
  std::uint64_t valid = 0;
  std::uint64_t decided = 0;
  std::uint64_t disagreeing = 0;
  std::array<std::uint64_t, engine::kSymbolicStatusCount> by_status{};
  std::string first_disagreement;
};

Agreement Compare(int max_joints) {
  const JobLegs legs = BuildJobLegs(max_joints, {}, 2);
  const SymbolicScreen screen(legs.table, 3, 3, 2);
  const SymmetricSource source(legs.table.summaries, 3, 3);
  engine::AnalysisOptions options;
  options.finite_mobility = false;  // the first-order figures the codes give
  options.numeric_check = engine::RunWhen::kNever;
  options.actuation = engine::RunWhen::kNever;
  options.degeneracy = engine::RunWhen::kNever;
  options.vote = false;
  Agreement out;
  for (std::uint64_t i = 0; i < source.size(); ++i) {
    const WorkItem item = source.At(i);
    if (item.leg_count == 0) continue;
    const std::optional<engine::Mechanism> mechanism = MechanismOf(item, legs.table);
    if (!mechanism) continue;
    const std::optional<engine::MechanismAnalysis> analysis =
        engine::TryAnalyseMechanism(*mechanism, options);
    if (!analysis) continue;
    ++out.valid;
    const engine::SymbolicPoc* symbolic = screen.Find(item);
    EXPECT_NE(symbolic, nullptr);
    if (symbolic == nullptr) continue;
    ++out.by_status[static_cast<int>(symbolic->status)];
    if (!symbolic->decided()) continue;
    ++out.decided;
    const engine::PocResult& poc = analysis->poc;
    bool same = poc.dof == symbolic->dof && poc.t == symbolic->t && poc.r == symbolic->r &&
                poc.overconstraints == symbolic->overconstraints;
    for (std::size_t l = 0; l < poc.loops.size() && same; ++l) {
      same = poc.loops[l].xi_t == symbolic->loop_xi_t[l] &&
             poc.loops[l].xi_r == symbolic->loop_xi_r[l];
    }
    if (!same && out.disagreeing++ == 0) {
      out.first_disagreement = legs.generated[item.legs[0]].chain + ", base " +
                               engine::PresetName(item.base) + ", platform " +
                               engine::PresetName(item.platform);
    }
  }
  std::printf("%d joints: %llu valid candidates, %llu decided, %d codes; undecided:", max_joints,
              static_cast<unsigned long long>(out.valid),
              static_cast<unsigned long long>(out.decided), screen.code_count());
  for (int s = 1; s < engine::kSymbolicStatusCount; ++s) {
    std::printf(" %s %llu", engine::SymbolicStatusName(static_cast<engine::SymbolicStatus>(s)),
                static_cast<unsigned long long>(out.by_status[s]));
  }
  std::printf("\n");
  return out;
}

TEST(SymbolicAgreement, DecidedRowsOfTheFourJointJobEqualTheTwistSpaceRoute) {
  const Agreement a = Compare(4);
  EXPECT_EQ(a.disagreeing, 0u) << "first: " << a.first_disagreement;
  // Measured 2026-12-25 with the plane codes of prismatic end joints and of
  // end joints that meet others of their leg: 51 894 of 60 311 decided
  // (48 325 when the route landed).
  EXPECT_EQ(a.valid, 60311u);
  EXPECT_GE(a.decided, 51894u);
}

TEST(SymbolicAgreement, DecidedRowsOfTheFiveJointJobEqualTheTwistSpaceRoute) {
  if (std::getenv("POCSYNTH_LONG_TESTS") == nullptr) {
    GTEST_SKIP() << "1.3 M candidates take a minute or so: set POCSYNTH_LONG_TESTS=1";
  }
  const Agreement a = Compare(5);
  EXPECT_EQ(a.disagreeing, 0u) << "first: " << a.first_disagreement;
  // Measured 2026-12-25: 805 489 of 967 125 (758 127 when the route landed).
  EXPECT_EQ(a.valid, 967125u);
  EXPECT_GE(a.decided, 805489u);
}

}  // namespace
}  // namespace pocsynth::enumerate
