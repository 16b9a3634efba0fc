// Wiring of draw: analysis, realisation, motion, picture, file.
#include "cli/draw_command.h"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "cli/drawing_caption.h"
#include "draw/animation_poses.h"
#include "draw/mechanism_drawing.h"
#include "draw/mechanism_geometry.h"
#include "engine/analysis/mechanism_analysis.h"
#include "engine/error.h"

namespace pocsynth::cli {

engine::GeometryChoice GeometryChoiceOf(const std::string& word, const std::string& command) {
  if (word == "presentation") return engine::GeometryChoice::kPresentation;
  if (word == "generic") return engine::GeometryChoice::kGeneric;
  throw InvalidMechanism(fmt::format(
      "{}: --geometry: unknown realisation '{}' (presentation or generic)", command, word));
}

DrawnMechanism DrawSpec(const engine::MechanismSpec& spec, bool animate,
                        engine::GeometryChoice geometry) {
  const engine::Mechanism mechanism(spec);
  // The caption's POC: the one analysis, without the parts a picture omits.
  engine::AnalysisOptions analysis;
  analysis.name_directions = true;
  analysis.numeric_check = engine::RunWhen::kNever;
  analysis.actuation = engine::RunWhen::kNever;
  analysis.degeneracy = engine::RunWhen::kNever;
  const engine::PocResult poc = engine::AnalyseMechanism(mechanism, analysis).poc;
  const engine::ShownGeometry shown = draw::DisplayGeometry(mechanism, geometry);
  const engine::Realisation& realisation = shown.realisation;
  std::vector<draw::MechanismGeometry> frames = {draw::PlaceAt(mechanism, realisation)};
  std::string note;
  if (animate) {
    draw::AnimationPoses poses =
        draw::SampleAnimation(mechanism, realisation, draw::kAnimationPoses,
                                draw::kAnimationStep, realisation.seed);
    if (poses.rigid) {
      note = fmt::format("Rigid: a still picture ({})", poses.detail);
    } else if (poses.path_poses < 2) {
      note = fmt::format("Still picture: no finite motion found ({})", poses.detail);
    } else {
      frames = std::move(poses.frames);
      note = fmt::format("Animated: {} poses along the finite motion, back and forth{}",
                         poses.path_poses, poses.detail.empty() ? "" : " (" + poses.detail + ")");
    }
  }
  const draw::Drawing drawing =
      draw::DrawMechanism(frames, CaptionOf(mechanism, poc, shown, note));
  DrawnMechanism out;
  out.svg = drawing.svg;
  out.animated = drawing.animated;
  out.summary = fmt::format("{}: DOF {}, {}{}", NotationOf(mechanism), poc.dof, poc.label,
                            note.empty() ? "" : "; " + note);
  return out;
}

int RunDraw(const DrawOptions& options) {
  if (options.out.empty()) throw InvalidMechanism("draw: give -o FILE.svg");
  const engine::GeometryChoice geometry = GeometryChoiceOf(options.geometry, "draw");
  const DrawnMechanism drawn =
      DrawSpec(SpecFromInput(options.input, "draw"), options.animate, geometry);
  std::ofstream file(options.out, std::ios::binary);
  file << drawn.svg;
  file.close();
  if (!file) throw Error(fmt::format("draw: {}: cannot write the file", options.out));
  std::cout << fmt::format("{} -> {}\n", drawn.summary, options.out);
  return 0;
}

}  // namespace pocsynth::cli
