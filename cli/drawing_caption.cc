// Caption text from the analysis; the drawing itself is draw/.
#include "cli/drawing_caption.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_notation.h"

namespace pocsynth::cli {

namespace {

std::string Directions(const std::vector<std::string>& refs) {
  return refs.empty() ? "any" : fmt::format("{}", fmt::join(refs, ", "));
}

}  // namespace

std::string NotationOf(const engine::Mechanism& mechanism) {
  std::vector<std::string> chains;
  std::vector<int> joint_counts;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    chains.push_back(engine::PrintChain(engine::CloseLeg(mechanism.leg(l))));
    joint_counts.push_back(mechanism.joint_count(l));
  }
  return engine::FormatMechanismNotation(chains, joint_counts, mechanism.base(),
                                         mechanism.platform());
}

std::string GeometryLine(const engine::ShownGeometry& shown) {
  if (shown.presentation) {
    return "Presentation realisation: equal legs at equal angles about z, platform above the "
           "base; same DOF and POC as the generic one (--geometry generic); view: z up";
  }
  std::string line = fmt::format(
      "Generic realisation, seed {} (pocsynth analyze --json: \"geometry\"); view: z up",
      shown.realisation.seed);
  if (!shown.fallback.empty()) line += fmt::format("; not the presentation one: {}", shown.fallback);
  return line;
}

draw::Caption CaptionOf(const engine::Mechanism& mechanism, const engine::PocResult& poc,
                        const engine::ShownGeometry& shown, const std::string& note) {
  draw::Caption caption;
  const std::string notation = NotationOf(mechanism);
  const std::string& name = mechanism.name();
  caption.title = name.empty() ? notation : name;
  if (!name.empty() && name != notation) caption.lines.push_back(notation);
  std::string motion = poc.label;
  if (poc.t == 0 && poc.r == 0) {
    motion += " (immobile platform)";
  } else if (!engine::FiniteIsFirstOrder(poc.mobility)) {
    // The rules' directions are the first order's, not this motion's.
    motion += " (directions not named)";
  } else {
    std::vector<std::string> parts;
    if (poc.t > 0) parts.push_back(fmt::format("t || {}", Directions(poc.translations.refs)));
    if (poc.r > 0) parts.push_back(fmt::format("r || {}", Directions(poc.rotations.refs)));
    motion += fmt::format(": {}", fmt::join(parts, "; "));
  }
  caption.lines.push_back(fmt::format("DOF {}    POC {}", poc.dof, motion));
  caption.lines.push_back(GeometryLine(shown));
  if (!note.empty()) caption.lines.push_back(note);
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    caption.legs.push_back(engine::PrintChain(engine::CloseLeg(mechanism.leg(l))));
  }
  return caption;
}

}  // namespace pocsynth::cli
