// The literature mechanisms by name (engine/notation/named_mechanisms.h): the
// program's built-in copy of examples/ is the files themselves, and the names
// a designer types find the one they mean.
#include "engine/notation/named_mechanisms.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::engine {
namespace {

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

// What a spec says: each leg's relation matrix and both arrangements.
std::string Text(const MechanismSpec& spec) {
  nlohmann::json out;
  const Mechanism m(spec);
  for (int l = 0; l < m.leg_count(); ++l) out["legs"].push_back(PrintChain(CloseLeg(m.leg(l))));
  out["base"] = {static_cast<int>(spec.base.preset), spec.base.matrix};
  out["platform"] = {static_cast<int>(spec.platform.preset), spec.platform.matrix};
  return out.dump();
}

TEST(NamedMechanisms, AreTheFilesOfExamplesInPublishedOrder) {
  std::ifstream in(kExamples + "/published.json");
  const auto published = nlohmann::json::parse(in);
  const std::vector<NamedMechanism>& named = NamedMechanisms();
  ASSERT_EQ(named.size(), published.size());
  for (std::size_t i = 0; i < named.size(); ++i) {
    EXPECT_EQ(named[i].name, published[i]["name"]);
    EXPECT_EQ(named[i].file, published[i]["file"]);
    // The built-in copy reads as the file on disk does.
    const MechanismSpec from_disk = ReadMechanismFile(kExamples + "/" + named[i].file);
    EXPECT_EQ(Text(named[i].spec), Text(from_disk)) << named[i].name;
    EXPECT_FALSE(named[i].literature_notation.empty()) << named[i].name;
  }
}

TEST(NamedMechanisms, FindTheMechanismADesignerNames) {
  const struct {
    const char* text;
    const char* name;
  } cases[] = {
      {"Tricept", "Tricept (3-UPS + UP)"},
      {"tricept", "Tricept (3-UPS + UP)"},
      {"3-UPS+UP", "Tricept (3-UPS + UP)"},
      {"Exechon", "Exechon (2-UPR + SPR)"},
      {"3-UPU", "Tsai 3-UPU translational"},
      {"Tsai 3-UPU", "Tsai 3-UPU translational"},
      {"3-RPS", "3-RPS (Hunt)"},
      {"agile eye", "Agile Eye (orthogonal spherical 3-RRR)"},
      {"Gough-Stewart", "Gough-Stewart platform 6-UPS"},
      {"6-UPS", "Gough-Stewart platform 6-UPS"},
      {"Planar 3-RRR", "Planar 3-RRR"},
  };
  for (const auto& c : cases) {
    const auto found = FindNamedMechanisms(c.text);
    ASSERT_EQ(found.size(), 1u) << c.text;
    EXPECT_EQ(found.front()->name, c.name) << c.text;
  }
}

TEST(NamedMechanisms, AShortNameOfSeveralFindsThemAllAndNonsenseNone) {
  // 3-RRR: the planar, spherical, orthogonal spherical (Agile Eye) and
  // general-axes examples.
  EXPECT_EQ(FindNamedMechanisms("3-RRR").size(), 4u);
  EXPECT_TRUE(FindNamedMechanisms("3-XYZ").empty());
  EXPECT_TRUE(FindNamedMechanisms("").empty());
  EXPECT_TRUE(FindNamedMechanisms("--").empty());
  EXPECT_EQ(NameKey("Tricept (3-UPS + UP)"), "tricept3upsup");
}

}  // namespace
}  // namespace pocsynth::engine
