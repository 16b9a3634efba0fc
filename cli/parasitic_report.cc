// Wording of the parasitic motion; the analysis is engine/analysis.
#include "cli/parasitic_report.h"

#include <fmt/format.h>

#include "engine/analysis/shown_geometry.h"

namespace pocsynth::cli {

namespace {

nlohmann::json Names(const std::vector<int>& coordinates) {
  nlohmann::json out = nlohmann::json::array();
  for (int c : coordinates) out.push_back(engine::CoordinateName(c));
  return out;
}

}  // namespace

std::optional<ParasiticReport> ParasiticOf(const engine::Mechanism& mechanism,
                                           const engine::PocResult& poc) {
  if (poc.dof == 0 || poc.t + poc.r == 0 || poc.mobility.pure) return std::nullopt;
  ParasiticReport report;
  if (!engine::FiniteIsFirstOrder(poc.mobility)) {
    report.motion.why = "the finite motion is not the first-order one at the reference configuration";
    return report;
  }
  const engine::ShownGeometry shown =
      engine::ChooseGeometry(mechanism, engine::GeometryChoice::kPresentation);
  report.presentation = shown.presentation;
  report.fallback = shown.fallback;
  report.motion = engine::AnalyseParasiticMotion(mechanism, shown.realisation);
  if (!report.motion.decided && shown.presentation) {
    // A symmetric layout can sit near a singularity that a generic one
    // avoids: the same facts, in the generic realisation's frame.
    const std::string why = report.motion.why;
    const engine::ShownGeometry generic =
        engine::ChooseGeometry(mechanism, engine::GeometryChoice::kGeneric);
    report.motion = engine::AnalyseParasiticMotion(mechanism, generic.realisation);
    report.presentation = false;
    report.fallback = fmt::format("in the presentation realisation {}", why);
  }
  return report;
}

std::string ParasiticText(const ParasiticReport& report) {
  const engine::ParasiticMotion& m = report.motion;
  if (!m.decided) return fmt::format("Parasitic motion: not spelled out ({})\n", m.why);
  const std::string frame =
      report.presentation
          ? "presentation realisation: base in z = 0, z up"
          : fmt::format("generic realisation's frame; {}", report.fallback);
  return fmt::format(
      "Parasitic motion: {} (driven: {}; x, y, z: the platform centre's translation, rx, ry, "
      "rz: the platform's rotation vector, in the {})\n",
      engine::FollowingText(m), engine::CoordinateList(m.driving), frame);
}

nlohmann::json ParasiticJson(const ParasiticReport& report) {
  const engine::ParasiticMotion& m = report.motion;
  nlohmann::json following = nlohmann::json::array();
  for (const engine::FollowingCoordinate& f : m.following) {
    following.push_back({{"coordinate", engine::CoordinateName(f.coordinate)}, {"on", Names(f.on)}});
  }
  return {{"decided", m.decided},
          {"frame", report.presentation ? "presentation" : "generic"},
          {"centre", {m.centre.x(), m.centre.y(), m.centre.z()}},
          {"driving", Names(m.driving)},
          {"following", following},
          {"fixed", Names(m.fixed)},
          {"why", m.why}};
}

}  // namespace pocsynth::cli
