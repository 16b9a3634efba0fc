// Mechanism notation, mirrored by the views of schema/catalogue.sql.
#include "catalog/notation.h"

#include <algorithm>

#include "engine/chain_notation.h"
#include "engine/mechanism_notation.h"

namespace pocsynth::catalog {

std::string MechanismNotation(std::span<const LegRow> legs,
                              engine::ArrangementPreset base,
                              engine::ArrangementPreset platform) {
  std::string text;
  const bool symmetric = std::all_of(legs.begin(), legs.end(),
                                     [&](const LegRow& leg) { return leg.id == legs.front().id; });
  if (legs.empty()) {
  } else if (symmetric) {
    if (legs.size() > 1) text = std::to_string(legs.size()) + "-";
    text += legs.front().chain;
  } else {
    for (std::size_t i = 0; i < legs.size();) {
      std::size_t end = i + 1;
      while (end < legs.size() && legs[end].id == legs[i].id) ++end;
      if (i > 0) text += " + ";
      text += legs[i].chain;
      if (end - i > 1) text += " x" + std::to_string(end - i);
      i = end;
    }
  }
  if (base != engine::ArrangementPreset::kGeneral) {
    text += ", base ";
    text += engine::PresetName(base);
  }
  if (platform != engine::ArrangementPreset::kGeneral) {
    text += ", platform ";
    text += engine::PresetName(platform);
  }
  return text;
}

std::string DisplayNotation(std::span<const LegRow> legs, engine::ArrangementPreset base,
                            engine::ArrangementPreset platform) {
  std::vector<std::string> chains;
  for (const LegRow& leg : legs) chains.push_back(engine::CompactChain(leg.chain));
  return engine::FormatMechanismNotation(chains, base, platform);
}

}  // namespace pocsynth::catalog
