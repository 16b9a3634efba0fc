// Wiring of export: realisation, MJCF text, file.
#include "cli/export_command.h"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "cli/count_text.h"
#include "cli/draw_command.h"
#include "cli/drawing_caption.h"
#include "draw/mechanism_geometry.h"
#include "engine/analysis/mechanism_analysis.h"
#include "engine/error.h"
#include "engine/analysis/actuation.h"
#include "engine/analysis/motor_choice.h"
#include "mjcf/mjcf_model.h"

namespace pocsynth::cli {

int RunExport(const ExportOptions& options) {
  if (!options.mjcf) throw InvalidMechanism("export: give a format: --mjcf");
  if (options.out.empty()) throw InvalidMechanism("export: give -o FILE.xml");
  const engine::GeometryChoice geometry = GeometryChoiceOf(options.geometry, "export");
  const engine::Mechanism mechanism(SpecFromInput(options.input, "export"));
  const engine::ShownGeometry shown = draw::DisplayGeometry(mechanism, geometry);
  const engine::Realisation& realisation = shown.realisation;
  mjcf::MjcfOptions mjcf_options;
  mjcf_options.presentation = shown.presentation;
  mjcf_options.model_name =
      mechanism.name().empty() ? NotationOf(mechanism) : mechanism.name();
  // Motors as engineers choose them (engine/analysis/motor_choice.h: the
  // Tricept's three UPS lengths), else the first valid scheme; a
  // topological fact, decided on the POC route's realisation and valid for
  // the drawn one too.
  engine::AnalysisOptions analysis;
  analysis.numeric_check = engine::RunWhen::kNever;
  analysis.actuation = engine::RunWhen::kAlways;
  analysis.degeneracy = engine::RunWhen::kNever;
  const engine::MechanismAnalysis analysed = engine::AnalyseMechanism(mechanism, analysis);
  const engine::ActuationSchemes& schemes = *analysed.schemes;
  const std::optional<engine::MotorChoice> choice = engine::ChooseMotors(
      mechanism, engine::ActuationAnalysis(mechanism, analysed.geometry, analysed.poc));
  if (choice) {
    mjcf_options.actuated = choice->joints;
  } else if (!schemes.schemes.empty()) {
    mjcf_options.actuated = schemes.schemes.front();
  }
  const std::string xml = mjcf::MjcfModel(mechanism, realisation, mjcf_options);
  std::ofstream file(options.out, std::ios::binary);
  file << xml;
  file.close();
  if (!file) throw Error(fmt::format("export: {}: cannot write the file", options.out));
  std::cout << fmt::format("{}: {}, {}, {}; {} -> {}\n", NotationOf(mechanism),
                           CountText(mechanism.total_joints(), "joint"),
                           CountText(mechanism.leg_count(), "leg"),
                           mjcf_options.actuated.empty()
                               ? std::string("no actuators (no valid actuation scheme)")
                               : "motors on " + engine::DrivenJointsText(mjcf_options.actuated),
                           shown.presentation ? "presentation realisation"
                                              : "generic realisation" +
                                                    (shown.fallback.empty()
                                                         ? std::string()
                                                         : " (" + shown.fallback + ")"),
                           options.out);
  return 0;
}

}  // namespace pocsynth::cli
