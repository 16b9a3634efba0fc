// Mechanism files with nlohmann-json; positions of syntax errors as line:column.
#include "engine/notation/mechanism_json.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/notation/chain_notation.h"
#include "engine/notation/json_limits.h"

namespace pocsynth::engine {

namespace {

using Json = nlohmann::json;

// 1-based character offset of the byte nlohmann reports (one past the
// offending character, so step back to it).
std::size_t CharOffset(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t chars = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++chars;
  }
  return chars + 1;
}

// Start of the token that ends just before `end` (nlohmann reports the last
// character of an unexpected token; users and other tools point at its start).
std::size_t TokenStart(const std::string& text, std::size_t end) {
  if (end >= text.size()) return end;
  if (text[end] == '"') {
    std::size_t i = end;
    while (i > 0) {
      --i;
      if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) return i;
    }
    return end;
  }
  std::size_t i = end;
  while (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.' ||
                   text[i - 1] == '-' || text[i - 1] == '+') &&
         (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '.')) {
    --i;
  }
  return i;
}

std::string LineColumn(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  // A UTF-8 byte-order mark is skipped by the parser and is no column.
  const std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (std::size_t i = start; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;
    }
  }
  return fmt::format("{}:{}", line, column);
}

// The number nlohmann's out_of_range.406 names but does not place ("number
// overflow parsing '1e400'": beyond a double); empty if the message differs.
std::string OverflowToken(const Json::out_of_range& e) {
  const std::string what = e.what();
  const auto open = what.find('\'');
  const auto close = what.rfind('\'');
  if (open == std::string::npos || close <= open + 1) return "";
  return what.substr(open + 1, close - open - 1);
}

// Start byte of that number: the parser stops at the first one, so it is the
// first occurrence outside strings that starts a number; text.size() if none.
std::size_t NumberByte(const std::string& text, const std::string& token) {
  auto in_number = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
           c == '+' || c == '-';
  };
  bool in_string = false;
  for (std::size_t i = 0; !token.empty() && i < text.size(); ++i) {
    if (in_string) {
      if (text[i] == '\\') {
        ++i;
      } else if (text[i] == '"') {
        in_string = false;
      }
    } else if (text[i] == '"') {
      in_string = true;
    } else if (text.compare(i, token.size(), token) == 0 && (i == 0 || !in_number(text[i - 1]))) {
      return i;
    }
  }
  return text.size();
}

// A matrix text (--leg, --base, --platform) as JSON; messages give the char.
Json ParseMatrixJson(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InvalidMechanism(
        fmt::format("{}: matrix is not valid JSON at char {}", where, CharOffset(text, e.byte)));
  } catch (const Json::out_of_range& e) {
    // CharOffset takes nlohmann's one-past-the-character byte.
    const std::string token = OverflowToken(e);
    throw InvalidMechanism(fmt::format("{}: matrix number {} at char {} is out of range", where,
                                       token, CharOffset(text, NumberByte(text, token) + 1)));
  }
}

std::vector<std::vector<int>> ReadIntMatrix(const Json& value, const std::string& where) {
  if (!value.is_array() || value.empty()) {
    throw InvalidMechanism(fmt::format("{}: a matrix must be a non-empty array of rows", where));
  }
  std::vector<std::vector<int>> matrix;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const Json& row = value[i];
    if (!row.is_array()) {
      throw InvalidMechanism(fmt::format("{}, matrix row {}: not an array", where, i + 1));
    }
    matrix.emplace_back();
    for (std::size_t j = 0; j < row.size(); ++j) {
      // Read wide and clamp, so that 4294967297 is reported, not wrapped to 1.
      if (!row[j].is_number_integer()) {
        throw InvalidMechanism(
            fmt::format("{}, matrix row {}, column {}: not an integer", where, i + 1, j + 1));
      }
      const auto wide = row[j].is_number_unsigned()
                            ? static_cast<long long>(std::min<std::uint64_t>(
                                  row[j].get<std::uint64_t>(), 1u << 30))
                            : row[j].get<long long>();
      matrix.back().push_back(static_cast<int>(std::clamp<long long>(wide, -(1 << 30), 1 << 30)));
    }
  }
  return matrix;
}

