// The named literature mechanisms (named_mechanisms.h).
#include "engine/notation/named_mechanisms.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "engine/check.h"
#include "engine/notation/mechanism_json.h"
#include "engine/notation/example_files.h"

namespace pocsynth::engine {
namespace {

std::string_view FileText(std::string_view name) {
  for (const generated::ExampleFile& file : generated::kExampleFiles) {
    if (file.name == name) return file.content;
  }
  return {};
}

// "Tricept (3-UPS + UP)" answers to itself, "Tricept" and "3-UPS + UP".
std::vector<std::string> NamesOf(const std::string& name, const nlohmann::json& entry) {
  std::vector<std::string> names = {name};
  const std::size_t open = name.find(" (");
  const std::size_t close = name.rfind(')');
  if (open != std::string::npos && close != std::string::npos && close > open) {
    names.push_back(name.substr(0, open));
    names.push_back(name.substr(open + 2, close - open - 2));
  }
  if (entry.contains("names")) {
    for (const auto& alias : entry["names"]) names.push_back(alias.get<std::string>());
  }
  return names;
}

std::vector<NamedMechanism> Load() {
  // Built from the program's own copy of examples/: a broken file is a
  // build defect (tests/engine/named_mechanisms_test.cc reads every one).
  const std::string_view index = FileText("published.json");
  POCSYNTH_CHECK(!index.empty());
  std::vector<NamedMechanism> out;
  for (const auto& entry : nlohmann::json::parse(index)) {
    NamedMechanism named;
    named.name = entry.at("name").get<std::string>();
    named.literature_notation = entry.value("literature_notation", named.name);
    named.file = entry.at("file").get<std::string>();
    named.names = NamesOf(named.name, entry);
    const std::string_view text = FileText(named.file);
    POCSYNTH_CHECK(!text.empty());
    named.spec = ParseMechanismJson(std::string(text), "examples/" + named.file);
    out.push_back(std::move(named));
  }
  return out;
}

}  // namespace

std::string NameKey(std::string_view text) {
  std::string key;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return key;
}

const std::vector<NamedMechanism>& NamedMechanisms() {
  static const std::vector<NamedMechanism> named = Load();
  return named;
}

std::vector<const NamedMechanism*> FindNamedMechanisms(std::string_view text) {
  const std::string key = NameKey(text);
  std::vector<const NamedMechanism*> found;
  if (key.empty()) return found;
  for (const NamedMechanism& named : NamedMechanisms()) {
    const bool exact = std::any_of(named.names.begin(), named.names.end(),
                                   [&](const std::string& name) { return NameKey(name) == key; });
    if (exact) found.push_back(&named);
  }
  if (!found.empty()) return found;
  // A literature notation the names do not hold as such ("3-RRR" of the
  // planar, spherical and general 3-RRR): every mechanism whose name starts
  // with it or holds it after a space.
  for (const NamedMechanism& named : NamedMechanisms()) {
    for (const std::string& name : named.names) {
      const std::string k = NameKey(name);
      if (k.size() > key.size() && (k.compare(0, key.size(), key) == 0 ||
                                    k.compare(k.size() - key.size(), key.size(), key) == 0)) {
        found.push_back(&named);
        break;
      }
    }
  }
  return found;
}

}  // namespace pocsynth::engine
