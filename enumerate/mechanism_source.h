// The deterministic sequence of candidate mechanisms of a job, with random
// access by index (so that resume and shards need no replay).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/model/closed_leg.h"
#include "engine/model/topology.h"
#include "enumerate/leg_generator.h"
#include "enumerate/work_item.h"

namespace pocsynth::enumerate {

/// What the sources need to know of each leg of the table.
struct LegSummary {
  int joints = 0;
  int t = 0;  ///< the leg's own POC dimensions
  int r = 0;
  bool first_revolute = false;
  bool last_revolute = false;
};

/// The summary of one closed leg: joint count, end-joint types and its own
/// POC (as CheckLeg found it).
LegSummary SummaryOf(const engine::ClosedLeg& leg);

class MechanismSource {
 public:
  virtual ~MechanismSource() = default;
  virtual std::uint64_t size() const = 0;
  /// Item `index` < size(); the same item for the same job, always.
  virtual WorkItem At(std::uint64_t index) const = 0;
  /// Relative cost of analysing the item (sum of its joints): shards are
  /// balanced by this, not by item count.
  virtual std::uint64_t Cost(std::uint64_t index) const;
};

/// Exhaustive symmetric mechanisms: k copies of every leg, k in
/// [min_legs, max_legs], every base x platform preset pair.
class SymmetricSource : public MechanismSource {
 public:
  SymmetricSource(const std::vector<LegSummary>& legs, int min_legs, int max_legs);
  std::uint64_t size() const override;
  WorkItem At(std::uint64_t index) const override;
  std::uint64_t Cost(std::uint64_t index) const override;

 private:
  const std::vector<LegSummary>& legs_;
  int min_legs_;
  int max_legs_;
};

/// Target-driven synthesis (type synthesis by POC intersection): legs whose
/// own POC contains the target (t >= t*, r >= r*). Candidates are k copies of
/// one such leg (every preset pair, the intersection of equal legs), and
/// k - 1 copies of an unconstrained leg X (POC 3T3R: it constrains nothing,
/// the actuated legs of a Tricept) with one leg Y whose POC is exactly the
/// target (presets general), so that the intersection is the target without
/// trying every pair of legs.
class TargetSource : public MechanismSource {
 public:
  TargetSource(const std::vector<LegSummary>& legs, int min_legs, int max_legs, int target_t,
               int target_r);
  std::uint64_t size() const override;
  WorkItem At(std::uint64_t index) const override;

 private:
  std::vector<std::uint32_t> containing_;  // legs with POC >= target
  std::vector<std::uint32_t> exact_;       // legs with POC == target
  std::vector<std::uint32_t> unconstrained_;  // legs with POC 3T3R
  int min_legs_;
  int max_legs_;
  std::uint64_t symmetric_per_k_ = 0;
  std::uint64_t mixed_per_k_ = 0;
};

}  // namespace pocsynth::enumerate
