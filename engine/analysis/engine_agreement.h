// Whether the POC engine and the numeric screw check agree on a mechanism.
#pragma once

#include <cstdint>

#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"

namespace pocsynth::engine {

/// Both routes decided a finite result of the declared topology: the numeric
/// rank decisions were clear (a failed walk leaves them standing), a generic
/// geometry exists, and both finite analyses decided (each is the motion that
/// keeps the declared relations, FiniteMobility).
inline bool EnginesComparable(const PocResult& poc,
                              const NumericResult& numeric) {
  return numeric.status != NumericStatus::kAmbiguousRank &&
         numeric.status != NumericStatus::kNoGeometry &&
         numeric.finite.decided &&
         poc.status != PocStatus::kUndecidedGeometry && poc.mobility.decided;
}

/// Comparable, and the finite DOF, t and r equal in both (the contract's
/// `agrees`: finite compared with finite).
inline bool EnginesAgree(const PocResult& poc, const NumericResult& numeric) {
  return EnginesComparable(poc, numeric) && poc.dof == numeric.dof &&
         poc.t == numeric.t && poc.r == numeric.r;
}

/// What a comparison of the two engines concluded: the words every command
/// prints for it (analyze and query alike).
enum class Verdict : std::uint8_t { kAgree, kDisagree, kNotCompared };

/// kNotCompared when the routes are not comparable (EnginesComparable), else
/// by `agrees`.
inline Verdict VerdictOf(bool compared, bool agrees) {
  if (!compared) return Verdict::kNotCompared;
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

/// Why the engines were not compared, for a kNotCompared verdict, from what a
/// catalogue row stores (its numeric status).
inline const char* NotComparedReason(NumericStatus status) {
  switch (status) {
    case NumericStatus::kAmbiguousRank: return "no clear rank at any sampled geometry";
    case NumericStatus::kNoGeometry: return "the relations do not fix a generic geometry";
    default:
      return "a finite mobility is undecided";
  }
}

/// The same, with both results at hand (analyze).
inline const char* NotComparedReason(const PocResult& poc, const NumericResult& numeric) {
  if (numeric.status == NumericStatus::kAmbiguousRank ||
      numeric.status == NumericStatus::kNoGeometry) {
    return NotComparedReason(numeric.status);
  }
  if (poc.status == PocStatus::kUndecidedGeometry) {
    return NotComparedReason(NumericStatus::kNoGeometry);
  }
  return "a finite mobility is undecided";
}

}  // namespace pocsynth::engine
