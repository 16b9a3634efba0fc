// Whether the POC engine and the numeric screw check agree on a mechanism.
#pragma once

#include <cstdint>

#include "engine/mobility.h"
#include "engine/screw_check.h"

namespace pocsynth::engine {

/// DOF, t and r equal in both, and the numeric rank decisions were clear (the
/// contract's `agrees`).
inline bool EnginesAgree(const PocResult& poc, const NumericResult& numeric) {
  return numeric.status != NumericStatus::kAmbiguousRank &&
         numeric.status != NumericStatus::kNoGeometry && poc.dof == numeric.dof &&
         poc.t == numeric.t && poc.r == numeric.r;
}

/// What a comparison of the two engines concluded: the words every command
/// prints for it (analyze and query alike).
enum class Verdict : std::uint8_t { kAgree, kDisagree, kNotCompared };

/// kNotCompared when the numeric check found no generic geometry or no clear
/// rank (nothing to compare with), else by `agrees`.
inline Verdict VerdictOf(NumericStatus status, bool agrees) {
  if (status == NumericStatus::kAmbiguousRank || status == NumericStatus::kNoGeometry) {
    return Verdict::kNotCompared;
  }
  return agrees ? Verdict::kAgree : Verdict::kDisagree;
}

/// "engines agree", "engines DISAGREE", "engines not compared".
inline const char* VerdictText(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAgree: return "engines agree";
    case Verdict::kDisagree: return "engines DISAGREE";
    case Verdict::kNotCompared: return "engines not compared";
  }
  return "?";
}

/// Why the engines were not compared, for a kNotCompared verdict.
inline const char* NotComparedReason(NumericStatus status) {
  return status == NumericStatus::kAmbiguousRank
             ? "no clear rank at any sampled geometry"
             : "the relations do not fix a generic geometry";
}

}  // namespace pocsynth::engine