Arrangement ReadArrangement(const Json& value, const std::string& where) {
  Arrangement arrangement;
  arrangement.where = where;
  if (value.is_string()) {
    const auto preset = PresetFromName(value.get<std::string>());
    if (!preset) {
      throw InvalidMechanism(fmt::format(
          "{}: unknown preset '{}' (general, parallel, coplanar, concurrent, orthogonal)", where,
          value.get<std::string>()));
    }
    arrangement.preset = *preset;
    return arrangement;
  }
  if (value.is_array()) {
    arrangement.preset = ArrangementPreset::kMatrix;
    arrangement.matrix = ReadIntMatrix(value, where);
    return arrangement;
  }
  throw InvalidMechanism(fmt::format("{}: expected a preset name or a matrix", where));
}

// Matrix JSON given on the command line (--leg, --base, --platform);
// positions are character offsets in the text.
Json ParseMatrixText(const std::string& text, const std::string& where) {
  if (const auto problem = FindJsonLimitProblem(text)) {
    throw InvalidMechanism(fmt::format("{}: matrix JSON at char {}: {}", where,
                                       CharOffset(text, problem->byte + 1), problem->detail));
  }
  try {
    return ParseMatrixJson(text, where);
  } catch (const Json::exception& e) {
    // Any other parser failure the scan above did not foresee: still bad input.
    throw InvalidMechanism(fmt::format("{}: matrix is not valid JSON: {}", where, e.what()));
  }
}

}  // namespace

LegSpec ParseLegText(const std::string& text, const std::string& leg_label) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '[') {
    return LegFromMatrix(ReadIntMatrix(ParseMatrixText(text, leg_label), leg_label), leg_label);
  }
  return ParseChain(text, leg_label);
}

Arrangement ParseArrangementText(const std::string& text, const std::string& where) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '[') {
    return ReadArrangement(ParseMatrixText(text, where), where);
  }
  return ReadArrangement(Json(text), where);
}

MechanismSpec SpecFromTexts(const std::vector<std::string>& legs, const std::string& base,
                            const std::string& platform, const std::string& name) {
  MechanismSpec spec;
  spec.name = name;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    spec.legs.push_back(ParseLegText(legs[i], fmt::format("leg {}", i + 1)));
  }
  spec.base = ParseArrangementText(base, "base");
  spec.platform = ParseArrangementText(platform, "platform");
  return spec;
}

