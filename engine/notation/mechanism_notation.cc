// Mechanism notation: split at top-level commas and '+', then the chain
// parser for each leg.
#include "engine/notation/mechanism_notation.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::engine {

namespace {

// A piece of the text with the character offset (1-based) of its start.
struct Piece {
  std::string_view text;
  std::size_t offset = 1;
};

std::size_t CharsBefore(std::string_view text, std::size_t byte) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++chars;
  }
  return chars;
}

Piece Trim(std::string_view whole, std::size_t begin, std::size_t end) {
  while (begin < end && std::isspace(static_cast<unsigned char>(whole[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(whole[end - 1]))) --end;
  return {whole.substr(begin, end - begin), CharsBefore(whole, begin) + 1};
}

std::vector<Piece> Split(std::string_view whole, std::size_t begin, std::size_t end, char sep) {
  std::vector<Piece> pieces;
  std::size_t start = begin;
  for (std::size_t i = begin; i <= end; ++i) {
    if (i == end || whole[i] == sep) {
      pieces.push_back(Trim(whole, start, i));
      start = i + 1;
    }
  }
  return pieces;
}

[[noreturn]] void Fail(std::size_t offset, const std::string& what) {
  throw InvalidMechanism(fmt::format("notation, char {}: {}", offset, what));
}

// A count of 1..kMaxLegs written as digits; 0 when `digits` is not one.
int CountOf(std::string_view digits) {
  if (digits.empty() || digits.size() > 2) return 0;
  int value = 0;
  for (char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
    value = value * 10 + (c - '0');
  }
  return value;
}

void AddLegs(std::string_view chain, std::size_t chain_offset, int copies, MechanismSpec& spec) {
  if (static_cast<int>(spec.legs.size()) + copies > kMaxLegs) {
    Fail(chain_offset, fmt::format("more than {} legs", kMaxLegs));
  }
  const LegSpec leg =
      ParseChain(chain, fmt::format("leg {} (notation char {})", spec.legs.size() + 1, chain_offset));
  for (int c = 0; c < copies; ++c) {
    LegSpec copy = leg;
    copy.label = fmt::format("leg {}", spec.legs.size() + 1);
    spec.legs.push_back(std::move(copy));
  }
}

void ParseLegs(std::string_view whole, const Piece& legs, MechanismSpec& spec) {
  if (legs.text.empty()) Fail(legs.offset, "expected legs, such as 3-U-P-S");
  const std::size_t begin = static_cast<std::size_t>(legs.text.data() - whole.data());
  const std::size_t end = begin + legs.text.size();
  // "N-CHAIN": a leading count (chains start with a joint letter).
  if (std::isdigit(static_cast<unsigned char>(legs.text.front()))) {
    const std::size_t dash = legs.text.find('-');
    const int copies = dash == std::string_view::npos ? 0 : CountOf(legs.text.substr(0, dash));
    if (copies < 1 || copies > kMaxLegs) {
      Fail(legs.offset, fmt::format("expected N-CHAIN with N in 1..{}, such as 3-U-P-S", kMaxLegs));
    }
    if (legs.text.find('+') != std::string_view::npos) {
      Fail(legs.offset, "N-CHAIN is one leg repeated; write mixed legs as CHAIN xN + CHAIN");
    }
    const Piece chain = Trim(whole, begin + dash + 1, end);
    AddLegs(chain.text, chain.offset, copies, spec);
    return;
  }
  for (const Piece& part : Split(whole, begin, end, '+')) {
    if (part.text.empty()) Fail(part.offset, "empty leg between '+'");
    // A trailing " xN" repeats the leg; chains hold no letter x.
    std::string_view chain = part.text;
    int copies = 1;
    const std::size_t x = chain.find_last_of("xX");
    if (x != std::string_view::npos) {
      copies = CountOf(chain.substr(x + 1));
      if (copies < 1 || copies > kMaxLegs) {
        Fail(part.offset + CharsBefore(part.text, x),
             fmt::format("expected xN with N in 1..{} after the chain", kMaxLegs));
      }
      chain = chain.substr(0, x);
      while (!chain.empty() && std::isspace(static_cast<unsigned char>(chain.back()))) {
        chain.remove_suffix(1);
      }
    }
    AddLegs(chain, part.offset, copies, spec);
  }
}

// The words of the relation codes 1..5 between legs (mechanism-format.md).
constexpr std::string_view kRelationWords[] = {"parallel", "perpendicular", "coaxial",
                                               "common point", "coplanar"};

// "L2.J5": leg and joint, 1-based; nullopt when `ref` is not one.
std::optional<std::pair<int, int>> JointRefOf(std::string_view ref) {
  if (ref.size() < 5 || ref[0] != 'L') return std::nullopt;
  const std::size_t dot = ref.find(".J");
  if (dot == std::string_view::npos) return std::nullopt;
  const int leg = CountOf(ref.substr(1, dot - 1));
  const std::string_view joint_digits = ref.substr(dot + 2);
  int joint = 0;
  if (joint_digits.empty() || joint_digits.size() > 2) return std::nullopt;
  for (char c : joint_digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    joint = joint * 10 + (c - '0');
  }
  if (leg < 1 || joint < 1) return std::nullopt;
  return std::pair(leg, joint);
}

// A relation between legs, "L1.J1 = L2.J1 coaxial", written into the base or
// platform matrix (k x k, made on first use).
void AddLegRelation(const Piece& piece, MechanismSpec& spec) {
  const std::size_t equals = piece.text.find('=');
  const Piece left = Trim(piece.text, 0, equals);
  const Piece right = Trim(piece.text, equals + 1, piece.text.size());
  const std::size_t space = right.text.find(' ');
  const std::string_view second = right.text.substr(0, space);
  const std::string_view word =
      space == std::string_view::npos ? std::string_view() : Trim(right.text, space, right.text.size()).text;
  const auto a = JointRefOf(left.text);
  const auto b = JointRefOf(second);
  const std::size_t at = piece.offset + left.offset - 1;
  if (!a || !b) {
    Fail(at, fmt::format("expected a relation between legs such as 'L1.J1 = L2.J1 coaxial', "
                         "found '{}'", piece.text));
  }
  const int k = static_cast<int>(spec.legs.size());
  for (const auto& [leg, joint] : {*a, *b}) {
    if (leg > k) Fail(at, fmt::format("L{}: the mechanism has {} legs", leg, k));
    const int f = static_cast<int>(spec.legs[leg - 1].joints.size());
    if (joint > f) Fail(at, fmt::format("L{}.J{}: leg {} has {} joints", leg, joint, leg, f));
  }
  if (a->first == b->first) Fail(at, "a relation between legs relates two different legs");
  const int relation =
      static_cast<int>(std::find(std::begin(kRelationWords), std::end(kRelationWords), word) -
                       std::begin(kRelationWords)) + 1;
  if (relation > 5) {
    Fail(at, fmt::format("unknown relation '{}' between legs (parallel, perpendicular, coaxial, "
                         "common point, coplanar)", word));
  }
  const auto last = [&spec](const std::pair<int, int>& ref) {
    return ref.second == static_cast<int>(spec.legs[ref.first - 1].joints.size());
  };
  bool base = a->second == 1 && b->second == 1;
  if (!base && !(last(*a) && last(*b))) {
    Fail(at, fmt::format("L{}.J{} = L{}.J{}: a relation between legs joins their first joints "
                         "(base) or their last joints (platform)",
                         a->first, a->second, b->first, b->second));
  }
  Arrangement& arrangement = base ? spec.base : spec.platform;
  if (arrangement.preset != ArrangementPreset::kMatrix) {
    if (arrangement.preset != ArrangementPreset::kGeneral) {
      Fail(at, fmt::format("{} given both as a preset and as relations between legs",
                           arrangement.where));
    }
    arrangement.preset = ArrangementPreset::kMatrix;
    arrangement.matrix.assign(k, std::vector<int>(k, 0));
  }
  int& cell = arrangement.matrix[a->first - 1][b->first - 1];
  if (cell != 0 && cell != relation) {
    Fail(at, fmt::format("L{} and L{}: {} relation given twice", a->first, b->first,
                         arrangement.where));
  }
  cell = relation;
  arrangement.matrix[b->first - 1][a->first - 1] = relation;
}

void AppendRelations(const Arrangement& arrangement, const std::vector<int>& joint_counts,
                     bool last_joint, std::string& text) {
  const auto& m = arrangement.matrix;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = i + 1; j < m.size(); ++j) {
      if (m[i][j] < 1 || m[i][j] > 5) continue;
      const int ji = last_joint ? joint_counts[i] : 1;
      const int jj = last_joint ? joint_counts[j] : 1;
      text += fmt::format(", L{}.J{} = L{}.J{} {}", i + 1, ji, j + 1, jj, kRelationWords[m[i][j] - 1]);
    }
  }
}

}  // namespace

