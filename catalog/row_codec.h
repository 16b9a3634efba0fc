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

/// Bit positions of mechanisms.code; schema/catalogue.sql documents the same
/// layout and its view mechanisms_unpacked decodes it (a test checks they
/// agree).
namespace code_bits {
inline constexpr int kLegCount = 0;   // 3 bits
inline constexpr int kJoints = 3;     // 6 bits
inline constexpr int kR = 9;          // 2 bits
inline constexpr int kT = 11;         // 2 bits
inline constexpr int kPocKeyBits = 13;
inline constexpr int kDof = 13;       // 5 bits
inline constexpr int kBase = 18;      // 3 bits
inline constexpr int kPlatform = 21;  // 3 bits
inline constexpr int kStatus = 24;    // 2 bits
inline constexpr int kChecked = 26;   // 1 bit
inline constexpr int kNumericStatus = 27;  // 2 bits
inline constexpr int kFullCycle = 29;      // 1 bit
inline constexpr int kAgrees = 30;         // 1 bit
inline constexpr int kXi = 31;             // 5 x 3 bits
inline constexpr int kNumericDof = 46;     // 5 bits, minus dof, mod 32
inline constexpr int kNumericT = 51;       // 2 bits, minus t, mod 4
inline constexpr int kNumericR = 53;       // 2 bits, minus r, mod 4
}  // namespace code_bits

/// Bit positions of mechanisms.motion, the finite-mobility figures (schema
/// version 2): a regular row without internal DOF stores 0 or 4 (pure), which
/// SQLite keeps in at most one byte.
namespace motion_bits {
inline constexpr int kClass = 0;               // 2 bits, mobility_classes.id
inline constexpr int kPure = 2;                // 1 bit
inline constexpr int kInstantaneousDof = 3;    // 5 bits, minus dof, mod 32
inline constexpr int kInstantaneousT = 8;      // 2 bits, minus t, mod 4
inline constexpr int kInstantaneousR = 10;     // 2 bits, minus r, mod 4
inline constexpr int kInternalDof = 12;        // 5 bits
inline constexpr int kCompared = 17;           // 1 bit, numeric check rows only
inline constexpr int kUndecided = 18;          // 1 bit: the finite analysis did not decide
inline constexpr int kLeavesMode = 19;         // 1 bit: an operation mode the mechanism can leave
inline constexpr int kBreaksRelations = 20;    // 1 bit: no motion keeps the declared relations
}  // namespace motion_bits

/// mechanisms.motion of `row` (its mobility and finite dof, t, r). Throws
/// Error naming the field when a value is out of range.
std::int64_t PackMotionCode(const MechanismRow& row);
/// Unpacks mechanisms.motion into row.mobility; row.dof, t, r must be set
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
inline constexpr int kUndecided = 0;   // 1 bit: nothing else set
inline constexpr int kMaskForm = 1;    // 1 bit: the best scheme is a mask
inline constexpr int kBest = 2;        // 3k bits (positions) or 6k bits (mask)
inline constexpr int kSchemeBits = 16;  // the count, saturating at kMaxStoredSchemes
/// The first joint of every leg in the mask form (bits 6l, l = 0..5): a best
/// scheme within it has its motors on the base.
inline constexpr std::int64_t kFirstJointsMask = 0x41041041;
/// Positions form: position 0 or 1 in every leg (no bit of binary 110).
inline constexpr std::int64_t kBeyondFirstPositions = 0666666;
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
  return (std::int64_t{t} << code_bits::kT) | (std::int64_t{r} << code_bits::kR) |
         (std::int64_t{joints} << code_bits::kJoints) | std::int64_t{legs};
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
