// Chain notation: a hand-written scanner (the grammar is tiny) and a printer
// that emits the canonical chain of a closed leg.
#include "engine/notation/chain_notation.h"

#include <algorithm>
#include <cstddef>
#include <cctype>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"

namespace pocsynth::engine {

namespace {

struct Operator {
  std::string_view text;
  Relation relation;
};

// Longest first so that "||" is not read as two unknown characters.
constexpr Operator kOperators[] = {
    {"_|_", Relation::kPerpendicular}, {"||", Relation::kParallel},
    {"\u2225", Relation::kParallel},   {"\u22a5", Relation::kPerpendicular},
    {"-", Relation::kArbitrary},       {"/", Relation::kCoaxial},
    {"*", Relation::kCommonPoint},     {"#", Relation::kCoplanar},
};

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& label) : text_(text), label_(label) {}

  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
    }
  }
  bool AtEnd() {
    SkipSpace();
    return pos_ >= text_.size();
  }
  char Peek() {
    SkipSpace();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  void Advance(std::size_t bytes) { pos_ += bytes; }

  /// 1-based character offset of the current position (UTF-8 aware).
  int CharOffset() const { return CharOffsetAt(pos_); }
  int CharOffsetAt(std::size_t byte) const {
    // Counted on from the last call: positions only move forward, so a long
    // chain with many clauses costs linear time, not quadratic.
    if (byte < counted_bytes_) {
      counted_bytes_ = 0;
      counted_chars_ = 0;
    }
    for (; counted_bytes_ < byte && counted_bytes_ < text_.size(); ++counted_bytes_) {
      if ((static_cast<unsigned char>(text_[counted_bytes_]) & 0xC0) != 0x80) ++counted_chars_;
    }
    return counted_chars_ + 1;
  }
  std::string Where() const { return fmt::format("{}, char {}", label_, CharOffset()); }

  /// The character at the current position, for messages (whole UTF-8 char).
  std::string CurrentChar() const {
    if (pos_ >= text_.size()) return "end of chain";
    const unsigned char first = static_cast<unsigned char>(text_[pos_]);
    // Control characters would break the one-line message: show their code.
    if (first < 0x20 || first == 0x7f) return fmt::format("'U+{:04X}'", first);
    std::size_t len = 1;
    while (pos_ + len < text_.size() &&
           (static_cast<unsigned char>(text_[pos_ + len]) & 0xC0) == 0x80) {
      ++len;
    }
    return fmt::format("'{}'", text_.substr(pos_, len));
  }

  [[noreturn]] void Fail(const std::string& what) const {
    throw InvalidMechanism(fmt::format("{}: {}", Where(), what));
  }

  bool TryOperator(Relation* relation) {
    SkipSpace();
    for (const auto& op : kOperators) {
      if (text_.substr(pos_, op.text.size()) == op.text) {
        *relation = op.relation;
        pos_ += op.text.size();
        return true;
      }
    }
    return false;
  }

  int ReadIndex() {
    SkipSpace();
    if (pos_ >= text_.size() || !std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      Fail(fmt::format("expected a joint index, found {}", CurrentChar()));
    }
    // Saturate instead of overflowing: any index above 1000 is out of range
    // and the caller reports it at the index's first character.
    long value = 0;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      value = std::min(value * 10 + (text_[pos_] - '0'), 1000000L);
      ++pos_;
    }
    return static_cast<int>(value);
  }

 private:
  std::string_view text_;
  const std::string& label_;
  std::size_t pos_ = 0;
  mutable std::size_t counted_bytes_ = 0;
  mutable int counted_chars_ = 0;
};

