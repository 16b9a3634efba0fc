// The literature mechanisms of examples/ by name: `analyze --mechanism
// Tricept`, `--mechanism 3-UPU`. The names are examples/published.json's
// (its "name", the name without and inside its parentheses, and its
// "names"), compared without case, spaces or punctuation; the files are
// built into the program, so a name works wherever it runs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/model/mechanism.h"

namespace pocsynth::engine {

struct NamedMechanism {
  std::string name;                 ///< published.json's "name"
  std::string literature_notation;  ///< as the literature writes it: "3-UPS + UP"
  std::string file;                 ///< the file in examples/
  std::vector<std::string> names;   ///< every name it answers to
  MechanismSpec spec;               ///< the file's mechanism
};

/// Every named mechanism, in published.json's order.
const std::vector<NamedMechanism>& NamedMechanisms();

/// The named mechanisms `text` names (none, one, or several where a short
/// name such as "3-RRR" fits more than one).
std::vector<const NamedMechanism*> FindNamedMechanisms(std::string_view text);

/// `text` without case, spaces or punctuation: the form names are compared in.
std::string NameKey(std::string_view text);

}  // namespace pocsynth::engine
