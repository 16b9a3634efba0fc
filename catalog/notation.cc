// Mechanism notation, mirrored by the views of schema/catalogue.sql.
#include "catalog/notation.h"

#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_notation.h"

namespace pocsynth::catalog {

std::string MechanismNotation(std::span<const LegRow> legs,
                              engine::ArrangementPreset base,
                              engine::ArrangementPreset platform) {
  // One printer (engine::FormatMechanismNotation): equal legs have equal
  // canonical chains, so runs of one leg id are runs of one chain.
  std::vector<std::string> chains;
  for (const LegRow& leg : legs) chains.push_back(leg.chain);
  return engine::FormatMechanismNotation(chains, base, platform);
}

std::string DisplayNotation(std::span<const LegRow> legs, engine::ArrangementPreset base,
                            engine::ArrangementPreset platform) {
  std::vector<std::string> chains;
  for (const LegRow& leg : legs) chains.push_back(engine::CompactChain(leg.chain));
  return engine::FormatMechanismNotation(chains, base, platform);
}

}  // namespace pocsynth::catalog
