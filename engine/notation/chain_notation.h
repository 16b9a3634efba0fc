// Chain notation (mechanism-format.md section 2): parser and printer.
#pragma once

#include <string>
#include <string_view>

#include "engine/model/closure.h"
#include "engine/model/topology.h"

namespace pocsynth::engine {

/// Parses a chain such as "U-P-S" or "R_|_R-P-R_|_R; 1||5; 2||4".
/// `leg_label` ("leg 2") prefixes every message. Throws InvalidMechanism
/// naming the 1-based character offset (in characters, not bytes).
LegSpec ParseChain(std::string_view chain, const std::string& leg_label);

enum class OperatorStyle { kAscii, kUnicode };

/// The operator of a relation code in the chosen style ("||" or "∥").
std::string OperatorText(Relation relation, OperatorStyle style);

/// Canonical chain of a closed leg: expanded joints, neighbour operators from
/// the display codes, then the fewest `; i OP j` clauses (in pair order)
/// whose closure gives back every display code. Total: never throws (the
/// relation subsets it tries are closed with TryCloseLeg), so it is the one
/// canonical form, the leg generator's included.
std::string PrintChain(const Closure& leg, OperatorStyle style = OperatorStyle::kAscii);

/// The same chain with the letters a designer writes: `R*R*R` as S, then
/// `R_|_R` as U, then `R/P` or `R||P` as C (for a prismatic joint coaxial
/// means parallel, so both are a cylindrical joint), left to right, each
/// joint in at most one letter. ParseChain reads the result back to exactly
/// the joints and clauses of `chain` (the expansion of S, U and C is those
/// operators, and `; i OP j` clauses keep their expanded indices), so it is
/// a printing choice, not a new mechanism. `chain` is a chain such as
/// PrintChain writes (joint letters R and P); anything else is returned
/// unchanged.
std::string CompactChain(std::string_view chain);

}  // namespace pocsynth::engine
