// Reading the one mechanism of a command from one of four sources.
#include "cli/mechanism_input.h"

#include <cctype>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "catalog/catalogue_reader.h"
#include "catalog/entry_mechanism.h"
#include "engine/error.h"
#include "engine/notation/mechanism_json.h"
#include "engine/notation/mechanism_notation.h"

namespace pocsynth::cli {

namespace {

int SourceCount(const MechanismInput& input) {
  return !input.file.empty() + !input.legs.empty() + !input.notation.empty() +
         (!input.db.empty() || input.id.has_value());
}

// A query row pasted into --leg (cli-contract.md: "pasted into analyze
// --leg"): a leg count, '+' or a ", base"/", platform" part make it a
// mechanism notation; a chain starts with a letter and a matrix with '['.
bool IsPastedNotation(const MechanismInput& input) {
  const std::string& first = input.legs.front();
  return input.legs.size() == 1 && !first.empty() && first.front() != '[' &&
         (std::isdigit(static_cast<unsigned char>(first.front())) ||
          first.find_first_of(",+") != std::string::npos);
}

engine::MechanismSpec SpecOfNotation(const std::string& notation, const std::string& name) {
  engine::MechanismSpec spec = engine::ParseMechanismNotation(notation);
  spec.name = name;
  return spec;
}

// --mechanism: a notation as query prints it or, where the text is none, a
// literature mechanism's name ("Tricept", "3-UPU"; engine/notation/
// named_mechanisms.h). A text that is neither says both.
void FromNotationOrName(const std::string& notation, const std::string& name,
                        ResolvedMechanism& out) {
  try {
    out.spec = SpecOfNotation(notation, name);
    return;
  } catch (const InvalidMechanism& error) {
    const std::vector<const engine::NamedMechanism*> found =
        engine::FindNamedMechanisms(notation);
    if (found.empty()) {
      throw InvalidMechanism(fmt::format(
          "{} (nor is '{}' the name of a mechanism of examples/, such as Tricept, Exechon, "
          "3-UPU, 3-RPS, Agile Eye or Gough-Stewart)",
          error.what(), notation));
    }
    if (found.size() > 1) {
      std::vector<std::string> names;
      for (const engine::NamedMechanism* named : found) names.push_back(named->name);
      throw InvalidMechanism(fmt::format("--mechanism '{}' names {} mechanisms of examples/: {}; "
                                         "give one of these names",
                                         notation, found.size(), fmt::join(names, "; ")));
    }
    out.named = found.front();
    out.spec = out.named->spec;
    out.spec.name = out.named->name;
  }
}

ResolvedMechanism FromCatalogue(const MechanismInput& input, const std::string& command,
                                SpecName name) {
  if (input.db.empty() || !input.id) {
    throw InvalidMechanism(
        fmt::format("{}: --db and --id go together (a catalogue and a row id)", command));
  }
  if (!std::filesystem::exists(input.db)) {
    throw Error(fmt::format("{}: {}: no such catalogue", command, input.db));
  }
  catalog::CatalogueReader reader(input.db);
  ResolvedMechanism out;
  out.row = reader.Entry(*input.id);
  if (!out.row) {
    throw Error(fmt::format("{}: {}: no mechanism with id {}", command, input.db, *input.id));
  }
  out.spec = catalog::SpecOfEntry(*out.row);
  if (name == SpecName::kNotation) out.spec.name = out.row->notation;
  return out;
}

engine::MechanismSpec FromLegs(const MechanismInput& input, const std::string& command,
                               SpecName name) {
  if (IsPastedNotation(input)) {
    if (input.leg_count || input.base != "general" || input.platform != "general") {
      throw InvalidMechanism(fmt::format(
          "{}: --leg holds a whole mechanism notation; give its legs and presets there, "
          "without --legs, --base or --platform",
          command));
    }
    return SpecOfNotation(input.legs.front(),
                          name == SpecName::kNotation ? input.legs.front() : input.name);
  }
  std::vector<std::string> chains = input.legs;
  if (input.leg_count) {
    if (*input.leg_count < 1 || *input.leg_count > engine::kMaxLegs) {
      throw InvalidMechanism(fmt::format("{}: --legs must be 1..{}", command, engine::kMaxLegs));
    }
    if (chains.size() != 1) {
      throw InvalidMechanism(
          fmt::format("{}: --legs N repeats one --leg; with several --leg, omit it", command));
    }
    chains.assign(*input.leg_count, chains.front());
  }
  return engine::SpecFromTexts(chains, input.base, input.platform, input.name);
}

}  // namespace

void AddMechanismInputOptions(CLI::App& command, MechanismInput& input) {
  command.add_option("file", input.file, "mechanism JSON file");
  // One value per occurrence, taken whole: CLI11 would otherwise read matrix
  // JSON ("[[8,2],[2,9]]") as a bracketed list and split it at the commas.
  command.add_option("--leg", input.legs, "a leg: chain notation or matrix JSON (repeatable)")
      ->allow_extra_args(false);
  command.add_option("--legs", input.leg_count, "number of copies of the one --leg");
  command.add_option("--base", input.base, "base arrangement: preset or matrix JSON");
  command.add_option("--platform", input.platform, "platform arrangement: preset or matrix JSON");
  command.add_option("--name", input.name, "name shown in the caption");
  command.add_option("--mechanism", input.notation,
                     "a mechanism as query prints it: \"3-R||R||R||P, base coplanar\", with "
                     "relations between legs' first or last joints as \"..., L1.J1 = L2.J1 "
                     "coaxial\", or the name of a literature mechanism of examples/: Tricept, "
                     "Exechon, 3-UPU, \"Agile Eye\", ...");
  command.add_option("--db", input.db, "catalogue file, with --id");
  command.add_option("--id", input.id, "catalogue row id, with --db");
}

ResolvedMechanism ResolveMechanism(const MechanismInput& input, const std::string& command,
                                   SpecName name) {
  const int sources = SourceCount(input);
  if (sources == 0) {
    throw InvalidMechanism(
        fmt::format("{}: give FILE, --leg, --mechanism or --db with --id", command));
  }
  if (sources > 1) {
    throw InvalidMechanism(fmt::format(
        "{}: give one of FILE, --leg, --mechanism or --db with --id, not several", command));
  }
  if (!input.db.empty() || input.id) return FromCatalogue(input, command, name);
  ResolvedMechanism out;
  if (!input.file.empty()) {
    out.spec = engine::ReadMechanismFile(input.file);
  } else if (!input.notation.empty()) {
    FromNotationOrName(input.notation,
                       name == SpecName::kNotation ? input.notation : input.name, out);
  } else {
    out.spec = FromLegs(input, command, name);
  }
  return out;
}

engine::MechanismSpec SpecFromInput(const MechanismInput& input, const std::string& command) {
  return ResolveMechanism(input, command, SpecName::kNotation).spec;
}

}  // namespace pocsynth::cli
