// The enumeration sink: the rows it writes are the pipeline's items (legs by
// catalogue id, presets, the whole summary), and each commit carries the
// resume point of the last batch written.
#include "catalog/enumeration_sink.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "catalog/catalogue_reader.h"
#include "engine/analysis/mechanism_analysis.h"
#include "enumerate/mechanism_source.h"
#include "tests/catalog/catalogue_fixtures.h"

namespace pocsynth::catalog {
namespace {

WriterOptions Options() {
  WriterOptions options;
  options.parameters = R"({"legs":"2","max_joints":2})";
  options.program_version = "0.1.0-test";
  return options;
}

/// Forwards to the catalogue sink and keeps what it was given.
class RecordingSink : public enumerate::BatchSink {
 public:
  explicit RecordingSink(CatalogueSink& sink) : sink_(sink) {}
  void WriteBatch(const std::vector<enumerate::AnalysedItem>& items, std::uint64_t begin,
                  std::uint64_t end) override {
    items_.insert(items_.end(), items.begin(), items.end());
    sink_.WriteBatch(items, begin, end);
  }
  const std::vector<enumerate::AnalysedItem>& items() const { return items_; }

 private:
  CatalogueSink& sink_;
  std::vector<enumerate::AnalysedItem> items_;
};

TEST(EnumerationSink, StoresEachItemAsItsRowAndCommitsTheResumePoint) {
  testing::TempDir dir;
  const std::string path = dir.File("sink.db");
  // 2-leg mechanisms of legs of up to 2 joints: a few thousand candidates,
  // every kind of outcome (immobile, mobile, duplicates, invalid ones).
  const enumerate::JobLegs legs = enumerate::BuildJobLegs(2, {}, 1);
  const enumerate::SymmetricSource source(legs.table.summaries, 2, 2);
  std::vector<enumerate::AnalysedItem> items;
  {
    CatalogueWriter writer(path, Options());
    const std::vector<std::int64_t> leg_ids = AddJobLegs(writer, legs);
    ASSERT_EQ(leg_ids.size(), legs.generated.size());
    writer.CommitBatch(0);
    CatalogueSink sink(writer, leg_ids, 0);
    RecordingSink recording(sink);
    enumerate::PipelineOptions options;
    options.end = source.size();
    options.analysis.numeric_check = engine::RunWhen::kAlways;
    const enumerate::PipelineSummary summary =
        enumerate::RunPipeline(source, legs.table, recording, options);
    sink.Flush();
    items = recording.items();
    ASSERT_EQ(items.size(), summary.stored);
    ASSERT_GT(summary.mobile, 0u);
    ASSERT_LT(summary.mobile, summary.stored);
  }

  CatalogueReader reader(path);
  EXPECT_EQ(reader.LatestRun()->resume_point, static_cast<std::int64_t>(source.size()));
  Filter all;
  all.order = Order::kId;
  const std::vector<CatalogueEntry> entries = reader.Query(all);
  ASSERT_EQ(entries.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    SCOPED_TRACE("item " + std::to_string(items[i].item.index));
    const MechanismRow& row = entries[i].mechanism;
    ASSERT_EQ(row.legs.size(), items[i].item.leg_count);
    for (int l = 0; l < items[i].item.leg_count; ++l) {
      EXPECT_EQ(entries[i].legs[l].matrix,
                nlohmann::json(legs.generated[items[i].item.legs[l]].matrix).dump());
    }
    EXPECT_EQ(row.base, items[i].item.base);
    EXPECT_EQ(row.platform, items[i].item.platform);
    // FirstDifference compares the optional parts where both have them: that
    // the row has them where the item has is a check of its own.
    EXPECT_EQ(row.numeric.has_value(), items[i].summary.numeric.has_value());
    EXPECT_EQ(row.actuation.has_value(), items[i].summary.actuation.has_value());
    EXPECT_EQ(row.degeneracy.has_value(), items[i].summary.degeneracy.has_value());
    const auto difference = engine::FirstDifference(items[i].summary, row.summary());
    EXPECT_FALSE(difference.has_value()) << engine::SummaryPartName(*difference);
  }
}

}  // namespace
}  // namespace pocsynth::catalog
