// Formatting of the actuation analysis; no analysis happens here.
#include "cli/actuation_report.h"

#include <fmt/format.h>


#include "cli/analysis_report.h"

namespace pocsynth::cli {

namespace {

std::string SchemeLine(const engine::DrivenJoints& joints, int legs, double conditioning) {
  const bool base = engine::IsBaseMounted(engine::PackScheme(joints));
  return fmt::format("  {}  ({}{}; conditioning {:.2g})\n", engine::DrivenJointsText(joints),
                     engine::CompactScheme(joints, legs), base ? ", motors on the base" : "",
                     conditioning);
}

// The engineers' choice, first in the text's list: the rule that chose it.
std::string ChoiceLine(const engine::MotorChoice& choice, int legs) {
  return fmt::format("  {}  ({}; the engineers' choice: {}; conditioning {:.2g})\n",
                     engine::DrivenJointsText(choice.joints),
                     engine::CompactScheme(choice.joints, legs),
                     engine::MotorRuleName(choice.rule), choice.conditioning);
}

std::string VerdictText(const engine::ActuationVerdict& verdict,
                        const engine::ActuationSchemes& schemes) {
  const std::string joints = engine::DrivenJointsText(verdict.joints);
  const int given = static_cast<int>(verdict.joints.size());
  if (!verdict.clear) {
    return fmt::format("Driven {}: not decided ({})\n", joints,
                       schemes.decided ? "a rank decision was unclear at this realisation"
                                       : schemes.reason);
  }
  const int platform_dof = schemes.dof;
  if (verdict.valid) {
    return fmt::format("Driven {}: valid{}: with them locked the platform cannot move\n", joints,
                       verdict.redundant ? fmt::format(", redundant ({} motors for {} DOF)", given,
                                                       platform_dof)
                                         : "");
  }
  return fmt::format(
      "Driven {}: invalid: {} platform DOF uncontrolled with them locked ({}: {})\n", joints,
      verdict.uncontrolled, engine::MotionLabel(verdict.uncontrolled_t, verdict.uncontrolled_r),
      MotionDirectionsText(verdict.uncontrolled_t, verdict.uncontrolled_r, verdict.translations,
                           verdict.rotations));
}

nlohmann::json VerdictJson(const engine::ActuationVerdict& verdict) {
  nlohmann::json joints = nlohmann::json::array();
  for (const engine::JointRef& ref : verdict.joints) joints.push_back(ref.ToString());
  nlohmann::json out = {{"joints", joints},
                        {"decided", verdict.clear},
                        {"valid", verdict.valid},
                        {"redundant", verdict.redundant},
                        {"uncontrolled", verdict.uncontrolled}};
  if (verdict.uncontrolled > 0) {
    out["uncontrolled_motion"] = {
        {"label", engine::MotionLabel(verdict.uncontrolled_t, verdict.uncontrolled_r)},
        {"t", verdict.uncontrolled_t},
        {"r", verdict.uncontrolled_r},
        {"translations", verdict.translations.refs},
        {"rotations", verdict.rotations.refs}};
  }
  return out;
}

}  // namespace

std::string ActuationText(const engine::Mechanism& mechanism, const engine::ActuationSchemes& schemes,
                          const std::optional<engine::ActuationVerdict>& given,
                          const MotorFigures& motors) {
  std::string text;
  const int legs = mechanism.leg_count();
  if (!schemes.decided) {
    text += fmt::format("Actuation: not decided ({})\n", schemes.reason);
  } else if (schemes.dof == 0) {
    text += "Actuation: nothing to drive (the platform does not move)\n";
  } else if (schemes.count == 0) {
    text += "Actuation: no valid scheme (no set of motors, one per platform DOF, stops the "
            "platform)\n";
  } else {
    text += fmt::format("Actuation: {} valid scheme{} ({}), {}:\n", schemes.count,
                        schemes.count == 1 ? "" : "s",
                        schemes.per_leg ? "one driven joint per leg"
                                        : "other shapes: no scheme of one joint per leg",
                        motors.choice ? "the engineers' choice first, the others by position"
                                      : "best first");
    // The engineers' choice leads; the rest keep the contract's order of
    // `schemes` (the JSON list is that order, unchanged).
    int shown = 0;
    if (motors.choice) {
      text += ChoiceLine(*motors.choice, legs);
      ++shown;
    }
    for (std::size_t i = 0; i < schemes.schemes.size() && shown < kListedSchemesText; ++i) {
      if (motors.choice && schemes.schemes[i] == motors.choice->joints) continue;
      const double conditioning =
          i < motors.conditioning.size() ? motors.conditioning[i] : 0.0;
      text += SchemeLine(schemes.schemes[i], legs, conditioning);
      ++shown;
    }
    if (schemes.count > shown) {
      text += fmt::format("  ... {} more (analyze --json lists up to {})\n", schemes.count - shown,
                          kListedSchemesJson);
    }
  }
  if (given) {
    text += VerdictText(*given, schemes);
  }
  return text;
}

nlohmann::json ActuationJson(const engine::Mechanism& mechanism,
                             const engine::ActuationSchemes& schemes,
                             const std::optional<engine::ActuationVerdict>& given,
                             const MotorFigures& motors) {
  nlohmann::json list = nlohmann::json::array();
  for (const engine::DrivenJoints& scheme : schemes.schemes) {
    nlohmann::json joints = nlohmann::json::array();
    for (const engine::JointRef& ref : scheme) joints.push_back(ref.ToString());
    list.push_back(joints);
  }
  nlohmann::json out = {{"decided", schemes.decided},
                        {"platform_dof", schemes.dof},
                        {"schemes", list},
                        {"scheme_count", schemes.count},
                        {"per_leg", schemes.per_leg},
                        {"base_mounted", schemes.base_mounted}};
  if (!schemes.schemes.empty()) {
    out["best"] = engine::CompactScheme(schemes.schemes.front(), mechanism.leg_count());
  }
  if (!schemes.decided) out["reason"] = schemes.reason;
  if (given) out["given"] = VerdictJson(*given);
  out["conditioning"] = motors.conditioning;
  if (motors.choice) {
    nlohmann::json joints = nlohmann::json::array();
    for (const engine::JointRef& ref : motors.choice->joints) joints.push_back(ref.ToString());
    out["recommended"] = {{"joints", joints},
                          {"rule", engine::MotorRuleName(motors.choice->rule)},
                          {"conditioning", motors.choice->conditioning}};
  }
  return out;
}

}  // namespace pocsynth::cli
