// oneTBB parallel_pipeline with in-order serial ends: the catalogue is the
// same whatever the thread count.
#include "enumerate/pipeline.h"

#include "engine/analysis/actuation.h"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_set>

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_pipeline.h>

#include "engine/check.h"

namespace pocsynth::enumerate {

namespace {

struct Batch {
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
  std::vector<AnalysedItem> items;
};

bool IsTarget(int t, int r, const MotionTarget& target) {
  return t == target.t && r == target.r;
}

// A finite motion of the target needs at least its translations and
// rotations at first order (ScreenUse::kDrop).
bool CanBeTarget(const engine::SymbolicPoc& symbolic, const MotionTarget& target) {
  return symbolic.t >= target.t && symbolic.r >= target.r;
}

// Whether the screen's first-order figures differ from the twist-space
// route's in the row (enumerate_symbolic_agreement_test compares the same
// figures against AnalyzePoc directly).
bool Disagrees(const engine::SymbolicPoc& symbolic, const engine::MechanismSummary& row) {
  if (symbolic.dof != row.mobility.instantaneous_dof || symbolic.t != row.mobility.instantaneous_t ||
      symbolic.r != row.mobility.instantaneous_r ||
      symbolic.overconstraints != row.overconstraints()) {
    return true;
  }
  for (std::size_t j = 0; j < row.loop_xi.size(); ++j) {
    if (j >= symbolic.loop_xi_t.size() ||
        symbolic.loop_xi_t[j] + symbolic.loop_xi_r[j] != row.loop_xi[j]) {
      return true;
    }
  }
  return false;
}

// The parallel stage's work on one item: the screen's verdict where it
// drops the item, else the full analysis.
AnalysedItem Process(const WorkItem& item, const LegTable& table, const PipelineOptions& options) {
  const engine::SymbolicPoc* symbolic = nullptr;
  if (options.screen != nullptr && options.screen_use != ScreenUse::kOff) {
    symbolic = options.screen->Find(item);
    if (symbolic != nullptr && !symbolic->decided()) symbolic = nullptr;
  }
  if (symbolic != nullptr && options.screen_use == ScreenUse::kDrop && options.target &&
      !CanBeTarget(*symbolic, *options.target)) {
    AnalysedItem dropped;
    dropped.item = item;
    dropped.outcome = Outcome::kScreened;
    return dropped;
  }
  AnalysedItem out = AnalyseItem(item, table, options.analysis);
  if (options.screen_use == ScreenUse::kCompare) out.symbolic = symbolic;
  return out;
}

// Drops the invalid, empty, screened and duplicate items of a batch, in
// order, and with a target the rows of another motion. Groups never
// straddle a batch boundary (kGroupAlignment), so the seen-set is per group
// and memory stays flat.
class Deduplicator {
 public:
  explicit Deduplicator(std::optional<MotionTarget> target) : target_(target) {}

  std::vector<AnalysedItem> Filter(std::vector<AnalysedItem>&& items, PipelineSummary& summary) {
    std::vector<AnalysedItem> kept;
    kept.reserve(items.size());
    for (auto& item : items) {
      ++summary.items;
      if (item.outcome == Outcome::kEmpty) continue;
      if (item.outcome == Outcome::kScreened) {
        ++summary.screened;
        continue;
      }
      if (item.outcome == Outcome::kInvalid) {
        ++summary.invalid;
        continue;
      }
      if (item.item.group != group_) {
        group_ = item.item.group;
        seen_.clear();
      }
      if (!seen_.insert(item.closure_signature).second) {
        ++summary.duplicates;
        continue;
      }
      const engine::MechanismSummary& m = item.summary;
      if (item.symbolic != nullptr) {
        ++summary.screen_compared;
        if (Disagrees(*item.symbolic, m)) {
          ++summary.screen_disagreements;
          if (!summary.first_disagreement) summary.first_disagreement = item.item.index;
        }
      }
      // A duplicate of a row of another motion is that motion too: the
      // signature above is kept, so that it is not counted twice.
      if (target_ && !IsTarget(m.t, m.r, *target_)) {
        ++summary.other_motion;
        continue;
      }
      ++summary.stored;
      ++summary.by_class[static_cast<int>(m.mobility.mobility_class)];
      summary.mobile += m.dof > 0;
      summary.undecided_geometry += m.status == engine::PocStatus::kUndecidedGeometry;
      const engine::HiddenReason listing = m.Listing();
      summary.relations_not_kept += listing == engine::HiddenReason::kRelationsNotKept;
      summary.listed += listing == engine::HiddenReason::kListed;
      summary.verified += m.numeric.has_value();
      if (m.actuation) {
        summary.actuation_undecided += !m.actuation->decided;
        summary.actuated += m.actuation->schemes > 0;
        summary.base_actuated +=
            m.actuation->schemes > 0 && engine::IsBaseMounted(m.actuation->best);
      }
      kept.push_back(std::move(item));
    }
    return kept;
  }

 private:
  std::optional<MotionTarget> target_;
  std::uint64_t group_ = ~std::uint64_t{0};
  std::unordered_set<std::uint64_t> seen_;
};

}  // namespace

PipelineSummary RunPipeline(const MechanismSource& source, const LegTable& table,
                            BatchSink& sink, const PipelineOptions& options) {
  POCSYNTH_CHECK(options.begin % kGroupAlignment == 0);
  POCSYNTH_CHECK(options.batch_items % kGroupAlignment == 0 && options.batch_items > 0);
  const std::uint64_t end = std::min(options.end, source.size());
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(std::max(1, options.threads)));
  PipelineSummary summary;
  Deduplicator deduplicator(options.target);
  std::uint64_t next = options.begin;
  const std::size_t tokens = static_cast<std::size_t>(std::max(1, options.threads)) * 16;
  // The batches in flight are owned here, not by the pipeline: when a stage
  // throws (a full disk in the writer), oneTBB cancels the pipeline without
  // destroying the objects it was passing between stages (LeakSanitizer
  // showed them lost), so ownership stays where an exception unwinds.
  std::mutex in_flight_mutex;
  std::map<std::uint64_t, std::unique_ptr<Batch>> in_flight;  // by first item
  tbb::parallel_pipeline(
      tokens,
      tbb::make_filter<void, Batch*>(
          tbb::filter_mode::serial_in_order,
          [&](tbb::flow_control& control) -> Batch* {
            if (next >= end || (options.stop != nullptr && options.stop->load())) {
              control.stop();
              return nullptr;
            }
            auto batch = std::make_unique<Batch>();
            batch->begin = next;
            batch->end = std::min(end, next + options.batch_items);
            next = batch->end;
            Batch* raw = batch.get();
            const std::lock_guard lock(in_flight_mutex);
            in_flight.emplace(raw->begin, std::move(batch));
            return raw;
          }) &
          tbb::make_filter<Batch*, Batch*>(
              tbb::filter_mode::parallel,
              [&](Batch* batch) {
                batch->items.reserve(batch->end - batch->begin);
                for (std::uint64_t i = batch->begin; i < batch->end; ++i) {
                  batch->items.push_back(Process(source.At(i), table, options));
                }
                return batch;
              }) &
          tbb::make_filter<Batch*, void>(
              tbb::filter_mode::serial_in_order, [&](Batch* batch) {
                const auto kept = deduplicator.Filter(std::move(batch->items), summary);
                sink.WriteBatch(kept, batch->begin, batch->end);
                if (options.progress) options.progress(batch->end - options.begin);
                const std::lock_guard lock(in_flight_mutex);
                in_flight.erase(batch->begin);
              }));
  return summary;
}

}  // namespace pocsynth::enumerate