MechanismSpec ParseMechanismNotation(std::string_view text) {
  MechanismSpec spec;
  const std::vector<Piece> pieces = Split(text, 0, text.size(), ',');
  ParseLegs(text, pieces.front(), spec);
  bool base_seen = false;
  bool platform_seen = false;
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    const Piece& piece = pieces[i];
    if (piece.text.find('=') != std::string_view::npos) {
      AddLegRelation(piece, spec);
      continue;
    }
    const std::size_t space = piece.text.find_first_of(" \t");
    const std::string_view word = piece.text.substr(0, space);
    const std::string_view name =
        space == std::string_view::npos ? std::string_view() : Trim(piece.text, space, piece.text.size()).text;
    const bool base = word == "base";
    if (!base && word != "platform") {
      Fail(piece.offset, fmt::format("expected 'base PRESET' or 'platform PRESET', found '{}'",
                                     piece.text));
    }
    bool& seen = base ? base_seen : platform_seen;
    if (seen) Fail(piece.offset, fmt::format("{} given twice", word));
    if ((base ? spec.base : spec.platform).preset == ArrangementPreset::kMatrix) {
      Fail(piece.offset, fmt::format("{} given both as a preset and as relations between legs",
                                     word));
    }
    seen = true;
    const std::optional<ArrangementPreset> preset = PresetFromName(std::string(name));
    if (!preset || *preset == ArrangementPreset::kMatrix) {
      Fail(piece.offset, fmt::format("unknown {} preset '{}' (general, parallel, coplanar, "
                                     "concurrent, orthogonal)", word, name));
    }
    Arrangement& arrangement = base ? spec.base : spec.platform;
    arrangement.preset = *preset;
  }
  return spec;
}

