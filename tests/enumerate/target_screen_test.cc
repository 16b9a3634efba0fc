// The symbolic screen in the pipeline (issue 24): with a target, the rows a
// run stores are the same with the screen as without it, every one of the
// target's motion, while the screen drops candidates before any realisation;
// in compare mode the screen's decided figures equal the twist-space
// route's on every stored row.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/analysis/mechanism_summary.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/pipeline.h"
#include "enumerate/symbolic_screen.h"

namespace pocsynth::enumerate {
namespace {

struct StoredRow {
  std::uint64_t index = 0;
  engine::MechanismSummary summary;
  bool operator==(const StoredRow&) const = default;
};

class RecordingSink : public BatchSink {
 public:
  void WriteBatch(const std::vector<AnalysedItem>& items, std::uint64_t, std::uint64_t) override {
    for (const auto& item : items) rows.push_back({item.item.index, item.summary});
  }
  std::vector<StoredRow> rows;
};

struct JobRun {
  std::vector<StoredRow> rows;
  PipelineSummary summary;
};

JobRun RunJob(const MechanismSource& source, const LegTable& table, std::optional<MotionTarget> target,
           const SymbolicScreen* screen, ScreenUse use) {
  PipelineOptions options;
  options.threads = 2;
  options.end = source.size();
  options.target = target;
  options.screen = screen;
  options.screen_use = use;
  RecordingSink sink;
  JobRun run;
  run.summary = RunPipeline(source, table, sink, options);
  run.rows = std::move(sink.rows);
  return run;
}

TEST(TargetScreen, StoresTheSameRowsAsTheUnscreenedRunAndDropsBeforeRealising) {
  // Legs of up to 3 joints, 2 and 3 legs: the targets' candidates (from
  // 200 for 3T to 5 000 for 1T1R) run in about a second together.
  const JobLegs legs = BuildJobLegs(3, {}, 2);
  const SymbolicScreen screen(legs.table, 2, 3, 2);
  std::uint64_t dropped = 0;
  for (const MotionTarget target : {MotionTarget{3, 0}, MotionTarget{2, 1}, MotionTarget{0, 3},
                                    MotionTarget{1, 2}, MotionTarget{1, 1}}) {
    SCOPED_TRACE(testing::Message() << target.t << "T" << target.r << "R");
    const TargetSource source(legs.table.summaries, 2, 3, target.t, target.r);
    const JobRun plain = RunJob(source, legs.table, target, nullptr, ScreenUse::kOff);
    const JobRun screened = RunJob(source, legs.table, target, &screen, ScreenUse::kDrop);
    EXPECT_EQ(plain.rows, screened.rows);
    EXPECT_EQ(plain.summary.screened, 0u);
    for (const StoredRow& row : plain.rows) {
      EXPECT_EQ(row.summary.t, target.t) << row.index;
      EXPECT_EQ(row.summary.r, target.r) << row.index;
    }
    // Every candidate is counted once: empty, invalid, duplicate, of
    // another motion, stored, or dropped by the screen.
    for (const JobRun* run : {&plain, &screened}) {
      const PipelineSummary& s = run->summary;
      EXPECT_EQ(s.items, source.size());
      EXPECT_LE(s.invalid + s.duplicates + s.other_motion + s.stored + s.screened, s.items);
    }
    // What the screen drops, the unscreened run analysed and did not store.
    EXPECT_LE(screened.summary.other_motion, plain.summary.other_motion);
    dropped += screened.summary.screened;
  }
  EXPECT_GT(dropped, 1000u);  // thousands, most of them for 1T1R and 1T2R
}

TEST(TargetScreen, UnscreenedTargetRunStoresOnlyTheTargetsRows) {
  // Without a target every analysed row is stored; with one, the rows of
  // the other motions are counted instead, and the target's rows are the
  // same as the untargeted run's rows of that motion.
  const JobLegs legs = BuildJobLegs(3, {}, 2);
  const MotionTarget target{2, 1};
  const TargetSource source(legs.table.summaries, 3, 3, target.t, target.r);
  const JobRun all = RunJob(source, legs.table, std::nullopt, nullptr, ScreenUse::kOff);
  const JobRun only = RunJob(source, legs.table, target, nullptr, ScreenUse::kOff);
  std::vector<StoredRow> of_target;
  for (const StoredRow& row : all.rows) {
    if (row.summary.t == target.t && row.summary.r == target.r) of_target.push_back(row);
  }
  EXPECT_FALSE(of_target.empty());
  EXPECT_EQ(only.rows, of_target);
  EXPECT_EQ(only.summary.other_motion, all.rows.size() - of_target.size());
}

TEST(TargetScreen, CompareModeFindsTheScreenAgreeingOnEveryDecidedRow) {
  const JobLegs legs = BuildJobLegs(3, {}, 2);
  const SymbolicScreen screen(legs.table, 3, 3, 2);
  const SymmetricSource source(legs.table.summaries, 3, 3);
  const JobRun compared = RunJob(source, legs.table, std::nullopt, &screen, ScreenUse::kCompare);
  const JobRun plain = RunJob(source, legs.table, std::nullopt, nullptr, ScreenUse::kOff);
  EXPECT_EQ(compared.rows, plain.rows);  // comparing changes nothing stored
  EXPECT_GT(compared.summary.screen_compared, compared.summary.stored / 2);
  EXPECT_EQ(compared.summary.screen_disagreements, 0u)
      << "first at candidate " << compared.summary.first_disagreement.value_or(0);
  EXPECT_EQ(plain.summary.screen_compared, 0u);
}

}  // namespace
}  // namespace pocsynth::enumerate
