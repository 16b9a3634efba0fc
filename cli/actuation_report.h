// The actuation part of `pocsynth analyze`: the valid schemes and the verdict
// on the joints given with --actuated, as text and as the contract's
// `actuation` JSON object.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/analysis/actuation.h"
#include "engine/analysis/motor_choice.h"

namespace pocsynth::cli {

/// Schemes printed by the human report (JSON lists up to
/// kListedSchemesJson).
inline constexpr int kListedSchemesText = 5;
inline constexpr int kListedSchemesJson = 50;

/// What the engine says of the motors beyond the listing: the engineers'
/// choice (engine/analysis/motor_choice.h) and the conditioning of each
/// listed scheme (ActuationAnalysis::Conditioning), in the listing's order.
struct MotorFigures {
  std::optional<engine::MotorChoice> choice;
  std::vector<double> conditioning;
};

std::string ActuationText(const engine::Mechanism& mechanism, const engine::ActuationSchemes& schemes,
                          const std::optional<engine::ActuationVerdict>& given,
                          const MotorFigures& motors);

nlohmann::json ActuationJson(const engine::Mechanism& mechanism,
                             const engine::ActuationSchemes& schemes,
                             const std::optional<engine::ActuationVerdict>& given,
                             const MotorFigures& motors);

}  // namespace pocsynth::cli
