// The engineers' choice of motors (motor_choice.h).
#include "engine/analysis/motor_choice.h"

#include <set>
#include <tuple>
#include <utility>

#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::engine {

const char* MotorRuleName(MotorRule rule) {
  switch (rule) {
    case MotorRule::kLinear: return "linear actuators";
    case MotorRule::kBase: return "motors on the base";
    case MotorRule::kOther: return "other joints";
  }
  return "?";
}

std::optional<MotorChoice> ChooseMotors(const Mechanism& mechanism,
                                        const ActuationAnalysis& actuation) {
  const ActuationSchemes schemes = actuation.Schemes(kMaxMotorCandidates);
  if (!schemes.decided || schemes.schemes.empty()) return std::nullopt;
  // Legs are equal when their closed chains print the same.
  std::vector<std::string> chains;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    chains.push_back(PrintChain(CloseLeg(mechanism.leg(l))));
  }
  std::optional<MotorChoice> best;
  std::tuple<int, int, double> best_key;
  for (const DrivenJoints& joints : schemes.schemes) {
    bool linear = true;
    bool base = true;
    std::set<std::pair<std::string, int>> kinds;  // (leg chain, position) driven
    for (const JointRef& ref : joints) {
      linear &= mechanism.closure().type(mechanism.Global(ref.leg, ref.joint)) ==
                JointType::kPrismatic;
      base &= ref.joint == 0;
      kinds.insert({chains[ref.leg], ref.joint});
    }
    const MotorRule rule = linear ? MotorRule::kLinear : base ? MotorRule::kBase : MotorRule::kOther;
    const double conditioning = actuation.Conditioning(joints);
    // Smaller is better; the listing order breaks ties (the first kept).
    const std::tuple<int, int, double> key{static_cast<int>(rule), static_cast<int>(kinds.size()),
                                           -conditioning};
    if (!best || key < best_key) {
      best = MotorChoice{joints, rule, conditioning};
      best_key = key;
    }
  }
  return best;
}

}  // namespace pocsynth::engine
