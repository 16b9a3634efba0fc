// The oneTBB pipeline of an enumeration: serial in-order generation of item
// ranges -> parallel analysis -> serial in-order writing.
#pragma once

#include <atomic>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "enumerate/item_analysis.h"
#include "enumerate/mechanism_source.h"
#include "enumerate/symbolic_screen.h"
#include "enumerate/work_item.h"

namespace pocsynth::enumerate {

/// Every group of a source (the preset pairs of one leg and leg count) is
/// aligned to this many items, and batches are multiples of it, so that a
/// resume point or a shard boundary never splits a group.
inline constexpr std::uint64_t kGroupAlignment = kPresetPairs;

/// Receives analysed batches in item order, on one thread at a time.
class BatchSink {
 public:
  virtual ~BatchSink() = default;
  /// `items` are the stored mechanisms of the range [begin, end) of the
  /// source (invalid, empty and duplicate items already removed). The sink
  /// must make the batch and the resume point `end` durable together (it
  /// may wait and commit several batches at once, resume point included).
  virtual void WriteBatch(const std::vector<AnalysedItem>& items, std::uint64_t begin,
                          std::uint64_t end) = 0;
};

/// A type-synthesis target (`--target`): the platform motion, t
/// translations and r rotations, of the rows a run stores.
struct MotionTarget {
  int t = 0;
  int r = 0;
};

/// What the symbolic POC screen (symbolic_screen.h) does in a run.
enum class ScreenUse : std::uint8_t {
  kOff,  ///< not consulted
  /// With a target: a candidate whose first-order POC the screen decides
  /// with fewer translations or rotations than the target is counted and
  /// dropped before any realisation. Sound because the finite motion is a
  /// sub-motion of the first-order one (finite t, r <= first-order t, r), so
  /// the row would not be stored; a first-order motion larger than the
  /// target can still move as the target (a declared relation the closure
  /// alone breaks), so it is analysed. Without a target it changes nothing.
  kDrop,
  /// Every candidate is analysed; each stored row the screen decides is
  /// compared with the twist-space route's first-order figures.
  kCompare,
};

struct PipelineOptions {
  int threads = 1;
  std::uint64_t begin = 0;  ///< first item (a multiple of kGroupAlignment)
  std::uint64_t end = 0;    ///< one past the last item
  /// Items per token: small enough that a slow batch does not hold the
  /// in-order writer back for long, large enough to amortise the hand-off.
  std::uint64_t batch_items = 4 * kGroupAlignment;
  AnalysisOptions analysis;
  /// When set, only the rows whose platform motion (the finite one, the
  /// catalogue's label) is the target are stored; the others are counted
  /// (PipelineSummary::other_motion).
  std::optional<MotionTarget> target;
  /// The job's screen (not owned; it must outlive the run) and its use;
  /// nullptr: none.
  const SymbolicScreen* screen = nullptr;
  ScreenUse screen_use = ScreenUse::kOff;
  /// When set and raised (e.g. by Ctrl-C), no new batch starts; the ones in
  /// flight are finished and written, so the resume point stays exact.
  const std::atomic<bool>* stop = nullptr;
  /// Called from the writer stage after each batch with the items done.
  std::function<void(std::uint64_t done)> progress;
};

struct PipelineSummary {
  std::uint64_t items = 0;
  std::uint64_t stored = 0;
  std::uint64_t invalid = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t verified = 0;
  /// Stored rows by finite-mobility class (engine::MobilityClass order:
  /// regular, shaky, singular), and the stored rows that move (finite DOF
  /// above 0).
  std::array<std::uint64_t, 3> by_class{};
  std::uint64_t mobile = 0;
  /// Stored rows whose realisation met a relation the closure does not state
  /// in every sample, even with the forced relations added (PocStatus::
  /// kUndecidedGeometry); rows whose declared relations no motion keeps
  /// (HiddenReason::kRelationsNotKept); rows the default query lists.
  std::uint64_t undecided_geometry = 0;
  std::uint64_t relations_not_kept = 0;
  std::uint64_t listed = 0;
  /// Stored rows whose actuation was decided with a valid scheme, of them
  /// those whose best scheme has its motors on the base, and the rows whose
  /// actuation could not be decided (engine/analysis/actuation.h).
  std::uint64_t actuated = 0;
  std::uint64_t base_actuated = 0;
  std::uint64_t actuation_undecided = 0;
  /// With a target: analysed mechanisms of another motion (not stored;
  /// duplicates not counted), and candidates the screen dropped before any
  /// realisation (ScreenUse::kDrop; duplicates counted, as nothing was
  /// analysed to tell them).
  std::uint64_t other_motion = 0;
  std::uint64_t screened = 0;
  /// ScreenUse::kCompare: analysed rows (duplicates left out; with a
  /// target, those of another motion included) that the screen decided,
  /// those whose figures differ from the twist-space route's (dof, t, r at
  /// first order, each loop's xi, overconstraints), and the first of them.
  std::uint64_t screen_compared = 0;
  std::uint64_t screen_disagreements = 0;
  std::optional<std::uint64_t> first_disagreement;
};

PipelineSummary RunPipeline(const MechanismSource& source, const LegTable& table,
                            BatchSink& sink, const PipelineOptions& options);

}  // namespace pocsynth::enumerate
