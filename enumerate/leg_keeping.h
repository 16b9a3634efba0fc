// The keeping rules of the leg generator: which relations of a closed leg
// survive its own motion, or hold only while the platform keeps its
// orientation (design.md section 3; the rules are stated in leg_keeping.cc).
// The public part is ClassifyKeeping; namespace keeping_rules holds the
// building blocks that the validity check (leg_check.cc) and the search
// (leg_generator.cc) apply to prefixes and rows.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/model/closure.h"

namespace pocsynth::enumerate {

/// Whether a relation survives the leg's motion.
enum class Keeping : std::uint8_t {
  kLegInvariant,  ///< under every motion of the leg's joints
  kOrientation,   ///< only while the last link keeps its orientation
  kLost,          ///< broken by some motion
};

struct KeepingResult {
  Keeping keeping = Keeping::kLegInvariant;
  /// The first relation that is lost (kLost), or the first one that needs
  /// the platform's orientation (kOrientation), in chain notation
  /// ("1||3", "plane of 1, 2, 4"); empty when leg-invariant.
  std::string relation;
};

/// The invariance rules of leg_keeping.cc applied to every relation of a
/// closed leg (joints 0..f-1 of `leg`, a one-leg closure). Pure
/// combinatorics on the closure.
KeepingResult ClassifyKeeping(const engine::Closure& leg);

namespace keeping_rules {

inline bool IsRevolute(const engine::Closure& c, int k) {
  return c.type(k) == engine::JointType::kRevolute;
}

// What a relation needs of a member axis.
enum class Carrier : std::uint8_t { kLine, kDirection };

struct Member {
  int joint = 0;
  Carrier carrier = Carrier::kDirection;
};

// Member joints as text: "1, 3, 4".
std::string JointList(const std::vector<Member>& members);

struct ClassInfo {
  std::vector<Member> members;
  std::vector<int> line_representatives;  // one R member per distinct line
  int directions = 0;                     // distinct direction classes
  bool has_prismatic = false;
};

// Members of every common-point (point = true) or coplanar class, by class id.
std::vector<ClassInfo> Classes(const engine::Closure& c, bool point);

// A coplanar class that every geometry satisfies (not a relation).
bool IsVacuousPlane(const ClassInfo& info);

// Rule D (leg_keeping.cc) over the joints `sequence`, in link order from
// member a's side: its revolutes are first all parallel to a, then all
// parallel to b (P joints turn nothing). `revolute(i)`, `parallel_to_a(i)`
// and `parallel_to_b(i)` describe joint i; the one walk that the pair rule,
// the prefix check and the search's row pruning share.
template <typename Revolute, typename ParallelToA, typename ParallelToB>
bool RuleDHolds(std::span<const int> sequence, Revolute revolute, ParallelToA parallel_to_a,
                ParallelToB parallel_to_b) {
  bool beside_a = true;
  for (const int i : sequence) {
    if (!revolute(i)) continue;
    if (beside_a && parallel_to_a(i)) continue;
    beside_a = false;
    if (!parallel_to_b(i)) return false;
  }
  return true;
}

// Rule D for the direction pair a < b (parallel or perpendicular) of `c`
// along the leg, over the joints a+1..b-1.
bool DirectionPairKeptAlong(const engine::Closure& c, int a, int b);

// Pairwise relations whose keepability a prefix already decides (see
// leg_keeping.cc); false when one is lost whatever joints follow.
bool PrefixPairsKeepable(const engine::Closure& c);

}  // namespace keeping_rules
}  // namespace pocsynth::enumerate
