// Relation closure: union-find classes plus a fixpoint of the derived rules.
#include "engine/closure.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "engine/check.h"
#include "engine/error.h"

namespace pocsynth::engine {

namespace {

const char* RelationWord(Relation relation) {
  switch (relation) {
    case Relation::kArbitrary: return "arbitrary";
    case Relation::kParallel: return "parallel";
    case Relation::kPerpendicular: return "perpendicular";
    case Relation::kCoaxial: return "coaxial";
    case Relation::kCommonPoint: return "common point";
    case Relation::kCoplanar: return "coplanar";
  }
  return "?";
}

}  // namespace

Closure::Closure(std::vector<JointType> types, std::vector<std::string> names)
    : types_(std::move(types)),
      names_(std::move(names)),
      direction_(2 * static_cast<int>(types_.size())),
      line_(static_cast<int>(types_.size())),
      point_(static_cast<int>(types_.size())),
      plane_(static_cast<int>(types_.size())),
      in_point_(types_.size(), 0),
      in_plane_(types_.size(), 0) {
  POCSYNTH_CHECK(types_.size() == names_.size());
}

bool Closure::Coaxial(int a, int b) const {
  if (types_[a] == JointType::kRevolute && types_[b] == JointType::kRevolute) {
    return line_.Same(a, b);
  }
  return false;  // a prismatic joint has no line; coaxial means parallel
}

bool Closure::CommonPoint(int a, int b) const {
  return in_point_[a] && in_point_[b] && point_.Same(a, b);
}

bool Closure::Perpendicular(int a, int b) const {
  const int da = direction_.Find(a);
  const int db = direction_.Find(b);
  for (const auto& [x, y] : perpendicular_) {
    const int fx = direction_.Find(x);
    const int fy = direction_.Find(y);
    if ((fx == da && fy == db) || (fx == db && fy == da)) return true;
  }
  return false;
}

bool Closure::Coplanar(int a, int b) const {
  return in_plane_[a] && in_plane_[b] && plane_.Same(a, b);
}

Relation Closure::DisplayCode(int a, int b) const {
  if (Coaxial(a, b)) return Relation::kCoaxial;
  if (Parallel(a, b)) return Relation::kParallel;
  if (CommonPoint(a, b)) return Relation::kCommonPoint;
  if (Perpendicular(a, b)) return Relation::kPerpendicular;
  if (Coplanar(a, b)) return Relation::kCoplanar;
  return Relation::kArbitrary;
}

std::vector<std::pair<int, int>> Closure::PerpendicularPairs() const {
  std::set<std::pair<int, int>> pairs;
  for (const auto& [x, y] : perpendicular_) {
    const int fx = direction_.Find(x);
    const int fy = direction_.Find(y);
    pairs.insert({std::min(fx, fy), std::max(fx, fy)});
  }
  return {pairs.begin(), pairs.end()};
}

std::vector<std::pair<int, int>> Closure::NotParallelPairs() const {
  std::set<std::pair<int, int>> pairs;
  for (const auto& [x, y] : not_parallel_) {
    const int fx = direction_.Find(x);
    const int fy = direction_.Find(y);
    pairs.insert({std::min(fx, fy), std::max(fx, fy)});
  }
  return {pairs.begin(), pairs.end()};
}

void Closure::Contradiction(const std::string& where, const std::string& stated,
                            const std::string& detail) const {
  throw InvalidMechanism(
      fmt::format("{}: {} contradicts the other relations ({})", where, stated, detail));
}

bool Closure::UnionPoint(int a, int b) {
  // Only UnionPoint joins point classes and it marks both sides, so every
  // member of a class with more than one joint is marked.
  const bool changed = !in_point_[a] || !in_point_[b] || !point_.Same(a, b);
  point_.Union(a, b);
  in_point_[a] = in_point_[b] = 1;
  return changed;
}

bool Closure::UnionPlane(int a, int b) {
  const int ra = plane_.Find(a);
  const int rb = plane_.Find(b);
  const bool changed = !in_plane_[a] || !in_plane_[b] || ra != rb;
  plane_.Union(a, b);
  // The merged plane keeps one normal: join the normal nodes of both roots.
  direction_.Union(size() + ra, size() + rb);
  direction_.Union(size() + ra, size() + plane_.Find(a));
  in_plane_[a] = in_plane_[b] = 1;
  return changed;
}

void Closure::Add(int a, int b, Relation relation, const std::string& where) {
  POCSYNTH_CHECK(a >= 0 && a < size() && b >= 0 && b < size());
  const std::string stated = fmt::format("{} between {} and {}", RelationWord(relation),
                                         names_[a], names_[b]);
  if (a == b) {
    if (relation == Relation::kArbitrary) return;
    Contradiction(where, stated, "a joint cannot be related to itself");
  }
  const bool a_prismatic = types_[a] == JointType::kPrismatic;
  const bool b_prismatic = types_[b] == JointType::kPrismatic;
  switch (relation) {
    case Relation::kArbitrary:
      return;
    case Relation::kParallel:
      direction_.Union(a, b);
      break;
    case Relation::kCoaxial:
      direction_.Union(a, b);
      if (!a_prismatic && !b_prismatic) line_.Union(a, b);
      break;
    case Relation::kPerpendicular:
      perpendicular_.push_back({a, b});
      break;
    case Relation::kCommonPoint:
      if (a_prismatic || b_prismatic) {
        throw InvalidMechanism(fmt::format(
            "{}: common point with a prismatic joint has no meaning ({})", where, stated));
      }
      UnionPoint(a, b);
      break;
    case Relation::kCoplanar:
      UnionPlane(a, b);
      break;
  }
  Saturate(where, stated);
}

void Closure::RequireNotParallel(int a, int b, const std::string& where) {
  not_parallel_.push_back({a, b});
  Saturate(where, fmt::format("non-parallel {} and {}", names_[a], names_[b]));
}

bool Closure::KnownNotParallel(int x, int y) const {
  for (const auto& [a, b] : not_parallel_) {
    const int fa = direction_.Find(a);
    const int fb = direction_.Find(b);
    if ((fa == x && fb == y) || (fa == y && fb == x)) return true;
  }
  if (!assume_generic_planes_) return false;
  // Axes of one coplanar class are generic lines of that plane: not parallel
  // unless stated (the paper's 3-RRC base, written with code 5, is a
  // triangle). Only assumed in Finalize, once every stated relation is in,
  // so that the assumption never precedes a relation that contradicts it.
  for (int a = 0; a < size(); ++a) {
    if (!in_plane_[a] || direction_.Find(a) != x) continue;
    for (int b = 0; b < size(); ++b) {
      if (in_plane_[b] && direction_.Find(b) == y && plane_.Same(a, b)) return true;
    }
  }
  return false;
}

void Closure::Finalize() {
  if (assume_generic_planes_) return;
  assume_generic_planes_ = true;
  Saturate("closure",
           "the axes of each coplanar class in general position within their plane");
}

void Closure::Saturate(const std::string& where, const std::string& stated) {
  const int n = size();
  bool changed = true;
  while (changed) {
    changed = false;
    // Coaxial lines are one line: they share point and plane classes.
    for (int i = 0; i < n; ++i) {
      if (types_[i] != JointType::kRevolute) continue;
      for (int j = i + 1; j < n; ++j) {
        if (types_[j] != JointType::kRevolute || !line_.Same(i, j)) continue;
        if ((in_point_[i] || in_point_[j]) && !CommonPoint(i, j)) changed |= UnionPoint(i, j);
        if ((in_plane_[i] || in_plane_[j]) && !Coplanar(i, j)) changed |= UnionPlane(i, j);
      }
    }
    // Parallel lines through one common point are coaxial.
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (CommonPoint(i, j) && direction_.Same(i, j) && !line_.Same(i, j)) {
          line_.Union(i, j);
          changed = true;
        }
      }
    }
    // A line through a point of a plane, with its direction in the plane,
    // lies in the plane: a revolute axis that shares a common point with an
    // axis of a coplanar class and is normal to that class's normal joins
    // the class (only if it is in no other plane class: an axis belongs to
    // at most one). Only once every relation is stated (Finalize): derived
    // earlier, the membership would let a later `#` on that axis merge the
    // two planes, so the closure would depend on the order of the clauses
    // (fuzzer: `R#R*R#R; 1||3` read back from its closed matrix put R4 in
    // the plane of R1, R2).
    for (int i = 0; i < n && assume_generic_planes_; ++i) {
      if (types_[i] != JointType::kRevolute || in_plane_[i] || !in_point_[i]) continue;
      for (int j = 0; j < n; ++j) {
        if (j == i || !in_plane_[j] || !CommonPoint(i, j)) continue;
        if (Perpendicular(i, n + plane_.Find(j))) {
          UnionPlane(i, j);
          changed = true;
          break;
        }
      }
    }
    // Every member direction of a coplanar class is normal to its normal.
    for (int j = 0; j < n; ++j) {
      if (!in_plane_[j]) continue;
      const int normal = n + plane_.Find(j);
      if (!Perpendicular(j, normal)) {
        perpendicular_.push_back({j, normal});
        changed = true;
      }
    }
    // Perpendicular pairs on direction classes; a class normal to itself is
    // a contradiction (this also catches a fourth mutually perpendicular one).
    std::set<std::pair<int, int>> perpendicular;
    for (const auto& [x, y] : perpendicular_) {
      const int fx = direction_.Find(x);
      const int fy = direction_.Find(y);
      if (fx == fy) {
        Contradiction(where, stated,
                      "a direction would be perpendicular to itself");
      }
      perpendicular.insert({std::min(fx, fy), std::max(fx, fy)});
    }
    // Common normal: two classes normal to the same two non-parallel classes
    // are parallel.
    std::vector<std::vector<int>> neighbours(direction_.size());
    for (const auto& [x, y] : perpendicular) {
      neighbours[x].push_back(y);
      neighbours[y].push_back(x);
    }
    for (auto& list : neighbours) std::sort(list.begin(), list.end());
    for (int x = 0; x < direction_.size() && !changed; ++x) {
      if (neighbours[x].size() < 2) continue;
      for (int y = x + 1; y < direction_.size() && !changed; ++y) {
        if (neighbours[y].size() < 2) continue;
        std::vector<int> common;
        std::set_intersection(neighbours[x].begin(), neighbours[x].end(),
                              neighbours[y].begin(), neighbours[y].end(),
                              std::back_inserter(common));
        // X and Y normal to A and B means X || Y or A || B; only when A and
        // B are known not to be parallel is X || Y forced.
        bool forced = false;
        for (std::size_t p = 0; p < common.size() && !forced; ++p) {
          for (std::size_t q = p + 1; q < common.size() && !forced; ++q) {
            forced = perpendicular.count({std::min(common[p], common[q]),
                                          std::max(common[p], common[q])}) > 0 ||
                     KnownNotParallel(common[p], common[q]);
          }
        }
        if (forced) {
          direction_.Union(x, y);
          changed = true;
        }
      }
    }
    for (const auto& [x, y] : not_parallel_) {
      if (direction_.Same(x, y)) {
        Contradiction(where, stated,
                      fmt::format("{} and {} must not be parallel", names_[x], names_[y]));
      }
    }
  }
}

}  // namespace pocsynth::engine
