// Mobility of a parallel mechanism by the POC equations: the 9 steps of the
// seed paper's procedure (Fig. 3), eqs. (4)-(6).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/numeric/finite_mobility.h"
#include "engine/poc/direction_names.h"
#include "engine/poc/leg_poc.h"
#include "engine/numeric/subspace.h"
#include "engine/realisation/geometric_realisation.h"
#include "engine/result_status.h"

namespace pocsynth::engine {

/// "decided", "degenerate-leg", "undecided-geometry" (PocStatus:
/// engine/result_status.h).
const char* PocStatusName(PocStatus status);

/// Number of independent displacement equations of one loop, eq. (6).
struct LoopResult {
  int xi_t = 0;
  int xi_r = 0;
  int xi() const { return xi_t + xi_r; }
};

struct PocResult {
  /// The finite result (design.md section 7): eq. (5) and the platform POC
  /// where the reference configuration is regular, otherwise the local
  /// dimension and motion of `mobility`. Never below 0.
  int dof = 0;
  int t = 0;
  int r = 0;
  std::string label;
  OutputDirections translations;
  OutputDirections rotations;
  std::vector<LegPoc> legs;
  std::vector<LoopResult> loops;
  int overconstraints = 0;  ///< sum over loops of 6 - xi_Lj
  PocStatus status = PocStatus::kDecided;
  /// Finite mobility on the rules' realisation; its instantaneous_* figures
  /// are eq. (5) and the intersection of the legs' POC sets (first order),
  /// as are `loops` and `overconstraints`. The directions above are named
  /// only where the two agree (FiniteIsFirstOrder).
  FiniteMobility mobility;
};

/// Whether the finite motion is the first-order one (regular, with the
/// first order's figures): only then do the POC rules' directions name it. A
/// result that follows the declared relations where the closure moves
/// otherwise has other directions.
inline bool FiniteIsFirstOrder(const FiniteMobility& m) {
  return m.mobility_class == MobilityClass::kRegular && !m.follows_relations &&
         m.dof == m.instantaneous_dof &&
         m.t == m.instantaneous_t && m.r == m.instantaneous_r;
}

/// Seed of the generic direction realisation used by the rules.
inline constexpr std::uint64_t kDefaultPocSeed = 0x5eed;

/// Runs the procedure. The result does not depend on `seed` (a test checks).
/// Without `name_directions` the translations and rotations are left
/// unnamed (an enumeration stores only t and r).
/// Without `finite_mobility` the result stays first order (its `mobility`
/// says regular with the first-order figures): for the benchmark that
/// measures what the finite analysis costs, never for a result.
PocResult AnalyzePoc(const Mechanism& mechanism, std::uint64_t seed = kDefaultPocSeed,
                     bool name_directions = true, bool finite_mobility = true);
/// The same on a given realisation: `RealiseGeometry(mechanism, seed)` for
/// the result above; for callers that use the realisation again (the
/// actuation analysis).
PocResult AnalyzePoc(const Mechanism& mechanism, const Realisation& geometry,
                     bool name_directions = true, bool finite_mobility = true);

}  // namespace pocsynth::engine
