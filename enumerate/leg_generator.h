// The leg generator: every serial leg of 1..6 R/P joints whose relation
// matrix is closed, consistent, non-degenerate and keepable (design.md
// section 3), each exactly once, in a deterministic order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/closure.h"
#include "engine/leg_closure.h"
#include "engine/topology.h"

namespace pocsynth::enumerate {

/// Largest joint count the engine accepts for one leg.
using engine::kMaxLegJoints;

/// One generated leg.
struct GeneratedLeg {
  /// The closed ordered topology matrix (diagonal 8/9, display codes): the
  /// leg's identity. Two inputs with the same closed matrix are this leg.
  engine::TopologyMatrix matrix;
  /// The leg read back from `matrix` (engine::LegFromMatrix; clause
  /// positions shortened to "leg").
  engine::LegSpec spec;
  /// Canonical chain: engine::PrintChain of the closure, or, for the few legs
  /// where PrintChain throws, the same form built without closing
  /// contradictory subsets. Parses back to `matrix`.
  std::string chain;
  int joint_count = 0;
  /// True when every relation survives any motion of the leg's own joints.
  /// False when some direction relation holds only while the platform keeps
  /// its orientation (Tsai's UPU leg); the mechanism's numeric finite-motion
  /// check then decides whether the mechanism keeps it.
  bool leg_invariant = true;
};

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

/// The invariance rules of leg_generator.cc applied to every relation of a
/// closed leg (joints 0..f-1 of `leg`, a one-leg closure). Pure
/// combinatorics on the closure; does not check the lock condition of
/// orientation-kept relations (CheckLeg does, on realised directions).
KeepingResult ClassifyKeeping(const engine::Closure& leg);

/// Why a matrix is, or is not, a generated leg: the first check that fails
/// (roughly in this order; the costly geometric checks come last).
enum class LegStatus : std::uint8_t {
  kValid,
  kMalformed,     ///< not 1..6 joints, a code out of range, not symmetric
  kInconsistent,  ///< the closure contradicts itself or admits no geometry
  kNotClosed,     ///< its closure shows a different matrix
  kNotKeepable,   ///< a non-neighbour relation is lost when the leg moves
  kAmbiguous,     ///< no generic realisation: the closure misses a relation
                  ///< that all its geometries share
  kDegenerate,    ///< leg rank below the joint count
  kLocked,        ///< a relation is kept only while the platform keeps its
                  ///< orientation, and in that motion some joint cannot move
  kNotCanonical,  ///< the same geometry has another matrix, which is the one
                  ///< emitted: a class the other relations imply (a vacuous
                  ///< coplanar class is one), or a lone intersection written
                  ///< # where the * form is also closed
};
const char* LegStatusName(LegStatus status);

struct LegCheck {
  LegStatus status = LegStatus::kValid;
  bool leg_invariant = true;  ///< meaningful when status is kValid
  std::string detail;         ///< one line: what failed
};

/// The validity predicate shared by the generator and its tests: `matrix`
/// is closed, consistent, every non-neighbour relation keepable, generic,
/// non-degenerate (rank from AnalyzePoc's leg POC space) and canonical.
/// Never throws; bad input is kMalformed.
LegCheck CheckLeg(const engine::TopologyMatrix& matrix);

/// A common-point or coplanar class of the closed `matrix` that its other
/// relations imply although the closure does not derive it (kNotCanonical:
/// the matrix without it is the same leg), as text; empty when none. The
/// invariance rules judge each relation on its own, so such a class can be
/// kept by implication without passing its own rule.
std::string ImpliedClass(const engine::TopologyMatrix& matrix);

/// CheckLeg(matrix).status == kValid; `leg_invariant` (if given) receives
/// whether the leg keeps its relations under its own motion.
bool IsValidLeg(const engine::TopologyMatrix& matrix, bool* leg_invariant = nullptr);

/// Every valid leg with 1..max_joints joints (max_joints in 1..6, else
/// throws pocsynth::Error), each once, ordered by joint count, then by the
/// closed matrix compared row by row (std::vector order). Serial and
/// deterministic. Cost on the 2-core reference machine: up to 5 joints
/// ~10 s (18,361 legs), up to 6 joints ~6 min CPU (209,950 legs, ~270 MB).
std::vector<GeneratedLeg> GenerateLegs(int max_joints);

/// Counters of one generation run (for benchmarks and reports).
struct GenerationStats {
  std::vector<long> legs_by_joints;        ///< index f: legs with f joints
  std::vector<long> candidates_by_joints;  ///< matrices closed and checked
  /// Candidates by the status they were given (index: LegStatus).
  std::vector<long> candidates_by_status;
  /// Matrices extended by one more joint (valid or not: the first joints of
  /// a valid leg need not be a valid leg themselves), by joint count and by
  /// status.
  std::vector<long> prefixes_by_joints;
  std::vector<long> prefixes_by_status;
  double seconds = 0.0;
};

std::vector<GeneratedLeg> GenerateLegs(int max_joints, GenerationStats* stats);

/// The strict order of GenerateLegs: joint count, then matrix.
bool LegOrder(const engine::TopologyMatrix& a, const engine::TopologyMatrix& b);

}  // namespace pocsynth::enumerate
