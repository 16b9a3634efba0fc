// Stored leg matrices ("[[8,1],[1,9]]") read back by the engine's reader.
#include "catalog/entry_mechanism.h"

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::catalog {

namespace {

engine::LegSpec LegOfRow(const LegRow& leg, const std::string& label) {
  // A matrix, never a chain: legs.matrix holds the closed matrix's JSON.
  const auto first = leg.matrix.find_first_not_of(" \t\r\n");
  try {
    if (first == std::string::npos || leg.matrix[first] != '[') {
      throw InvalidMechanism("not a matrix");
    }
    return engine::ParseLegText(leg.matrix, label);
  } catch (const InvalidMechanism& e) {
    throw Error(fmt::format("leg {}: stored matrix '{}' is not a valid leg matrix ({})", leg.id,
                            leg.matrix, e.what()));
  }
}

}  // namespace

engine::MechanismSpec SpecOfEntry(const CatalogueEntry& entry) {
  engine::MechanismSpec spec;
  spec.name = fmt::format("catalogue row {}", entry.mechanism.id);
  for (std::size_t l = 0; l < entry.legs.size(); ++l) {
    spec.legs.push_back(LegOfRow(entry.legs[l], fmt::format("leg {}", l + 1)));
  }
  spec.base.preset = entry.mechanism.base;
  spec.platform.preset = entry.mechanism.platform;
  return spec;
}

}  // namespace pocsynth::catalog
