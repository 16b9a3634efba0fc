// The engine's include graph, read from its sources: no unit (name.h +
// name.cc) includes itself around a cycle, and each room includes only the
// rooms above it in engine/CMakeLists.txt's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace pocsynth {
namespace {

namespace fs = std::filesystem;

/// The repository's root, from the test data directory (tests/data).
fs::path SourceRoot() { return fs::path(POCSYNTH_TEST_DATA_DIR).parent_path().parent_path(); }

/// The rooms of engine/, top (included by all) first; "" is engine/ itself
/// (error.h, check.h, random.h, result_status.h).
const std::vector<std::string> kRooms = {"",        "model", "notation", "realisation",
                                         "numeric", "poc",   "analysis"};

/// Unit ("engine/numeric/rank") -> the engine units it includes.
std::map<std::string, std::set<std::string>> IncludeGraph() {
  std::map<std::string, std::set<std::string>> graph;
  const fs::path root = SourceRoot();
  const std::regex include(R"re(^#include "(engine/[a-z_/]+)\.h")re");
  for (const auto& file : fs::recursive_directory_iterator(root / "engine")) {
    const std::string extension = file.path().extension().string();
    if (extension != ".h" && extension != ".cc") continue;
    fs::path unit_path = fs::relative(file.path(), root);
    unit_path.replace_extension();
    const std::string unit = unit_path.generic_string();
    std::set<std::string>& edges = graph[unit];
    std::ifstream in(file.path());
    std::string line;
    std::smatch match;
    while (std::getline(in, line)) {
      if (std::regex_search(line, match, include) && match[1] != unit) edges.insert(match[1]);
    }
  }
  return graph;
}

std::string RoomOf(const std::string& unit) {
  // "engine/numeric/rank" -> "numeric"; "engine/error" -> "".
  const std::string rest = unit.substr(std::string("engine/").size());
  const auto slash = rest.find('/');
  return slash == std::string::npos ? "" : rest.substr(0, slash);
}

// Depth-first search that returns the first cycle it meets, as a path.
bool FindCycle(const std::map<std::string, std::set<std::string>>& graph,
               const std::string& unit, std::map<std::string, int>& state,
               std::vector<std::string>& path) {
  state[unit] = 1;  // on the current path
  path.push_back(unit);
  const auto found = graph.find(unit);
  if (found != graph.end()) {
    for (const std::string& next : found->second) {
      if (state[next] == 1) {
        path.push_back(next);
        return true;
      }
      if (state[next] == 0 && FindCycle(graph, next, state, path)) return true;
    }
  }
  state[unit] = 2;  // done
  path.pop_back();
  return false;
}

TEST(EngineIncludeGraph, ReadsEveryRoom) {
  const auto graph = IncludeGraph();
  std::set<std::string> rooms;
  for (const auto& [unit, edges] : graph) rooms.insert(RoomOf(unit));
  EXPECT_EQ(rooms, std::set<std::string>(kRooms.begin(), kRooms.end()));
  EXPECT_GT(graph.size(), 30u);
  // The graph is read, not empty: the analysis sequence includes the POC rules.
  EXPECT_EQ(graph.at("engine/analysis/mechanism_analysis").count("engine/poc/mobility"), 1u);
}

TEST(EngineIncludeGraph, NoUnitIncludesItselfAroundACycle) {
  const auto graph = IncludeGraph();
  std::map<std::string, int> state;
  for (const auto& [unit, edges] : graph) {
    std::vector<std::string> path;
    if (state[unit] == 0 && FindCycle(graph, unit, state, path)) {
      std::string text;
      for (const std::string& step : path) text += (text.empty() ? "" : " -> ") + step;
      ADD_FAILURE() << "include cycle: " << text;
      return;
    }
  }
}

TEST(EngineIncludeGraph, RoomsIncludeOnlyTheRoomsAboveThem) {
  for (const auto& [unit, edges] : IncludeGraph()) {
    const auto room = std::find(kRooms.begin(), kRooms.end(), RoomOf(unit));
    ASSERT_NE(room, kRooms.end()) << unit << ": a room not in engine/CMakeLists.txt's list";
    for (const std::string& included : edges) {
      const auto other = std::find(kRooms.begin(), kRooms.end(), RoomOf(included));
      EXPECT_LE(other - kRooms.begin(), room - kRooms.begin())
          << unit << " includes " << included << ", a room below its own";
    }
  }
}

}  // namespace
}  // namespace pocsynth
