// Leg closure and the ordered topology matrix.
#include "engine/leg_closure.h"

#include <fmt/format.h>

#include "engine/error.h"

namespace pocsynth::engine {

Closure CloseLeg(const LegSpec& leg) {
  std::vector<std::string> names;
  for (std::size_t j = 0; j < leg.joints.size(); ++j) {
    names.push_back(fmt::format("joint {}", j + 1));
  }
  Closure closure(leg.joints, std::move(names));
  for (const auto& clause : leg.clauses) {
    closure.Add(clause.a, clause.b, clause.relation, clause.where);
  }
  closure.Finalize();
  return closure;
}

LegSpec LegFromMatrix(const TopologyMatrix& matrix, const std::string& leg_label) {
  LegSpec leg;
  leg.label = leg_label;
  const std::size_t f = matrix.size();
  if (f == 0) throw InvalidMechanism(fmt::format("{}: empty matrix", leg_label));
  if (f > kMaxLegJoints) {
    throw InvalidMechanism(fmt::format("{}: matrix has {} rows; a leg has at most {} joints",
                                       leg_label, f, kMaxLegJoints));
  }
  for (std::size_t i = 0; i < f; ++i) {
    if (matrix[i].size() != f) {
      throw InvalidMechanism(fmt::format("{}, matrix row {}: has {} entries, expected {}",
                                         leg_label, i + 1, matrix[i].size(), f));
    }
  }
  for (std::size_t i = 0; i < f; ++i) {
    const int diagonal = matrix[i][i];
    if (diagonal == kRevoluteCode) {
      leg.joints.push_back(JointType::kRevolute);
    } else if (diagonal == kPrismaticCode) {
      leg.joints.push_back(JointType::kPrismatic);
    } else {
      throw InvalidMechanism(fmt::format(
          "{}, matrix row {}, column {}: joint code {} is neither 8 (R) nor 9 (P)",
          leg_label, i + 1, i + 1, diagonal));
    }
  }
  for (std::size_t i = 0; i < f; ++i) {
    for (std::size_t j = 0; j < f; ++j) {
      if (i == j) continue;
      const int code = matrix[i][j];
      const std::string where =
          fmt::format("{}, matrix row {}, column {}", leg_label, i + 1, j + 1);
      if (code < 0 || code > 5) {
        throw InvalidMechanism(
            fmt::format("{}: relation code {} is not one of 0..5", where, code));
      }
      if (matrix[j][i] != code) {
        throw InvalidMechanism(fmt::format("{}: matrix is not symmetric ({} here, {} at row {}, column {})",
                                           where, code, matrix[j][i], j + 1, i + 1));
      }
      if (j > i && code != 0) {
        leg.clauses.push_back({static_cast<int>(i), static_cast<int>(j),
                               static_cast<Relation>(code), where});
      }
    }
  }
  return leg;
}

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
