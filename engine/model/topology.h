// The topology model: joints, relations between joint axes, legs and
// base/platform arrangements, as written by the user (before closure).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pocsynth::engine {

enum class JointType : std::uint8_t { kRevolute, kPrismatic };

/// Geometric relation of two joint axes; the value is the seed paper's code.
enum class Relation : std::uint8_t {
  kArbitrary = 0,
  kParallel = 1,
  kPerpendicular = 2,
  kCoaxial = 3,
  kCommonPoint = 4,
  kCoplanar = 5,
};

/// Most legs of a mechanism and joints of one leg (mechanism-format.md): the
/// screw check's fixed-size matrices hold 6 x 6 joints and the catalogue
/// packs the counts into 3 and 6 bits. Parsers stop at the first joint past
/// the limit, so that a huge input costs no more than a small one.
inline constexpr int kMaxLegs = 6;
inline constexpr int kMaxLegJoints = 6;

/// Paper's diagonal codes of the ordered topology matrix.
inline constexpr int kRevoluteCode = 8;
inline constexpr int kPrismaticCode = 9;

char JointLetter(JointType type);
int JointCode(JointType type);

/// One stated relation between joints `a` and `b` (0-based) of one leg, with
/// where it was written, so that a contradiction can name its source.
struct RelationClause {
  int a = 0;
  int b = 0;
  Relation relation = Relation::kArbitrary;
  std::string where;  ///< e.g. "leg 2, char 7"
};

/// A leg as the user wrote it: joints from base to platform and relations.
struct LegSpec {
  std::vector<JointType> joints;
  std::vector<RelationClause> clauses;
  std::string label;  ///< "leg 2", used in messages
};

enum class ArrangementPreset : std::uint8_t {
  kGeneral,
  kParallel,
  kCoplanar,
  kConcurrent,
  kOrthogonal,
  kMatrix,  ///< given as a k x k matrix
};

const char* PresetName(ArrangementPreset preset);
std::optional<ArrangementPreset> PresetFromName(const std::string& name);

/// How the first (base) or last (platform) joints of the k legs relate.
struct Arrangement {
  ArrangementPreset preset = ArrangementPreset::kGeneral;
  std::vector<std::vector<int>> matrix;  ///< k x k when preset == kMatrix
  std::string where;                     ///< "base" or "platform"
};

/// A parallel mechanism as written: legs (count already expanded), base and
/// platform arrangements.
struct MechanismSpec {
  std::string name;
  std::vector<LegSpec> legs;
  Arrangement base{ArrangementPreset::kGeneral, {}, "base"};
  Arrangement platform{ArrangementPreset::kGeneral, {}, "platform"};
};

/// Reference to joint j (0-based) of leg l (0-based), printed `L<l+1>.J<j+1>`.
struct JointRef {
  int leg = 0;
  int joint = 0;
  std::string ToString() const;
  friend bool operator==(const JointRef&, const JointRef&) = default;
};

/// Label `<t>T<r>R` with a zero part left out; "0" when both are zero.
std::string MotionLabel(int t, int r);

}  // namespace pocsynth::engine
