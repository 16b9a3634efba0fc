// Packing of mechanism rows into one integer, and leg-set JSON.
#include "catalog/row_codec.h"

#include <fmt/format.h>

#include <bit>
#include <cstdint>

#include "engine/error.h"

namespace pocsynth::catalog {
namespace {

namespace bits = code_bits;

// The enums are stored as they are: each value is the id of its row in
// schema/catalogue.sql's poc_statuses, numeric_statuses and mobility_classes
// (tests/catalog/schema_test.cc checks the names beside the ids).
static_assert(static_cast<int>(PocStatus::kDecided) == 0 &&
              static_cast<int>(PocStatus::kDegenerateLeg) == 1 &&
              static_cast<int>(PocStatus::kUndecidedGeometry) == 2);
static_assert(static_cast<int>(NumericStatus::kOk) == 0 &&
              static_cast<int>(NumericStatus::kAmbiguousRank) == 1 &&
              static_cast<int>(NumericStatus::kNoGeometry) == 2 &&
              static_cast<int>(NumericStatus::kWalkFailed) == 3);
static_assert(static_cast<int>(MobilityClass::kRegular) == 0 &&
              static_cast<int>(MobilityClass::kShaky) == 1 &&
              static_cast<int>(MobilityClass::kSingular) == 2);

void CheckRange(int value, int low, int high, const char* field) {
  if (value < low || value > high) {
    throw Error(fmt::format("mechanism row: {} {} outside the catalogue's range {}..{}", field,
                            value, low, high));
  }
}

int Arrangement(engine::ArrangementPreset preset, const char* field) {
  if (preset == engine::ArrangementPreset::kMatrix) {
    throw Error(fmt::format("mechanism row: {} given as a matrix; the catalogue stores presets only",
                            field));
  }
  return static_cast<int>(preset);
}

std::int64_t Field(std::int64_t code, int shift, int width) {
  return (code >> shift) & ((std::int64_t{1} << width) - 1);
}

}  // namespace

std::int64_t PackMechanismCode(const MechanismRow& row, int joints) {
  const int k = row.leg_count();
  CheckRange(k, 1, kMaxLegs, "leg count");
  CheckRange(joints, 1, kMaxLegs * kMaxLegJoints, "total joints");
  CheckRange(row.dof, 0, kMaxDof, "dof");
  CheckRange(row.t, 0, 3, "t");
  CheckRange(row.r, 0, 3, "r");
  if (static_cast<int>(row.loop_xi.size()) != k - 1) {
    throw Error(fmt::format("mechanism row: {} loop xi values for {} legs (expected {})",
                            row.loop_xi.size(), k, k - 1));
  }
  CheckRange(static_cast<int>(row.status), 0, 2, "status");
  std::int64_t code = PocKey(row.t, row.r, joints, k);
  code |= std::int64_t{row.dof} << bits::kDof;
  code |= std::int64_t{Arrangement(row.base, "base")} << bits::kBase;
  code |= std::int64_t{Arrangement(row.platform, "platform")} << bits::kPlatform;
  code |= std::int64_t{static_cast<int>(row.status)} << bits::kStatus;
  for (int j = 0; j < k - 1; ++j) {
    CheckRange(row.loop_xi[j], 0, 6, "loop xi");
    code |= std::int64_t{row.loop_xi[j]} << (bits::kXi + 3 * j);
  }
  if (row.numeric) {
    const NumericRow& numeric = *row.numeric;
    CheckRange(numeric.dof, 0, kMaxDof, "numeric dof");
    CheckRange(numeric.t, 0, 3, "numeric t");
    CheckRange(numeric.r, 0, 3, "numeric r");
    CheckRange(static_cast<int>(numeric.status), 0, 3, "numeric status");
    code |= std::int64_t{1} << bits::kChecked;
    code |= std::int64_t{static_cast<int>(numeric.status)} << bits::kNumericStatus;
    code |= std::int64_t{numeric.full_cycle} << bits::kFullCycle;
    code |= std::int64_t{numeric.agrees} << bits::kAgrees;
    // Stored as differences from the rules' values: zero, and so absent from
    // the stored integer's high bytes, whenever the two agree.
    code |= std::int64_t{(numeric.dof - row.dof) & 31} << bits::kNumericDof;
    code |= std::int64_t{(numeric.t - row.t) & 3} << bits::kNumericT;
    code |= std::int64_t{(numeric.r - row.r) & 3} << bits::kNumericR;
  }
  return code;
}

std::int64_t PackMotionCode(const MechanismRow& row) {
  namespace bits = motion_bits;
  const MobilityRow& m = row.mobility;
  CheckRange(static_cast<int>(m.mobility_class), 0, 2, "mobility class");
  CheckRange(m.instantaneous_dof, 0, kMaxDof, "instantaneous dof");
  CheckRange(m.instantaneous_t, 0, 3, "instantaneous t");
  CheckRange(m.instantaneous_r, 0, 3, "instantaneous r");
  CheckRange(m.internal_dof, 0, kMaxDof, "internal dof");
  std::int64_t code = std::int64_t{static_cast<int>(m.mobility_class)} << bits::kClass;
  code |= std::int64_t{m.pure} << bits::kPure;
  code |= std::int64_t{(m.instantaneous_dof - row.dof) & 31} << bits::kInstantaneousDof;
  code |= std::int64_t{(m.instantaneous_t - row.t) & 3} << bits::kInstantaneousT;
  code |= std::int64_t{(m.instantaneous_r - row.r) & 3} << bits::kInstantaneousR;
  code |= std::int64_t{m.internal_dof} << bits::kInternalDof;
  if (row.numeric) code |= std::int64_t{row.numeric->compared} << bits::kCompared;
  code |= std::int64_t{!m.decided} << bits::kUndecided;
  code |= std::int64_t{m.leaves_mode} << bits::kLeavesMode;
  code |= std::int64_t{!m.keeps_relations} << bits::kBreaksRelations;
  return code;
}

void UnpackMotionCode(std::int64_t motion, MechanismRow& row) {
  namespace bits = motion_bits;
  MobilityRow& m = row.mobility;
  m.mobility_class = static_cast<MobilityClass>(Field(motion, bits::kClass, 2));
  m.pure = Field(motion, bits::kPure, 1) != 0;
  m.instantaneous_dof = static_cast<int>((row.dof + Field(motion, bits::kInstantaneousDof, 5)) & 31);
  m.instantaneous_t = static_cast<int>((row.t + Field(motion, bits::kInstantaneousT, 2)) & 3);
  m.instantaneous_r = static_cast<int>((row.r + Field(motion, bits::kInstantaneousR, 2)) & 3);
  m.internal_dof = static_cast<int>(Field(motion, bits::kInternalDof, 5));
  m.decided = Field(motion, bits::kUndecided, 1) == 0;
  m.leaves_mode = Field(motion, bits::kLeavesMode, 1) != 0;
  m.keeps_relations = Field(motion, bits::kBreaksRelations, 1) == 0;
  if (row.numeric) row.numeric->compared = Field(motion, bits::kCompared, 1) != 0;
}

std::optional<std::int64_t> PackActuationCode(const MechanismRow& row) {
  namespace bits = actuation_bits;
  if (!row.actuation) return std::nullopt;
  const ActuationRow& a = *row.actuation;
  if (!a.decided) return std::int64_t{1} << bits::kUndecided;
  CheckRange(a.schemes, 0, kMaxStoredSchemes, "scheme count");
  const int k = row.leg_count();
  if (a.best >> (6 * k) != 0) {
    throw Error(fmt::format("mechanism row: best scheme {:#x} drives a joint beyond leg {}", a.best,
                            k));
  }
  std::int64_t positions = 0;
  bool one_per_leg = true;
  for (int l = 0; l < k; ++l) {
    const unsigned leg = static_cast<unsigned>((a.best >> (6 * l)) & 63);
    if ((leg & (leg - 1)) != 0) one_per_leg = false;  // two or more joints
    if (leg != 0) positions |= std::int64_t{std::countr_zero(leg) + 1} << (3 * l);
  }
  const int best_bits = (one_per_leg ? 3 : 6) * k;
  const std::int64_t best = one_per_leg ? positions : static_cast<std::int64_t>(a.best);
  return (std::int64_t{!one_per_leg} << bits::kMaskForm) | (best << bits::kBest) |
         (std::int64_t{a.schemes} << (bits::kBest + best_bits));
}

void UnpackActuationCode(std::optional<std::int64_t> actuation, MechanismRow& row) {
  namespace bits = actuation_bits;
  row.actuation.reset();
  if (!actuation) return;
  ActuationRow a;
  a.decided = Field(*actuation, bits::kUndecided, 1) == 0;
  const bool mask_form = Field(*actuation, bits::kMaskForm, 1) != 0;
  const int k = row.leg_count();
  const int best_bits = (mask_form ? 6 : 3) * k;
  const std::int64_t best = Field(*actuation, bits::kBest, best_bits);
  a.schemes = static_cast<int>(Field(*actuation, bits::kBest + best_bits, bits::kSchemeBits));
  if (mask_form) {
    a.best = static_cast<std::uint64_t>(best);
  } else {
    for (int l = 0; l < k; ++l) {
      const int position = static_cast<int>((best >> (3 * l)) & 7);
      if (position != 0) a.best |= std::uint64_t{1} << (6 * l + position - 1);
    }
  }
  row.actuation = a;
}

int UnpackMechanismCode(std::int64_t code, MechanismRow& row) {
  const int k = static_cast<int>(Field(code, bits::kLegCount, 3));
  row.joints = static_cast<int>(Field(code, bits::kJoints, 6));
  row.r = static_cast<int>(Field(code, bits::kR, 2));
  row.t = static_cast<int>(Field(code, bits::kT, 2));
  row.dof = static_cast<int>(Field(code, bits::kDof, 5));
  row.base = static_cast<engine::ArrangementPreset>(Field(code, bits::kBase, 3));
  row.platform = static_cast<engine::ArrangementPreset>(Field(code, bits::kPlatform, 3));
  row.status = static_cast<PocStatus>(Field(code, bits::kStatus, 2));
  row.loop_xi.clear();
  for (int j = 0; j + 1 < k; ++j) {
    row.loop_xi.push_back(static_cast<int>(Field(code, bits::kXi + 3 * j, 3)));
  }
  row.numeric.reset();
  if (Field(code, bits::kChecked, 1) != 0) {
    NumericRow numeric;
    numeric.status = static_cast<NumericStatus>(Field(code, bits::kNumericStatus, 2));
    numeric.full_cycle = Field(code, bits::kFullCycle, 1) != 0;
    numeric.agrees = Field(code, bits::kAgrees, 1) != 0;
    numeric.dof = static_cast<int>((row.dof + Field(code, bits::kNumericDof, 5)) & 31);
    numeric.t = static_cast<int>((row.t + Field(code, bits::kNumericT, 2)) & 3);
    numeric.r = static_cast<int>((row.r + Field(code, bits::kNumericR, 2)) & 3);
    row.numeric = numeric;
  }
  return k;
}

std::string FormatLegSet(std::span<const std::int64_t> legs) {
  return fmt::format("[{}]", fmt::join(legs, ","));
}

std::vector<std::int64_t> ParseLegSet(std::string_view text) {
  const auto fail = [&]() -> std::vector<std::int64_t> {
    throw Error(fmt::format("leg set '{}': expected a JSON array of leg ids", text));
  };
  std::vector<std::int64_t> legs;
  std::size_t i = 0;
  const auto skip_space = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\n' || text[i] == '\t')) ++i;
  };
  skip_space();
  if (i >= text.size() || text[i] != '[') return fail();
  ++i;
  skip_space();
  if (i < text.size() && text[i] == ']') return fail();  // a leg set is never empty
  while (true) {
    skip_space();
    if (i >= text.size() || text[i] < '0' || text[i] > '9') return fail();
    std::int64_t value = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      if (value > (INT64_MAX - 9) / 10) return fail();
      value = value * 10 + (text[i] - '0');
      ++i;
    }
    legs.push_back(value);
    skip_space();
    if (i < text.size() && text[i] == ',') {
      ++i;
      continue;
    }
    if (i < text.size() && text[i] == ']') {
      ++i;
      break;
    }
    return fail();
  }
  skip_space();
  if (i != text.size()) return fail();
  return legs;
}

}  // namespace pocsynth::catalog