namespace {

// The document, or the parser's complaint at our own line:column.
Json ParseDocument(const std::string& text, const std::string& source) {
  if (const auto problem = FindJsonLimitProblem(text)) {
    throw InvalidMechanism(fmt::format("{}:{}: {}", source, LineColumn(text, problem->byte),
                                       problem->detail));
  }
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at
    // line L, column C: <detail>"; keep the detail, give our own position.
    const auto colon = what.find(": ", what.find("parse error"));
    const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    const std::size_t byte = TokenStart(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InvalidMechanism(fmt::format("{}:{}: malformed JSON: {}", source,
                                       LineColumn(text, byte), detail));
  } catch (const Json::out_of_range& e) {
    const std::string token = OverflowToken(e);
    throw InvalidMechanism(fmt::format("{}:{}: number {} is out of range", source,
                                       LineColumn(text, NumberByte(text, token)), token));
  } catch (const Json::exception& e) {
    // Any other parser failure the limit scan did not foresee: still bad input.
    throw InvalidMechanism(fmt::format("{}: malformed JSON: {}", source, e.what()));
  }
}

// A leg entry's 'count': an integer 1..kMaxLegs, 1 when absent.
int LegCount(const Json& leg, const std::string& entry) {
  if (!leg.contains("count")) return 1;
  const Json& value = leg["count"];
  const bool in_range =
      value.is_number_unsigned()
          ? value.get<std::uint64_t>() >= 1 && value.get<std::uint64_t>() <= kMaxLegs
          : value.is_number_integer() && value.get<long long>() >= 1 &&
                value.get<long long>() <= kMaxLegs;
  if (!in_range) {
    throw InvalidMechanism(fmt::format("{}: 'count' must be an integer 1..{}", entry, kMaxLegs));
  }
  return static_cast<int>(value.get<long long>());
}

// One entry of 'legs', appended 'count' times to spec.legs.
void ReadLegEntry(const Json& leg, const std::string& entry, MechanismSpec& spec) {
  if (!leg.is_object()) throw InvalidMechanism(fmt::format("{}: must be an object", entry));
  for (const auto& [key, value] : leg.items()) {
    if (key != "chain" && key != "matrix" && key != "count") {
      throw InvalidMechanism(
          fmt::format("{}: unknown key '{}' (chain, matrix, count)", entry, key));
    }
  }
  const int count = LegCount(leg, entry);
  const bool has_chain = leg.contains("chain");
  if (has_chain == leg.contains("matrix")) {
    throw InvalidMechanism(fmt::format("{}: give exactly one of 'chain' and 'matrix'", entry));
  }
  for (int c = 0; c < count; ++c) {
    const int number = static_cast<int>(spec.legs.size()) + 1;
    if (number > kMaxLegs) {
      throw InvalidMechanism(
          fmt::format("{}: more than {} legs after expanding 'count'", entry, kMaxLegs));
    }
    const std::string label = fmt::format("leg {}", number);
    if (has_chain) {
      if (!leg["chain"].is_string()) {
        throw InvalidMechanism(fmt::format("{}: 'chain' must be a string", entry));
      }
      spec.legs.push_back(ParseChain(leg["chain"].get<std::string>(), label));
    } else {
      spec.legs.push_back(LegFromMatrix(ReadIntMatrix(leg["matrix"], label), label));
    }
  }
}

}  // namespace

MechanismSpec ParseMechanismJson(const std::string& text, const std::string& source) {
  const Json doc = ParseDocument(text, source);
  if (!doc.is_object()) {
    throw InvalidMechanism(fmt::format("{}: the file must hold one JSON object", source));
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "name" && key != "legs" && key != "base" && key != "platform") {
      throw InvalidMechanism(fmt::format(
          "{}: unknown key '{}' (name, legs, base, platform)", source, key));
    }
  }
  MechanismSpec spec;
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) {
      throw InvalidMechanism(fmt::format("{}: 'name' must be a string", source));
    }
    spec.name = doc["name"].get<std::string>();
  }
  if (!doc.contains("legs") || !doc["legs"].is_array() || doc["legs"].empty()) {
    throw InvalidMechanism(fmt::format("{}: 'legs' must be a non-empty array", source));
  }
  const Json& legs = doc["legs"];
  for (std::size_t i = 0; i < legs.size(); ++i) {
    ReadLegEntry(legs[i], fmt::format("{}: legs[{}]", source, i), spec);
  }
  if (doc.contains("base")) spec.base = ReadArrangement(doc["base"], "base");
  if (doc.contains("platform")) spec.platform = ReadArrangement(doc["platform"], "platform");
  return spec;
}

MechanismSpec ReadMechanismFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InvalidMechanism(fmt::format("{}: is a directory, not a mechanism file", path));
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxMechanismFileBytes) {
    throw InvalidMechanism(fmt::format("{}: {} bytes; a mechanism file has at most {} (1 MiB)",
                                       path, size, kMaxMechanismFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidMechanism(fmt::format("{}: cannot open file", path));
  // Read at most one byte past the limit: a pipe or device has no size to
  // check first, and must not be read without end.
  std::string text(kMaxMechanismFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxMechanismFileBytes) {
    throw InvalidMechanism(fmt::format("{}: more than {} bytes (1 MiB); not a mechanism file",
                                       path, kMaxMechanismFileBytes));
  }
  if (in.bad()) throw InvalidMechanism(fmt::format("{}: cannot read file", path));
  return ParseMechanismJson(text, path);
}

}  // namespace pocsynth::engine