// Appends the joints of one letter; returns false if it is not a joint letter.
bool ExpandLetter(char letter, LegSpec& leg, const std::string& where) {
  auto add = [&leg](JointType type) { leg.joints.push_back(type); };
  auto relate_last_two = [&leg, &where](Relation relation) {
    const int b = static_cast<int>(leg.joints.size()) - 1;
    leg.clauses.push_back({b - 1, b, relation, where});
  };
  switch (std::toupper(static_cast<unsigned char>(letter))) {
    case 'R': add(JointType::kRevolute); return true;
    case 'P': add(JointType::kPrismatic); return true;
    case 'C':  // cylindrical: R and P coaxial
      add(JointType::kRevolute);
      add(JointType::kPrismatic);
      relate_last_two(Relation::kCoaxial);
      return true;
    case 'U':  // universal: two perpendicular R (code 2, paper Table 1)
      add(JointType::kRevolute);
      add(JointType::kRevolute);
      relate_last_two(Relation::kPerpendicular);
      return true;
    case 'S': {  // spherical: three R through one common point
      add(JointType::kRevolute);
      add(JointType::kRevolute);
      relate_last_two(Relation::kCommonPoint);
      add(JointType::kRevolute);
      relate_last_two(Relation::kCommonPoint);
      return true;
    }
    default: return false;
  }
}

}  // namespace

LegSpec ParseChain(std::string_view chain, const std::string& leg_label) {
  LegSpec leg;
  leg.label = leg_label;
  Scanner scan(chain, leg_label);
  if (scan.AtEnd()) scan.Fail("empty chain");
  if (scan.Peek() == ';') scan.Fail("expected a joint letter before ';'");
  Relation pending = Relation::kArbitrary;
  bool expect_joint = true;
  char last_letter = 0;  // upper case, to recognise a parallelogram "Pa"
  while (!scan.AtEnd() && scan.Peek() != ';') {
    if (expect_joint) {
      const std::string where = scan.Where();
      const int first_new = static_cast<int>(leg.joints.size());
      if (!ExpandLetter(scan.Peek(), leg, where)) {
        Relation dummy;
        if (scan.TryOperator(&dummy)) {
          scan.Fail("expected a joint letter (R, P, C, U, S) before this operator");
        }
        scan.Fail(fmt::format("unknown joint letter {}", scan.CurrentChar()));
      }
      // Stop at the letter that passes the limit: the rest of a huge chain
      // is never read.
      if (static_cast<int>(leg.joints.size()) > kMaxLegJoints) {
        scan.Fail(fmt::format("{} joints so far (C, U, S expanded); a leg has at most {}",
                              leg.joints.size(), kMaxLegJoints));
      }
      if (first_new > 0) {
        leg.clauses.push_back({first_new - 1, first_new, pending, where});
      }
      last_letter = static_cast<char>(std::toupper(static_cast<unsigned char>(scan.Peek())));
      scan.Advance(1);
      expect_joint = false;
    } else {
      if (!scan.TryOperator(&pending)) {
        if (last_letter == 'P' && std::toupper(static_cast<unsigned char>(scan.Peek())) == 'A') {
          scan.Fail(
              "parallelogram joints ('Pa') are not supported: the format has R and P joints "
              "(and C, U, S), not closed sub-loops");
        }
        if (std::isalpha(static_cast<unsigned char>(scan.Peek()))) {
          scan.Fail(fmt::format("missing operator before {}", scan.CurrentChar()));
        }
        scan.Fail(fmt::format("unknown operator {}", scan.CurrentChar()));
      }
      expect_joint = true;
    }
  }
  if (expect_joint) scan.Fail("chain ends with an operator; expected a joint letter");
  const int f = static_cast<int>(leg.joints.size());
  while (!scan.AtEnd()) {
    scan.Advance(1);  // the ';'
    if (scan.AtEnd()) scan.Fail("empty clause after ';'");
    const std::string where = scan.Where();
    const int i = scan.ReadIndex();
    Relation relation;
    if (!scan.TryOperator(&relation)) {
      scan.Fail(fmt::format("unknown operator {} in clause", scan.CurrentChar()));
    }
    const std::string where_j = scan.Where();
    const int j = scan.ReadIndex();
    if (i < 1 || i > f) {
      throw InvalidMechanism(
          fmt::format("{}: joint index {} out of range 1..{}", where, i, f));
    }
    if (j < 1 || j > f) {
      throw InvalidMechanism(
          fmt::format("{}: joint index {} out of range 1..{}", where_j, j, f));
    }
    if (i == j) {
      throw InvalidMechanism(fmt::format("{}: clause relates joint {} to itself", where, i));
    }
    leg.clauses.push_back({i - 1, j - 1, relation, where});
    if (!scan.AtEnd() && scan.Peek() != ';') {
      scan.Fail(fmt::format("expected ';' or end of chain, found {}", scan.CurrentChar()));
    }
  }
  return leg;
}

