// The enumeration pipeline: same output with 1 and 2 threads, resume from a
// batch boundary equals an uninterrupted run, dedup of equal closures.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/poc/mobility.h"
#include "enumerate/job_legs.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/pipeline.h"

namespace pocsynth::enumerate {
namespace {

LegTable TableOf(const std::vector<std::string>& chains) {
  std::vector<GeneratedLeg> legs;
  for (const auto& chain : chains) legs.push_back(LegOfChain(chain, "leg"));
  return LegTableOf(legs);
}

struct Row {
  std::uint64_t index;
  int dof, t, r;
  bool operator==(const Row&) const = default;
};

class RecordingSink : public BatchSink {
 public:
  void WriteBatch(const std::vector<AnalysedItem>& items, std::uint64_t begin,
                  std::uint64_t end) override {
    EXPECT_EQ(begin, resume_point);
    for (const auto& item : items) rows.push_back({item.item.index, item.summary.dof, item.summary.t, item.summary.r});
    resume_point = end;
  }
  std::vector<Row> rows;
  std::uint64_t resume_point = 0;
};

const std::vector<std::string> kChains = {"R||R||R||P", "R*R*R", "R||R||R", "R_|_P-R*R*R",
                                          "U-P-S", "R_|_R_|_P", "P||R||R||R"};

TEST(Pipeline, SameRowsWithOneAndTwoThreads) {
  const LegTable table = TableOf(kChains);
  const SymmetricSource source(table.summaries, 2, 3);
  PipelineOptions options;
  options.end = source.size();
  options.batch_items = 2 * kGroupAlignment;
  options.analysis.numeric_check = engine::RunWhen::kNever;
  RecordingSink one, two;
  options.threads = 1;
  const PipelineSummary s1 = RunPipeline(source, table, one, options);
  options.threads = 2;
  const PipelineSummary s2 = RunPipeline(source, table, two, options);
  EXPECT_EQ(one.rows, two.rows);
  EXPECT_EQ(s1.stored, s2.stored);
  EXPECT_EQ(s1.items, source.size());
  EXPECT_GT(s1.duplicates, 0u);  // e.g. R*R*R: base/platform presets that close alike
  EXPECT_GT(s1.invalid, 0u);     // e.g. concurrent with a prismatic end joint
  EXPECT_EQ(s1.stored + s1.duplicates + s1.invalid, s1.items);
}

TEST(Pipeline, ResumeFromABatchBoundaryEqualsAnUninterruptedRun) {
  const LegTable table = TableOf(kChains);
  const SymmetricSource source(table.summaries, 3, 3);
  PipelineOptions options;
  options.threads = 2;
  options.end = source.size();
  options.batch_items = kGroupAlignment;
  options.analysis.numeric_check = engine::RunWhen::kNever;
  RecordingSink whole;
  RunPipeline(source, table, whole, options);
  RecordingSink resumed;
  options.end = 3 * kGroupAlignment;  // "interrupted" after three batches
  RunPipeline(source, table, resumed, options);
  options.begin = resumed.resume_point;
  options.end = source.size();
  RunPipeline(source, table, resumed, options);
  EXPECT_EQ(resumed.rows, whole.rows);
}

TEST(Pipeline, FindsTheThreeRrcAsThreeT) {
  const LegTable table = TableOf(kChains);
  const SymmetricSource source(table.summaries, 3, 3);
  PipelineOptions options;
  options.end = source.size();
  options.analysis.numeric_check = engine::RunWhen::kNever;
  RecordingSink sink;
  RunPipeline(source, table, sink, options);
  bool found = false;
  for (const auto& row : sink.rows) {
    const WorkItem item = source.At(row.index);
    if (item.legs[0] == 0 && item.base == engine::ArrangementPreset::kCoplanar &&
        item.platform == engine::ArrangementPreset::kCoplanar) {
      EXPECT_EQ(row.dof, 3);
      EXPECT_EQ(row.t, 3);
      EXPECT_EQ(row.r, 0);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(TargetSource, FindsTheTriceptStructure) {
  const LegTable table = TableOf(kChains);
  const TargetSource source(table.summaries, 4, 4, 1, 2);
  PipelineOptions options;
  options.end = source.size();
  options.analysis.numeric_check = engine::RunWhen::kIfMobile;
  RecordingSink sink;
  RunPipeline(source, table, sink, options);
  bool tricept = false;
  for (const auto& row : sink.rows) {
    const WorkItem item = source.At(row.index);
    if (item.legs[0] == 4 && item.legs[1] == 4 && item.legs[2] == 4 && item.legs[3] == 5) {
      EXPECT_EQ(row.dof, 3);
      EXPECT_EQ(row.t, 1);
      EXPECT_EQ(row.r, 2);
      tricept = true;
    }
  }
  EXPECT_TRUE(tricept);
}

}  // namespace
}  // namespace pocsynth::enumerate
