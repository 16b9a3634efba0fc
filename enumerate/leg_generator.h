// The leg generator: every serial leg of 1..6 R/P joints whose relation
// matrix is closed, consistent, non-degenerate and keepable (design.md
// section 3), each exactly once, in a deterministic order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/closure.h"
#include "engine/model/leg_closure.h"
#include "engine/model/topology.h"
#include "enumerate/leg_check.h"
#include "enumerate/leg_keeping.h"

namespace pocsynth::enumerate {

/// Largest joint count the engine accepts for one leg.
using engine::kMaxLegJoints;

/// One generated leg.
struct GeneratedLeg {
  /// The closed ordered topology matrix (diagonal 8/9, display codes): the
  /// leg's identity. Two inputs with the same closed matrix are this leg.
  engine::TopologyMatrix matrix;
  /// What messages about the leg call it: "leg" for a generated leg,
  /// "--with-leg N" for a designer's.
  std::string label = "leg";
  /// Canonical chain: engine::PrintChain of the closure. Parses back to
  /// `matrix` (tested on every generated leg).
  std::string chain;
  int joint_count = 0;
  /// True when every relation survives any motion of the leg's own joints.
  /// False when some direction relation holds only while the platform keeps
  /// its orientation (Tsai's UPU leg); the mechanism's numeric finite-motion
  /// check then decides whether the mechanism keeps it.
  bool leg_invariant = true;
  /// The leg's own POC (CheckLeg's t and r: AnalyzePoc of the leg alone).
  int t = 0;
  int r = 0;
};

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