std::string FormatMechanismNotation(const std::vector<std::string>& chains,
                                    ArrangementPreset base, ArrangementPreset platform) {
  if (base == ArrangementPreset::kMatrix || platform == ArrangementPreset::kMatrix) return "";
  std::string text;
  const bool symmetric = std::all_of(chains.begin(), chains.end(),
                                     [&](const std::string& c) { return c == chains.front(); });
  if (chains.empty()) {
  } else if (symmetric) {
    if (chains.size() > 1) text = std::to_string(chains.size()) + "-";
    text += chains.front();
  } else {
    for (std::size_t i = 0; i < chains.size();) {
      std::size_t end = i + 1;
      while (end < chains.size() && chains[end] == chains[i]) ++end;
      if (i > 0) text += " + ";
      text += chains[i];
      if (end - i > 1) text += " x" + std::to_string(end - i);
      i = end;
    }
  }
  if (base != ArrangementPreset::kGeneral) text += std::string(", base ") + PresetName(base);
  if (platform != ArrangementPreset::kGeneral) {
    text += std::string(", platform ") + PresetName(platform);
  }
  return text;
}

std::string FormatMechanismNotation(const std::vector<std::string>& chains,
                                    const std::vector<int>& joint_counts, const Arrangement& base,
                                    const Arrangement& platform) {
  const auto preset = [](const Arrangement& a) {
    return a.preset == ArrangementPreset::kMatrix ? ArrangementPreset::kGeneral : a.preset;
  };
  std::string text = FormatMechanismNotation(chains, preset(base), preset(platform));
  if (base.preset == ArrangementPreset::kMatrix) AppendRelations(base, joint_counts, false, text);
  if (platform.preset == ArrangementPreset::kMatrix) {
    AppendRelations(platform, joint_counts, true, text);
  }
  return text;
}

}  // namespace pocsynth::engine
