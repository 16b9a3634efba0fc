// The actuation part of `pocsynth analyze`: the valid schemes and the verdict
// on the joints given with --actuated, as text and as the contract's
// `actuation` JSON object.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/model/mechanism.h"
#include "engine/analysis/actuation.h"

namespace pocsynth::cli {

/// Schemes printed by the human report (JSON lists up to
/// kListedSchemesJson).
inline constexpr int kListedSchemesText = 5;
inline constexpr int kListedSchemesJson = 50;

std::string ActuationText(const engine::Mechanism& mechanism, const engine::ActuationSchemes& schemes,
                          const std::optional<engine::ActuationVerdict>& given);

nlohmann::json ActuationJson(const engine::Mechanism& mechanism,
                             const engine::ActuationSchemes& schemes,
                             const std::optional<engine::ActuationVerdict>& given);

}  // namespace pocsynth::cli
