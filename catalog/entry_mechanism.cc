// Stored leg matrices ("[[8,1],[1,9]]") read back: integers in row order.
#include "catalog/entry_mechanism.h"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"

namespace pocsynth::catalog {

namespace {

engine::TopologyMatrix MatrixOfText(const std::string& text, std::int64_t leg_id) {
  std::vector<int> values;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      values.push_back(text[i] - '0');
      if (i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1]))) {
        throw Error(fmt::format("leg {}: stored matrix '{}' has a code above 9", leg_id, text));
      }
    } else if (text[i] != '[' && text[i] != ']' && text[i] != ',') {
      throw Error(fmt::format("leg {}: stored matrix '{}' is not a matrix", leg_id, text));
    }
  }
  const int f = static_cast<int>(std::lround(std::sqrt(static_cast<double>(values.size()))));
  if (f < 1 || f * f != static_cast<int>(values.size())) {
    throw Error(fmt::format("leg {}: stored matrix '{}' is not square", leg_id, text));
  }
  engine::TopologyMatrix matrix(f, std::vector<int>(f));
  for (int i = 0; i < f; ++i) {
    for (int j = 0; j < f; ++j) matrix[i][j] = values[i * f + j];
  }
  return matrix;
}

std::string NameOfEntry(const CatalogueEntry& entry) {
  return fmt::format("catalogue row {}", entry.mechanism.id);
}

}  // namespace

engine::MechanismSpec SpecOfEntry(const CatalogueEntry& entry) {
  engine::MechanismSpec spec;
  spec.name = NameOfEntry(entry);
  for (std::size_t l = 0; l < entry.legs.size(); ++l) {
    spec.legs.push_back(engine::LegFromMatrix(MatrixOfText(entry.legs[l].matrix, entry.legs[l].id),
                                              fmt::format("leg {}", l + 1)));
  }
  spec.base.preset = entry.mechanism.base;
  spec.platform.preset = entry.mechanism.platform;
  return spec;
}

engine::ClosedLeg ClosedLegOfEntry(const CatalogueEntry& entry, std::size_t l) {
  const LegRow& leg = entry.legs[l];
  return engine::CloseLegOnce(MatrixOfText(leg.matrix, leg.id),
                              fmt::format("catalogue leg {}", leg.id), leg.t, leg.r);
}

engine::Mechanism MechanismOfEntry(const CatalogueEntry& entry,
                                   const std::vector<const engine::ClosedLeg*>& legs) {
  return engine::Mechanism(legs, {entry.mechanism.base, {}, "base"},
                           {entry.mechanism.platform, {}, "platform"}, NameOfEntry(entry));
}

}  // namespace pocsynth::catalog