std::string OperatorText(Relation relation, OperatorStyle style) {
  const bool ascii = style == OperatorStyle::kAscii;
  switch (relation) {
    case Relation::kArbitrary: return "-";
    case Relation::kParallel: return ascii ? "||" : "\u2225";
    case Relation::kPerpendicular: return ascii ? "_|_" : "\u22a5";
    case Relation::kCoaxial: return "/";
    case Relation::kCommonPoint: return "*";
    case Relation::kCoplanar: return "#";
  }
  return "?";
}

namespace {

// Whether the closure of `spec` shows `code` for (i, j). A subset of a
// consistent leg's relations can still be rejected by the closure's
// assumption that coplanar axes are in general position (the full set forces
// the parallelism that the subset lacks): then it does not give the code.
bool GivesCode(const LegSpec& spec, int i, int j, Relation code) {
  const std::optional<Closure> closed = TryCloseLeg(spec);
  return closed && closed->DisplayCode(i, j) == code;
}

}  // namespace

std::string PrintChain(const Closure& leg, OperatorStyle style) {
  const int f = leg.size();
  std::string chain;
  LegSpec rebuilt;
  for (int j = 0; j < f; ++j) {
    rebuilt.joints.push_back(leg.type(j));
    if (j > 0) {
      const Relation relation = leg.DisplayCode(j - 1, j);
      chain += OperatorText(relation, style);
      rebuilt.clauses.push_back({j - 1, j, relation, "printer"});
    }
    chain += JointLetter(leg.type(j));
  }
  // Non-neighbour clauses: strongest relations first (they imply the most),
  // each only where what is printed so far does not already give the display
  // code; then drop any clause the others imply.
  const std::size_t neighbour_clauses = rebuilt.clauses.size();
  for (Relation wanted : {Relation::kCoaxial, Relation::kParallel, Relation::kCommonPoint,
                          Relation::kPerpendicular, Relation::kCoplanar}) {
    for (int i = 0; i < f; ++i) {
      for (int j = i + 2; j < f; ++j) {
        if (leg.DisplayCode(i, j) != wanted) continue;
        if (GivesCode(rebuilt, i, j, wanted)) continue;
        rebuilt.clauses.push_back({i, j, wanted, "printer"});
      }
    }
  }
  auto gives_all_codes = [&leg, f](const LegSpec& spec) {
    const std::optional<Closure> closed = TryCloseLeg(spec);
    if (!closed) return false;  // a subset the generic-plane assumption rejects
    for (int i = 0; i < f; ++i) {
      for (int j = i + 1; j < f; ++j) {
        if (closed->DisplayCode(i, j) != leg.DisplayCode(i, j)) return false;
      }
    }
    return true;
  };
  // A coplanarity that a stronger code hides (2#4 shown as _|_) can decide
  // whether an axis joins another plane (an axis is in one plane class), so
  // the display codes alone may close to other codes: then state those too.
  if (!gives_all_codes(rebuilt)) {
    for (int i = 0; i < f; ++i) {
      for (int j = i + 1; j < f; ++j) {
        if (leg.Coplanar(i, j) && leg.DisplayCode(i, j) != Relation::kCoplanar) {
          rebuilt.clauses.push_back({i, j, Relation::kCoplanar, "printer"});
        }
      }
    }
  }
  for (std::size_t k = rebuilt.clauses.size(); k-- > neighbour_clauses;) {
    LegSpec without = rebuilt;
    without.clauses.erase(without.clauses.begin() + static_cast<std::ptrdiff_t>(k));
    if (gives_all_codes(without)) rebuilt = std::move(without);
  }
  std::vector<RelationClause> extra(rebuilt.clauses.begin() + neighbour_clauses,
                                    rebuilt.clauses.end());
  std::sort(extra.begin(), extra.end(), [](const auto& x, const auto& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  for (const auto& clause : extra) {
    chain += fmt::format("; {}{}{}", clause.a + 1, OperatorText(clause.relation, style),
                         clause.b + 1);
  }
  return chain;
}

namespace {

// One joint of the neighbour part of a chain and the operator before it.
struct ChainJoint {
  char letter = 'R';
  std::string op_before;  // empty for the first joint
};

// The neighbour part of a chain as R/P letters with their operators; nothing
// where it is not letters joined by single operators (then the chain is
// left as it is).
std::optional<std::vector<ChainJoint>> NeighbourJoints(std::string_view head) {
  std::vector<ChainJoint> joints;
  std::size_t pos = 0;
  std::string op;
  while (pos < head.size()) {
    const char c = head[pos];
    if (c == 'R' || c == 'P') {
      if (joints.empty() != op.empty()) return std::nullopt;
      joints.push_back({c, op});
      op.clear();
      ++pos;
      continue;
    }
    bool matched = false;
    for (const auto& candidate : kOperators) {
      if (head.substr(pos, candidate.text.size()) == candidate.text) {
        if (!op.empty()) return std::nullopt;
        op = std::string(candidate.text);
        pos += candidate.text.size();
        matched = true;
        break;
      }
    }
    if (!matched) return std::nullopt;
  }
  if (joints.empty() || !op.empty()) return std::nullopt;
  return joints;
}

Relation RelationOfOperator(const std::string& text) {
  for (const auto& candidate : kOperators) {
    if (candidate.text == text) return candidate.relation;
  }
  return Relation::kArbitrary;
}

// Runs of joints written as one letter: S (R*R*R), U (R_|_R), C (R||P or
// coaxial), each run free of an earlier one.
class LetterGroups {
 public:
  explicit LetterGroups(const std::vector<ChainJoint>& joints)
      : joints_(joints),
        f_(static_cast<int>(joints.size())),
        letter_at_(f_),
        group_size_(f_, 1),
        taken_(f_, 0) {
    for (int j = 0; j < f_; ++j) letter_at_[j] = joints[j].letter;
    // S first (it holds the most), then U, then C, each left to right.
    for (int j = 0; j + 2 < f_; ++j) {
      if (Revolutes(j, 3) && Op(j + 1) == Relation::kCommonPoint &&
          Op(j + 2) == Relation::kCommonPoint) {
        Take(j, 3, 'S');
      }
    }
    for (int j = 0; j + 1 < f_; ++j) {
      if (Revolutes(j, 2) && Op(j + 1) == Relation::kPerpendicular) Take(j, 2, 'U');
    }
    for (int j = 0; j + 1 < f_; ++j) {
      const Relation relation = Op(j + 1);
      if (FreeRun(j, 2) && joints_[j].letter == 'R' && joints_[j + 1].letter == 'P' &&
          (relation == Relation::kCoaxial || relation == Relation::kParallel)) {
        Take(j, 2, 'C');
      }
    }
  }

  std::string Text() const {
    std::string out;
    for (int j = 0; j < f_; j += group_size_[j]) {
      if (j > 0) out += joints_[j].op_before;
      out += letter_at_[j];
    }
    return out;
  }

 private:
  Relation Op(int j) const { return RelationOfOperator(joints_[j].op_before); }
  bool FreeRun(int first, int length) const {
    if (first + length > f_) return false;
    for (int j = first; j < first + length; ++j) {
      if (taken_[j]) return false;
    }
    return true;
  }
  bool Revolutes(int first, int length) const {
    if (!FreeRun(first, length)) return false;
    for (int j = first; j < first + length; ++j) {
      if (joints_[j].letter != 'R') return false;
    }
    return true;
  }
  void Take(int first, int length, char letter) {
    for (int j = first; j < first + length; ++j) {
      taken_[j] = 1;
      letter_at_[j] = '\0';
    }
    letter_at_[first] = letter;
    group_size_[first] = length;
  }

  const std::vector<ChainJoint>& joints_;
  int f_;
  std::vector<char> letter_at_;  // the letter that starts at joint j ('\0' inside a group)
  std::vector<int> group_size_;
  std::vector<char> taken_;
};

}  // namespace

std::string CompactChain(std::string_view chain) {
  const std::size_t clauses_at = std::min(chain.find(';'), chain.size());
  const auto joints = NeighbourJoints(chain.substr(0, clauses_at));
  if (!joints) return std::string(chain);
  return LetterGroups(*joints).Text() + std::string(chain.substr(clauses_at));
}

}  // namespace pocsynth::engine
