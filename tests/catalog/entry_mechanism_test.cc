// A stored row read back as a mechanism: its legs through the engine's one
// matrix reader, its presets; a damaged stored matrix is an Error naming the
// leg, never a chain read by mistake or a crash.
#include "catalog/entry_mechanism.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::catalog {
namespace {

CatalogueEntry EntryOf(const std::string& matrix, int legs) {
  CatalogueEntry entry;
  entry.mechanism.id = 42;
  entry.mechanism.base = engine::ArrangementPreset::kCoplanar;
  entry.mechanism.platform = engine::ArrangementPreset::kParallel;
  LegRow leg;
  leg.id = 7;
  leg.matrix = matrix;
  entry.legs.assign(legs, leg);
  entry.mechanism.legs.assign(legs, leg.id);
  return entry;
}

TEST(EntryMechanism, StoredMatricesReadBackToTheLegsThatWroteThem) {
  // R||R||R||P closed, as the writer stores it (the compact JSON of the
  // closed matrix), reads back to that closed matrix.
  const engine::TopologyMatrix closed =
      engine::ClosedMatrix(engine::CloseLeg(engine::ParseChain("R||R||R||P", "leg")));
  std::string text = "[";
  for (std::size_t i = 0; i < closed.size(); ++i) {
    text += i == 0 ? "[" : ",[";
    for (std::size_t j = 0; j < closed[i].size(); ++j) {
      text += (j == 0 ? "" : ",") + std::to_string(closed[i][j]);
    }
    text += "]";
  }
  text += "]";
  const engine::MechanismSpec spec = SpecOfEntry(EntryOf(text, 3));
  EXPECT_EQ(spec.name, "catalogue row 42");
  ASSERT_EQ(spec.legs.size(), 3u);
  for (const engine::LegSpec& leg : spec.legs) {
    EXPECT_EQ(engine::ClosedMatrix(engine::CloseLeg(leg)), closed);
  }
  EXPECT_EQ(spec.legs[2].label, "leg 3");
  EXPECT_EQ(spec.base.preset, engine::ArrangementPreset::kCoplanar);
  EXPECT_EQ(spec.platform.preset, engine::ArrangementPreset::kParallel);
}

TEST(EntryMechanism, ADamagedStoredMatrixIsAnErrorNamingTheLeg) {
  // Not square, not numbers, a code out of range, a chain where a matrix
  // belongs, empty.
  for (const char* damaged : {"[[8,1],[1]]", "[[8,x],[1,9]]", "[[8,17],[17,9]]", "R||P", ""}) {
    try {
      SpecOfEntry(EntryOf(damaged, 2));
      ADD_FAILURE() << "read: '" << damaged << "'";
    } catch (const InvalidMechanism& e) {
      ADD_FAILURE() << "an input error, not a damaged catalogue: " << e.what();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("leg 7: stored matrix"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace pocsynth::catalog
