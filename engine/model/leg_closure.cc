// Leg closure and the ordered topology matrix.
#include "engine/model/leg_closure.h"

#include <array>
#include <atomic>

#include <fmt/format.h>

#include "engine/error.h"

namespace pocsynth::engine {

namespace {

// "joint 1" .. "joint 6", formatted once: a generated leg is closed millions
// of times.
std::vector<std::string> JointNames(std::size_t joints) {
  static const std::array<std::string, kMaxLegJoints> kNames = [] {
    std::array<std::string, kMaxLegJoints> names;
    for (int j = 0; j < kMaxLegJoints; ++j) names[j] = fmt::format("joint {}", j + 1);
    return names;
  }();
  std::vector<std::string> names;
  for (std::size_t j = 0; j < joints; ++j) {
    names.push_back(j < kNames.size() ? kNames[j] : fmt::format("joint {}", j + 1));
  }
  return names;
}

// Relaxed: a count, read by a test after the threads that close have joined.
std::atomic<std::uint64_t> leg_closings{0};

// The one closer: `clauses` stated in order on the joints `types`, then
// finalized if asked. Nothing at the first contradiction, its message in
// `why` if given.
std::optional<Closure> StateClauses(std::vector<JointType> types,
                                    const std::vector<RelationClause>& clauses, bool finalize,
                                    std::string* why) {
  leg_closings.fetch_add(1, std::memory_order_relaxed);
  const std::size_t joints = types.size();
  std::optional<Closure> closure(std::in_place, std::move(types), JointNames(joints));
  for (const auto& clause : clauses) {
    if (!closure->TryAdd(clause.a, clause.b, clause.relation, clause.where, why)) return {};
  }
  if (finalize && !closure->TryFinalize(why)) return {};
  return closure;
}

Closure Closed(std::optional<Closure> closure, const std::string& why) {
  if (!closure) throw InvalidMechanism(why);
  return std::move(*closure);
}

}  // namespace

Closure LegClauseClosure(const LegSpec& leg) {
  std::string why;
  return Closed(StateClauses(leg.joints, leg.clauses, /*finalize=*/false, &why), why);
}

Closure CloseLeg(const LegSpec& leg) {
  std::string why;
  return Closed(StateClauses(leg.joints, leg.clauses, /*finalize=*/true, &why), why);
}

std::optional<Closure> TryCloseLeg(const LegSpec& leg, std::string* why) {
  return StateClauses(leg.joints, leg.clauses, /*finalize=*/true, why);
}

std::optional<Closure> TryCloseMatrix(const TopologyMatrix& matrix, std::string* why) {
  static const std::string kLabel = "leg";
  if (std::string problem = MatrixProblem(matrix, kLabel); !problem.empty()) {
    if (why != nullptr) *why = std::move(problem);
    return {};
  }
  const int f = static_cast<int>(matrix.size());
  std::vector<JointType> types;
  std::vector<RelationClause> clauses;
  for (int i = 0; i < f; ++i) {
    types.push_back(matrix[i][i] == kRevoluteCode ? JointType::kRevolute : JointType::kPrismatic);
    for (int j = i + 1; j < f; ++j) {
      if (matrix[i][j] != 0) clauses.push_back({i, j, static_cast<Relation>(matrix[i][j]), kLabel});
    }
  }
  return StateClauses(std::move(types), clauses, /*finalize=*/true, why);
}

std::string MatrixProblem(const TopologyMatrix& matrix, const std::string& leg_label) {
  const std::size_t f = matrix.size();
  if (f == 0) return fmt::format("{}: empty matrix", leg_label);
  if (f > kMaxLegJoints) {
    return fmt::format("{}: matrix has {} rows; a leg has at most {} joints", leg_label, f,
                       kMaxLegJoints);
  }
  for (std::size_t i = 0; i < f; ++i) {
    if (matrix[i].size() != f) {
      return fmt::format("{}, matrix row {}: has {} entries, expected {}", leg_label, i + 1,
                         matrix[i].size(), f);
    }
  }
  for (std::size_t i = 0; i < f; ++i) {
    const int diagonal = matrix[i][i];
    if (diagonal != kRevoluteCode && diagonal != kPrismaticCode) {
      return fmt::format("{}, matrix row {}, column {}: joint code {} is neither 8 (R) nor 9 (P)",
                         leg_label, i + 1, i + 1, diagonal);
    }
  }
  for (std::size_t i = 0; i < f; ++i) {
    for (std::size_t j = 0; j < f; ++j) {
      if (i == j) continue;
      const int code = matrix[i][j];
      if (code < 0 || code > 5) {
        return fmt::format("{}, matrix row {}, column {}: relation code {} is not one of 0..5",
                           leg_label, i + 1, j + 1, code);
      }
      if (matrix[j][i] != code) {
        return fmt::format(
            "{}, matrix row {}, column {}: matrix is not symmetric ({} here, {} at row {}, "
            "column {})",
            leg_label, i + 1, j + 1, code, matrix[j][i], j + 1, i + 1);
      }
    }
  }
  return {};
}

LegSpec LegFromMatrix(const TopologyMatrix& matrix, const std::string& leg_label) {
  if (std::string problem = MatrixProblem(matrix, leg_label); !problem.empty()) {
    throw InvalidMechanism(problem);
  }
  LegSpec leg;
  leg.label = leg_label;
  const std::size_t f = matrix.size();
  for (std::size_t i = 0; i < f; ++i) {
    leg.joints.push_back(matrix[i][i] == kRevoluteCode ? JointType::kRevolute
                                                       : JointType::kPrismatic);
  }
  for (std::size_t i = 0; i < f; ++i) {
    for (std::size_t j = i + 1; j < f; ++j) {
      if (matrix[i][j] == 0) continue;
      leg.clauses.push_back({static_cast<int>(i), static_cast<int>(j),
                             static_cast<Relation>(matrix[i][j]),
                             fmt::format("{}, matrix row {}, column {}", leg_label, i + 1, j + 1)});
    }
  }
  return leg;
}

std::uint64_t LegClosingCount() { return leg_closings.load(std::memory_order_relaxed); }

TopologyMatrix ClosedMatrix(const Closure& leg) {
  const int f = leg.size();
  TopologyMatrix matrix(f, std::vector<int>(f, 0));
  for (int i = 0; i < f; ++i) {
    matrix[i][i] = JointCode(leg.type(i));
    for (int j = 0; j < f; ++j) {
      if (i != j) matrix[i][j] = static_cast<int>(leg.DisplayCode(i, j));
    }
  }
  return matrix;
}

}  // namespace pocsynth::engine
