// The motors an engineer would choose among the valid actuation schemes
// (issue 26): a stated rule, not the contract's listing order (which stays
// the order of `schemes`: the same position in each leg, base-adjacent,
// prismatic first).
//
// The rule, in order: (1) linear actuators: every motor a prismatic joint
// (3-RPS, Tsai's 3-UPU, the Tricept, the Exechon, the Gough-Stewart
// platform are built so), else motors on the base: every motor a first joint
// (planar and spherical 3-RRR, 3-PRS), else any; (2) the same joint of equal
// legs (the three UPS legs of the Tricept, not two of them and its UP leg);
// (3) the better conditioning at the reference configuration; (4) the
// listing order.
#pragma once

#include <optional>
#include <string>

#include "engine/analysis/actuation.h"
#include "engine/model/mechanism.h"

namespace pocsynth::engine {

enum class MotorRule : std::uint8_t { kLinear, kBase, kOther };
/// "linear actuators", "motors on the base", "other joints".
const char* MotorRuleName(MotorRule rule);

struct MotorChoice {
  DrivenJoints joints;
  MotorRule rule = MotorRule::kOther;
  double conditioning = 0.0;  ///< ActuationAnalysis::Conditioning
};

/// Valid schemes examined at most (every one where there are fewer: 6^6 =
/// 46 656 for six legs of six joints).
inline constexpr int kMaxMotorCandidates = 50000;

/// The engineers' choice among the valid schemes; nullopt where there is
/// none (undecided, rigid, no valid scheme).
std::optional<MotorChoice> ChooseMotors(const Mechanism& mechanism,
                                        const ActuationAnalysis& actuation);

}  // namespace pocsynth::engine
