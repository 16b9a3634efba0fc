// The packed integer of a mechanism row (mechanisms.code) and the JSON of a
// leg set: the one place that knows the bit layout of schema/catalogue.sql.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "catalog/catalogue_rows.h"

namespace pocsynth::catalog {

/// A field of a packed integer column: `width` bits from bit `shift`.
struct BitField {
  int shift = 0;
  int width = 0;
  /// The field's largest value: `width` one bits.
  constexpr std::int64_t Mask() const { return (std::int64_t{1} << width) - 1; }
  /// One past the field's highest bit, where the next field starts.
  constexpr int End() const { return shift + width; }
  /// The field's value in `packed`.
  constexpr std::int64_t Get(std::int64_t packed) const { return (packed >> shift) & Mask(); }
  /// `value`, 0..Mask(), at the field's place.
  constexpr std::int64_t Put(std::int64_t value) const { return value << shift; }
};

/// The SQL expression of `field` of the integer column `column`, written as
/// schema/catalogue.sql's views write it: "((code >> 13) & 31)", and
/// "(code & 7)" for a field at bit 0.
std::string FieldSql(BitField field, std::string_view column);

/// The fields of mechanisms.code; schema/catalogue.sql documents the same
/// layout and its view mechanisms_unpacked decodes it (a test checks they
/// agree).
namespace code_bits {
inline constexpr BitField kLegCount{0, 3};
inline constexpr BitField kJoints{3, 6};
inline constexpr BitField kR{9, 2};
inline constexpr BitField kT{11, 2};
/// mechanisms.poc_key is bits 0..kPocKeyBits - 1: t, r, joints, k.
inline constexpr int kPocKeyBits = kT.End();
inline constexpr BitField kDof{13, 5};
inline constexpr BitField kBase{18, 3};
inline constexpr BitField kPlatform{21, 3};
inline constexpr BitField kStatus{24, 2};
inline constexpr BitField kChecked{26, 1};
inline constexpr BitField kNumericStatus{27, 2};
inline constexpr BitField kFullCycle{29, 1};
inline constexpr BitField kAgrees{30, 1};
/// xi of loop j + 1, j = 0..kMaxLegs - 2.
constexpr BitField Xi(int j) { return {31 + 3 * j, 3}; }
inline constexpr BitField kNumericDof{46, 5};  // minus dof, mod 32
inline constexpr BitField kNumericT{51, 2};    // minus t, mod 4
inline constexpr BitField kNumericR{53, 2};    // minus r, mod 4

// Each field starts where the one before it ends, and holds its range.
static_assert(kLegCount.shift == 0 && kJoints.shift == kLegCount.End() &&
              kR.shift == kJoints.End() && kT.shift == kR.End() && kDof.shift == kT.End() &&
              kBase.shift == kDof.End() && kPlatform.shift == kBase.End() &&
              kStatus.shift == kPlatform.End() && kChecked.shift == kStatus.End() &&
              kNumericStatus.shift == kChecked.End() && kFullCycle.shift == kNumericStatus.End() &&
              kAgrees.shift == kFullCycle.End() && Xi(0).shift == kAgrees.End() &&
              kNumericDof.shift == Xi(kMaxLegs - 2).End() && kNumericT.shift == kNumericDof.End() &&
              kNumericR.shift == kNumericT.End() && kNumericR.End() < 64);
static_assert(kLegCount.Mask() >= kMaxLegs && kJoints.Mask() >= kMaxLegs * kMaxLegJoints &&
              kDof.Mask() == kMaxDof && kNumericDof.Mask() == kMaxDof && kT.Mask() == 3 &&
              kR.Mask() == 3 && Xi(0).Mask() >= 6);
}  // namespace code_bits

/// The fields of mechanisms.motion, the finite-mobility figures (schema
/// version 2) and the degeneracy (version 5): a rigid regular row stores 0
/// (no byte); a checked mobile row stays below bit 23, SQLite's 3-byte
/// integers, unless a rare flag (undecided, operation mode) is set.
namespace motion_bits {
inline constexpr BitField kClass{0, 2};             // mobility_classes.id
inline constexpr BitField kPure{2, 1};
inline constexpr BitField kInstantaneousDof{3, 5};  // minus dof, mod 32
inline constexpr BitField kInstantaneousT{8, 2};    // minus t, mod 4
inline constexpr BitField kInstantaneousR{10, 2};   // minus r, mod 4
inline constexpr BitField kInternalDof{12, 5};
inline constexpr BitField kCompared{17, 1};         // numeric check rows only
inline constexpr BitField kDegeneracyChecked{18, 1};  // degenerate geometry looked for (v5)
/// The kinds found, bit k = engine::DegeneracyKind k (v5). Below bit 23: a
/// checked mobile row's value keeps to SQLite's 3-byte integers.
inline constexpr BitField kDegeneracy{19, 4};
inline constexpr BitField kUndecided{23, 1};        // the finite analysis did not decide
inline constexpr BitField kLeavesMode{24, 1};       // an operation mode the mechanism can leave
inline constexpr BitField kBreaksRelations{25, 1};  // no motion keeps the declared relations
/// The closure's own motion where it differs from the declared topology's
/// (v6): a flag, then its finite dof, t and r. 0 (no bytes) on every other
/// row.
inline constexpr BitField kWithoutRelations{26, 1};
inline constexpr BitField kWithoutRelationsDof{27, 5};
inline constexpr BitField kWithoutRelationsT{32, 2};
inline constexpr BitField kWithoutRelationsR{34, 2};

static_assert(kClass.shift == 0 && kPure.shift == kClass.End() &&
              kInstantaneousDof.shift == kPure.End() &&
              kInstantaneousT.shift == kInstantaneousDof.End() &&
              kInstantaneousR.shift == kInstantaneousT.End() &&
              kInternalDof.shift == kInstantaneousR.End() &&
              kCompared.shift == kInternalDof.End() &&
              kDegeneracyChecked.shift == kCompared.End() &&
              kDegeneracy.shift == kDegeneracyChecked.End() && kDegeneracy.End() == 23 &&
              kUndecided.shift == kDegeneracy.End() && kLeavesMode.shift == kUndecided.End() &&
              kBreaksRelations.shift == kLeavesMode.End() &&
              kWithoutRelations.shift == kBreaksRelations.End() &&
              kWithoutRelationsDof.shift == kWithoutRelations.End() &&
              kWithoutRelationsT.shift == kWithoutRelationsDof.End() &&
              kWithoutRelationsR.shift == kWithoutRelationsT.End());
static_assert(kInstantaneousDof.Mask() == kMaxDof && kInternalDof.Mask() == kMaxDof);
}  // namespace motion_bits

/// mechanisms.motion of `row` (its mobility, degeneracy, finite dof, t, r). Throws
/// Error naming the field when a value is out of range.
std::int64_t PackMotionCode(const MechanismRow& row);
/// Unpacks mechanisms.motion into row.mobility and row.degeneracy; row.dof, t, r must be set
/// (UnpackMechanismCode first).
void UnpackMotionCode(std::int64_t motion, MechanismRow& row);

/// Layout of mechanisms.actuation (schema version 3; NULL when the actuation
/// was not checked): two flags, the best scheme, then the scheme count. The
/// best scheme is stored by positions (3 bits per leg: the driven joint's
/// position 1..6, 0 for none) when it drives at most one joint per leg, the
/// usual case, else as engine::PackScheme's mask (6 bits per leg); the count
/// follows it, at bit 2 + 3k (positions) or 2 + 6k (mask) for k legs, so a
/// 3-leg row's value takes 3 bytes.
namespace actuation_bits {
inline constexpr BitField kUndecided{0, 1};  // nothing else set
inline constexpr BitField kMaskForm{1, 1};   // the best scheme is a mask
inline constexpr int kBest = 2;              // where the best scheme starts
/// Bits per leg of the best scheme: the driven joint's position 0..6 in the
/// positions form; one bit per joint in the mask form (engine::PackScheme's).
inline constexpr int kPositionBits = 3;
inline constexpr int kMaskBits = kMaxLegJoints;
inline constexpr int kSchemeBits = 16;  // the count, saturating at kMaxStoredSchemes
static_assert(kMaskForm.End() == kBest && (1 << kPositionBits) > kMaxLegJoints &&
              (std::int64_t{1} << kSchemeBits) - 1 == kMaxStoredSchemes);
/// The best scheme of a row of `legs` legs, in the mask form or not.
constexpr BitField Best(bool mask_form, int legs) {
  return {kBest, (mask_form ? kMaskBits : kPositionBits) * legs};
}
/// The valid scheme count, after the best scheme.
constexpr BitField Schemes(bool mask_form, int legs) {
  return {Best(mask_form, legs).End(), kSchemeBits};
}
/// The first joint of every leg in the mask form (bits kMaskBits * l, l <
/// kMaxLegs): a best scheme within it has its motors on the base.
inline constexpr std::int64_t kFirstJointsMask = [] {
  std::int64_t mask = 0;
  for (int l = 0; l < kMaxLegs; ++l) mask |= std::int64_t{1} << (kMaskBits * l);
  return mask;
}();
/// Positions form: position 0 or 1 in every leg (no bit but the lowest).
inline constexpr std::int64_t kBeyondFirstPositions = [] {
  std::int64_t mask = 0;
  for (int l = 0; l < kMaxLegs; ++l) {
    mask |= ((std::int64_t{1} << kPositionBits) - 2) << (kPositionBits * l);
  }
  return mask;
}();
// The values schema/catalogue.sql's view writes in base_actuated.
static_assert(kFirstJointsMask == 0x41041041 && kBeyondFirstPositions == 0666666);
}  // namespace actuation_bits

/// mechanisms.actuation of `row`; nullopt (NULL) when not checked. Throws
/// Error when the best scheme names a joint beyond the row's legs.
std::optional<std::int64_t> PackActuationCode(const MechanismRow& row);
/// Unpacks mechanisms.actuation (nullopt = NULL) into row.actuation; row.legs
/// must be set (the field widths depend on the leg count).
void UnpackActuationCode(std::optional<std::int64_t> actuation, MechanismRow& row);

/// mechanisms.poc_key: the indexed low bits (t, r, joints, k), whose integer
/// order is platform motion, then simplest first.
constexpr std::int64_t PocKey(int t, int r, int joints, int legs) {
  return code_bits::kT.Put(t) | code_bits::kR.Put(r) | code_bits::kJoints.Put(joints) |
         code_bits::kLegCount.Put(legs);
}

/// Packs `row` (legs only through their count) with `joints` total joints.
/// Throws Error naming the field when a value is out of the layout's range
/// (k 1..6, joints 1..36, dof 0..31, t/r 0..3, xi 0..6, k - 1 loops,
/// preset arrangements).
std::int64_t PackMechanismCode(const MechanismRow& row, int joints);

/// Unpacks a code into `row`: every field but id and legs (joints and
/// loop_xi included); returns the leg count k.
int UnpackMechanismCode(std::int64_t code, MechanismRow& row);

/// "[7,7,7,12]": a leg set as stored in leg_sets.legs.
std::string FormatLegSet(std::span<const std::int64_t> legs);
/// Inverse of FormatLegSet; throws Error for malformed text.
std::vector<std::int64_t> ParseLegSet(std::string_view text);

}  // namespace pocsynth::catalog
