// Packing of mechanism rows into one integer, and leg-set JSON.
#include "catalog/row_codec.h"

#include <fmt/format.h>

#include <bit>
#include <cstdint>

#include "engine/error.h"
#include "engine/analysis/degenerate_geometry.h"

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

// Bit k of the stored degeneracy is DegeneracyKind k.
static_assert(engine::kDegeneracyKinds == motion_bits::kDegeneracy.width &&
              static_cast<int>(engine::DegeneracyKind::kIdleJoints) == 3);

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

}  // namespace

std::string FieldSql(BitField field, std::string_view column) {
  if (field.shift == 0) return fmt::format("({} & {})", column, field.Mask());
  return fmt::format("(({} >> {}) & {})", column, field.shift, field.Mask());
}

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
  code |= bits::kDof.Put(row.dof);
  code |= bits::kBase.Put(Arrangement(row.base, "base"));
  code |= bits::kPlatform.Put(Arrangement(row.platform, "platform"));
  code |= bits::kStatus.Put(static_cast<int>(row.status));
  for (int j = 0; j < k - 1; ++j) {
    CheckRange(row.loop_xi[j], 0, 6, "loop xi");
    code |= bits::Xi(j).Put(row.loop_xi[j]);
  }
  if (row.numeric) {
    const NumericRow& numeric = *row.numeric;
    CheckRange(numeric.dof, 0, kMaxDof, "numeric dof");
    CheckRange(numeric.t, 0, 3, "numeric t");
    CheckRange(numeric.r, 0, 3, "numeric r");
    CheckRange(static_cast<int>(numeric.status), 0, 3, "numeric status");
    code |= bits::kChecked.Put(1);
    code |= bits::kNumericStatus.Put(static_cast<int>(numeric.status));
    code |= bits::kFullCycle.Put(numeric.full_cycle);
    code |= bits::kAgrees.Put(numeric.agrees);
    // Stored as differences from the rules' values: zero, and so absent from
    // the stored integer's high bytes, whenever the two agree.
    code |= bits::kNumericDof.Put((numeric.dof - row.dof) & bits::kNumericDof.Mask());
    code |= bits::kNumericT.Put((numeric.t - row.t) & bits::kNumericT.Mask());
    code |= bits::kNumericR.Put((numeric.r - row.r) & bits::kNumericR.Mask());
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
  std::int64_t code = bits::kClass.Put(static_cast<int>(m.mobility_class));
  code |= bits::kPure.Put(m.pure);
  code |= bits::kInstantaneousDof.Put((m.instantaneous_dof - row.dof) &
                                      bits::kInstantaneousDof.Mask());
  code |= bits::kInstantaneousT.Put((m.instantaneous_t - row.t) & bits::kInstantaneousT.Mask());
  code |= bits::kInstantaneousR.Put((m.instantaneous_r - row.r) & bits::kInstantaneousR.Mask());
  code |= bits::kInternalDof.Put(m.internal_dof);
  if (row.numeric) code |= bits::kCompared.Put(row.numeric->compared);
  code |= bits::kUndecided.Put(!m.decided);
  code |= bits::kLeavesMode.Put(m.leaves_mode);
  code |= bits::kBreaksRelations.Put(!m.keeps_relations);
  if (m.without_relations) {
    CheckRange(m.without_relations->dof, 0, kMaxDof, "dof without relations");
    CheckRange(m.without_relations->t, 0, 3, "t without relations");
    CheckRange(m.without_relations->r, 0, 3, "r without relations");
    code |= bits::kWithoutRelations.Put(1);
    code |= bits::kWithoutRelationsDof.Put(m.without_relations->dof);
    code |= bits::kWithoutRelationsT.Put(m.without_relations->t);
    code |= bits::kWithoutRelationsR.Put(m.without_relations->r);
  }
  if (row.degeneracy) {
    if (row.degeneracy->kinds > bits::kDegeneracy.Mask()) {
      throw Error(fmt::format("mechanism row: degeneracy kinds {:#x} outside the catalogue's {} bits",
                              row.degeneracy->kinds, bits::kDegeneracy.width));
    }
    code |= bits::kDegeneracyChecked.Put(1);
    code |= bits::kDegeneracy.Put(row.degeneracy->kinds);
  }
  return code;
}

