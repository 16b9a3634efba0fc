// The report of `pocsynth analyze`: JSON per cli-contract.md and human text.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cli/parasitic_report.h"
#include "engine/model/mechanism.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::cli {

/// Every key of the contract's `analyze --json` object.
/// With `numeric` (from --verify) the object has the contract's `numeric` key.
nlohmann::json ReportJson(const engine::Mechanism& mechanism, const engine::PocResult& poc,
                          const engine::NumericResult* numeric = nullptr);

/// The human-readable report; with `numeric`, the screw check and whether
/// the engines agree (and how they differ when not); with `parasitic`, the
/// parasitic motion under the motion line.
std::string ReportText(const engine::Mechanism& mechanism, const engine::PocResult& poc,
                       const engine::NumericResult* numeric = nullptr,
                       const ParasiticReport* parasitic = nullptr);

/// "t || L1.J3; r || any": the directions of a motion with t translations
/// and r rotations, as the POC line prints them.
std::string MotionDirectionsText(int t, int r, const engine::OutputDirections& translations,
                                 const engine::OutputDirections& rotations);

/// "without its declared relations it moves as 3R, DOF 3, breaking them": the
/// loop closure's own motion where it differs from the declared topology's,
/// in the words analyze and query print.
std::string WithoutRelationsText(int dof, int t, int r);

/// The JSON of that motion: {"dof", "t", "r", "label"}.
nlohmann::json WithoutRelationsJson(int dof, int t, int r);

}  // namespace pocsynth::cli
