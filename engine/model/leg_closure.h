// Closing one leg, and the closed ordered topology matrix (the paper's
// digital model, eq. 8) read and written. Every closing of a single leg goes
// through this one closer: a chain's clauses, a mechanism's leg, a
// generated matrix.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/closure.h"
#include "engine/model/topology.h"

namespace pocsynth::engine {

using TopologyMatrix = std::vector<std::vector<int>>;

/// The closure of one leg's own clauses, in clause order, not finalized (the
/// part a mechanism's closure starts from). Throws InvalidMechanism, naming
/// the clause's `where`, when they contradict each other.
Closure LegClauseClosure(const LegSpec& leg);

/// LegClauseClosure, finalized: the leg closed on its own. Throws
/// InvalidMechanism.
Closure CloseLeg(const LegSpec& leg);

/// CloseLeg without an exception: nothing when the clauses contradict each
/// other, with CloseLeg's message in `why` if given. For searches that close
/// many relation subsets (the chain printer).
std::optional<Closure> TryCloseLeg(const LegSpec& leg, std::string* why = nullptr);

/// CloseLeg(LegFromMatrix(matrix, "leg")) without an exception and without
/// a position string per cell: nothing when the matrix is malformed
/// (MatrixProblem) or its relations contradict each other, with the message
/// in `why` if given. For the leg generator's millions of candidates.
std::optional<Closure> TryCloseMatrix(const TopologyMatrix& matrix, std::string* why = nullptr);

/// What makes `matrix` not an ordered topology matrix of one leg (not
/// 1..kMaxLegJoints square rows, a diagonal other than 8 (R) or 9 (P), an
/// off-diagonal code outside 0..5 or not symmetric), as a one-line message
/// that starts with `leg_label` and names row and column (1-based); empty
/// when well formed. The one matrix validator: LegFromMatrix throws it.
std::string MatrixProblem(const TopologyMatrix& matrix, const std::string& leg_label);

/// Reads an f x f ordered topology matrix (diagonal 8 = R, 9 = P, off-diagonal
/// relation codes 0..5, symmetric). `leg_label` prefixes messages, which name
/// row and column (1-based). Throws InvalidMechanism with MatrixProblem's
/// message.
LegSpec LegFromMatrix(const TopologyMatrix& matrix, const std::string& leg_label);

/// Legs closed so far in this process, by any of the closers above (each
/// LegClauseClosure, CloseLeg, TryCloseLeg, TryCloseMatrix call): what a
/// test reads to show that a job closes each leg once, not per mechanism.
std::uint64_t LegClosingCount();

/// The closed matrix: diagonal joint codes, every pair its display code.
TopologyMatrix ClosedMatrix(const Closure& leg);

}  // namespace pocsynth::engine