void UnpackMotionCode(std::int64_t motion, MechanismRow& row) {
  namespace bits = motion_bits;
  MobilityRow& m = row.mobility;
  m.mobility_class = static_cast<MobilityClass>(bits::kClass.Get(motion));
  m.pure = bits::kPure.Get(motion) != 0;
  m.instantaneous_dof = static_cast<int>((row.dof + bits::kInstantaneousDof.Get(motion)) &
                                         bits::kInstantaneousDof.Mask());
  m.instantaneous_t = static_cast<int>((row.t + bits::kInstantaneousT.Get(motion)) &
                                       bits::kInstantaneousT.Mask());
  m.instantaneous_r = static_cast<int>((row.r + bits::kInstantaneousR.Get(motion)) &
                                       bits::kInstantaneousR.Mask());
  m.internal_dof = static_cast<int>(bits::kInternalDof.Get(motion));
  m.decided = bits::kUndecided.Get(motion) == 0;
  m.leaves_mode = bits::kLeavesMode.Get(motion) != 0;
  m.keeps_relations = bits::kBreaksRelations.Get(motion) == 0;
  m.without_relations.reset();
  if (bits::kWithoutRelations.Get(motion) != 0) {
    m.without_relations = engine::MotionFigures{
        static_cast<int>(bits::kWithoutRelationsDof.Get(motion)),
        static_cast<int>(bits::kWithoutRelationsT.Get(motion)),
        static_cast<int>(bits::kWithoutRelationsR.Get(motion))};
  }
  if (row.numeric) row.numeric->compared = bits::kCompared.Get(motion) != 0;
  row.degeneracy.reset();
  if (bits::kDegeneracyChecked.Get(motion) != 0) {
    row.degeneracy = DegeneracyRow{static_cast<std::uint8_t>(bits::kDegeneracy.Get(motion))};
  }
}

std::optional<std::int64_t> PackActuationCode(const MechanismRow& row) {
  namespace bits = actuation_bits;
  if (!row.actuation) return std::nullopt;
  const ActuationRow& a = *row.actuation;
  if (!a.decided) return bits::kUndecided.Put(1);
  CheckRange(a.schemes, 0, kMaxStoredSchemes, "scheme count");
  const int k = row.leg_count();
  const BitField mask_leg{0, bits::kMaskBits};
  if (a.best >> (bits::kMaskBits * k) != 0) {
    throw Error(fmt::format("mechanism row: best scheme {:#x} drives a joint beyond leg {}", a.best,
                            k));
  }
  std::int64_t positions = 0;
  bool one_per_leg = true;
  for (int l = 0; l < k; ++l) {
    const unsigned leg = static_cast<unsigned>(
        (a.best >> (bits::kMaskBits * l)) & static_cast<std::uint64_t>(mask_leg.Mask()));
    if ((leg & (leg - 1)) != 0) one_per_leg = false;  // two or more joints
    if (leg != 0) positions |= std::int64_t{std::countr_zero(leg) + 1} << (bits::kPositionBits * l);
  }
  const std::int64_t best = one_per_leg ? positions : static_cast<std::int64_t>(a.best);
  return bits::kMaskForm.Put(!one_per_leg) | bits::Best(!one_per_leg, k).Put(best) |
         bits::Schemes(!one_per_leg, k).Put(a.schemes);
}

void UnpackActuationCode(std::optional<std::int64_t> actuation, MechanismRow& row) {
  namespace bits = actuation_bits;
  row.actuation.reset();
  if (!actuation) return;
  ActuationRow a;
  a.decided = bits::kUndecided.Get(*actuation) == 0;
  const bool mask_form = bits::kMaskForm.Get(*actuation) != 0;
  const int k = row.leg_count();
  const std::int64_t best = bits::Best(mask_form, k).Get(*actuation);
  a.schemes = static_cast<int>(bits::Schemes(mask_form, k).Get(*actuation));
  if (mask_form) {
    a.best = static_cast<std::uint64_t>(best);
  } else {
    const BitField position_leg{0, bits::kPositionBits};
    for (int l = 0; l < k; ++l) {
      const int position = static_cast<int>(position_leg.Get(best >> (bits::kPositionBits * l)));
      if (position != 0) a.best |= std::uint64_t{1} << (bits::kMaskBits * l + position - 1);
    }
  }
  row.actuation = a;
}

int UnpackMechanismCode(std::int64_t code, MechanismRow& row) {
  const int k = static_cast<int>(bits::kLegCount.Get(code));
  row.joints = static_cast<int>(bits::kJoints.Get(code));
  row.r = static_cast<int>(bits::kR.Get(code));
  row.t = static_cast<int>(bits::kT.Get(code));
  row.dof = static_cast<int>(bits::kDof.Get(code));
  row.base = static_cast<engine::ArrangementPreset>(bits::kBase.Get(code));
  row.platform = static_cast<engine::ArrangementPreset>(bits::kPlatform.Get(code));
  row.status = static_cast<PocStatus>(bits::kStatus.Get(code));
  row.loop_xi.clear();
  for (int j = 0; j + 1 < k; ++j) {
    row.loop_xi.push_back(static_cast<int>(bits::Xi(j).Get(code)));
  }
  row.numeric.reset();
  if (bits::kChecked.Get(code) != 0) {
    NumericRow numeric;
    numeric.status = static_cast<NumericStatus>(bits::kNumericStatus.Get(code));
    numeric.full_cycle = bits::kFullCycle.Get(code) != 0;
    numeric.agrees = bits::kAgrees.Get(code) != 0;
    numeric.dof =
        static_cast<int>((row.dof + bits::kNumericDof.Get(code)) & bits::kNumericDof.Mask());
    numeric.t = static_cast<int>((row.t + bits::kNumericT.Get(code)) & bits::kNumericT.Mask());
    numeric.r = static_cast<int>((row.r + bits::kNumericR.Get(code)) & bits::kNumericR.Mask());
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
