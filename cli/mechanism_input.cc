// Reading the mechanism of draw/export from one of four sources.
#include "cli/mechanism_input.h"

#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "catalog/catalogue_reader.h"
#include "engine/error.h"
#include "engine/mechanism_json.h"

namespace pocsynth::cli {

namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

engine::MechanismSpec SpecFromCatalogue(const std::string& db, std::int64_t id,
                                        const std::string& command) {
  if (!std::filesystem::exists(db)) {
    throw Error(fmt::format("{}: {}: no such catalogue", command, db));
  }
  catalog::CatalogueReader reader(db);
  catalog::Filter filter;
  filter.order = catalog::Order::kId;
  std::optional<engine::MechanismSpec> spec;
  // A scan by id: the reader has no lookup of one row (yet).
  reader.ForEach(filter, [&](const catalog::CatalogueEntry& entry) {
    if (entry.mechanism.id == id) spec = SpecFromEntry(entry);
  });
  if (!spec) throw Error(fmt::format("{}: {}: no mechanism with id {}", command, db, id));
  return *spec;
}

}  // namespace

engine::MechanismSpec SpecFromEntry(const catalog::CatalogueEntry& entry) {
  std::vector<std::string> matrices;
  for (const catalog::LegRow& leg : entry.legs) matrices.push_back(leg.matrix);
  return engine::SpecFromTexts(matrices, engine::PresetName(entry.mechanism.base),
                               engine::PresetName(entry.mechanism.platform), entry.notation);
}

void AddMechanismInputOptions(CLI::App& command, MechanismInput& input) {
  command.add_option("file", input.file, "mechanism JSON file");
  command.add_option("--leg", input.legs, "a leg: chain notation or matrix JSON (repeatable)")
      ->allow_extra_args(false);
  command.add_option("--legs", input.leg_count, "number of copies of the one --leg");
  command.add_option("--base", input.base, "base arrangement: preset or matrix JSON");
  command.add_option("--platform", input.platform, "platform arrangement: preset or matrix JSON");
  command.add_option("--name", input.name, "name shown in the caption");
  command.add_option("--mechanism", input.notation,
                     "a mechanism as query prints it: \"3-R||R||R||P, base coplanar\"");
  command.add_option("--db", input.db, "catalogue file, with --id");
  command.add_option("--id", input.id, "catalogue row id, with --db");
}

engine::MechanismSpec SpecFromNotation(const std::string& notation) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = notation.find(',', start);
    parts.push_back(Trim(notation.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::string base = "general", platform = "general";
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const auto space = part.find(' ');
    const std::string key = part.substr(0, space);
    const std::string value = space == std::string::npos ? "" : Trim(part.substr(space + 1));
    if (key == "base") {
      base = value;
    } else if (key == "platform") {
      platform = value;
    } else {
      throw InvalidMechanism(fmt::format(
          "--mechanism, part {}: '{}' is not 'base PRESET' or 'platform PRESET'", i + 1, part));
    }
  }
  std::vector<std::string> chains;
  const std::string& legs = parts.front();
  if (legs.empty()) throw InvalidMechanism("--mechanism: no legs before the first ','");
  std::size_t digits = 0;
  while (digits < legs.size() && std::isdigit(static_cast<unsigned char>(legs[digits]))) ++digits;
  if (digits > 0 && digits < legs.size() && legs[digits] == '-') {
    // "k-CHAIN": k copies (a chain starts with a joint letter, never a digit).
    const int k = std::stoi(legs.substr(0, std::min<std::size_t>(digits, 3)));
    if (digits > 2 || k < 1 || k > engine::kMaxLegs) {
      throw InvalidMechanism(fmt::format("--mechanism: {} legs; 1..{} allowed",
                                         legs.substr(0, digits), engine::kMaxLegs));
    }
    chains.assign(k, legs.substr(digits + 1));
  } else {
    std::size_t from = 0;
    while (true) {
      const std::size_t plus = legs.find('+', from);
      std::string run = Trim(legs.substr(from, plus - from));
      int copies = 1;
      const std::size_t x = run.rfind(" x");
      if (x != std::string::npos && x + 2 < run.size() &&
          run.find_first_not_of("0123456789", x + 2) == std::string::npos) {
        copies = std::stoi(run.substr(x + 2, 3));
        run = Trim(run.substr(0, x));
      }
      if (copies < 1 || chains.size() + copies > static_cast<std::size_t>(engine::kMaxLegs)) {
        throw InvalidMechanism(
            fmt::format("--mechanism: more than {} legs", engine::kMaxLegs));
      }
      chains.insert(chains.end(), copies, run);
      if (plus == std::string::npos) break;
      from = plus + 1;
    }
  }
  return engine::SpecFromTexts(chains, base, platform, notation);
}

engine::MechanismSpec SpecFromInput(const MechanismInput& input, const std::string& command) {
  const int sources = !input.file.empty() + !input.legs.empty() + !input.notation.empty() +
                      (!input.db.empty() || input.id.has_value());
  if (sources == 0) {
    throw InvalidMechanism(
        fmt::format("{}: give FILE, --leg, --mechanism NOTATION or --db X --id N", command));
  }
  if (sources > 1) {
    throw InvalidMechanism(fmt::format(
        "{}: give only one of FILE, --leg, --mechanism and --db/--id", command));
  }
  if (!input.file.empty()) return engine::ReadMechanismFile(input.file);
  if (!input.notation.empty()) return SpecFromNotation(input.notation);
  if (!input.db.empty() || input.id) {
    if (input.db.empty() || !input.id) {
      throw InvalidMechanism(fmt::format("{}: --db and --id go together", command));
    }
    return SpecFromCatalogue(input.db, *input.id, command);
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

}  // namespace pocsynth::cli
