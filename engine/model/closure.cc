// Relation closure: union-find classes plus a fixpoint of the derived rules.
#include "engine/model/closure.h"

#include <algorithm>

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

void Closure::BitTable::Reset(int nodes) {
  words_ = (nodes + 63) / 64;
  rows_.assign(static_cast<std::size_t>(nodes) * words_, 0);
}

Closure::Closure(std::vector<JointType> types, std::vector<std::string> names)
    : Closure(std::move(types), std::move(names), {}) {}

Closure::Closure(std::vector<JointType> types, std::vector<std::string> names,
                 std::vector<int> leg_offsets)
    : types_(std::move(types)),
      names_(std::move(names)),
      leg_offsets_(std::move(leg_offsets)),
      direction_(2 * static_cast<int>(types_.size())),
      line_(static_cast<int>(types_.size())),
      point_(static_cast<int>(types_.size())),
      plane_(static_cast<int>(types_.size())),
      in_point_(types_.size(), 0),
      in_plane_(types_.size(), 0) {
  POCSYNTH_CHECK(leg_offsets_.empty() ? types_.size() == names_.size() : names_.empty());
  RebuildTables();
}

Closure Closure::DisjointUnion(const std::vector<const Closure*>& parts) {
  std::vector<JointType> types;
  std::vector<int> leg_offsets;
  for (const Closure* part : parts) {
    POCSYNTH_CHECK(!part->assume_generic_planes_);
    leg_offsets.push_back(static_cast<int>(types.size()));
    types.insert(types.end(), part->types_.begin(), part->types_.end());
  }
  // Names are formatted only for a message, not stored per joint.
  Closure out(std::move(types), {}, std::move(leg_offsets));
  const int total = out.size();
  int offset = 0;
  for (const Closure* part : parts) {
    const int n = part->size();
    // Joint nodes keep their order and stay below every normal node, so the
    // smallest member of each class is still its root.
    auto node = [&](int x) { return x < n ? offset + x : total + offset + (x - n); };
    for (int x = 0; x < 2 * n; ++x) out.direction_.SetParent(node(x), node(part->direction_.Parent(x)));
    for (int j = 0; j < n; ++j) {
      out.line_.SetParent(offset + j, offset + part->line_.Parent(j));
      out.point_.SetParent(offset + j, offset + part->point_.Parent(j));
      out.plane_.SetParent(offset + j, offset + part->plane_.Parent(j));
      out.in_point_[offset + j] = part->in_point_[j];
      out.in_plane_[offset + j] = part->in_plane_[j];
    }
    for (const auto& [x, y] : part->perpendicular_) out.perpendicular_.push_back({node(x), node(y)});
    for (const auto& [x, y] : part->not_parallel_) out.not_parallel_.push_back({node(x), node(y)});
    offset += n;
  }
  out.RebuildTables();
  return out;
}

std::string Closure::name(int j) const {
  if (leg_offsets_.empty()) return names_[j];
  int leg = static_cast<int>(leg_offsets_.size()) - 1;
  while (leg > 0 && leg_offsets_[leg] > j) --leg;
  return JointRef{leg, j - leg_offsets_[leg]}.ToString();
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
  return perpendicular_table_.Test(direction_.Find(a), direction_.Find(b));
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
  std::vector<std::pair<int, int>> pairs;
  const int nodes = direction_.size();
  for (int x = 0; x < nodes; ++x) {
    if (direction_.Find(x) != x) continue;
    for (int y = x + 1; y < nodes; ++y) {
      if (perpendicular_table_.Test(x, y)) pairs.push_back({x, y});
    }
  }
  return pairs;
}

std::vector<std::pair<int, int>> Closure::NotParallelPairs() const {
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [x, y] : not_parallel_) {
    const int fx = direction_.Find(x);
    const int fy = direction_.Find(y);
    pairs.push_back({std::min(fx, fy), std::max(fx, fy)});
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

std::string Closure::Describe(const Stated& stated) const {
  switch (stated.kind) {
    case Stated::Kind::kRelation:
      return fmt::format("{} between {} and {}", RelationWord(stated.relation),
                         name(stated.a), name(stated.b));
    case Stated::Kind::kNotParallel:
      return fmt::format("non-parallel {} and {}", name(stated.a), name(stated.b));
    case Stated::Kind::kArrangement: {
      std::string text = fmt::format("{} between", RelationWord(stated.relation));
      for (std::size_t i = 0; i < stated.pairs->size(); ++i) {
        const auto& [a, b] = (*stated.pairs)[i];
        text += fmt::format("{} {} and {}", i == 0 ? "" : ",", name(a), name(b));
      }
      return text;
    }
    case Stated::Kind::kGenericPlanes:
      break;
  }
  return "the axes of each coplanar class in general position within their plane";
}

std::string Closure::Message(const std::string& where, const Stated& stated,
                             const Conflict& conflict) const {
  switch (conflict.kind) {
    case Conflict::Kind::kPointWithPrismatic:
      return fmt::format("{}: common point with a prismatic joint has no meaning ({})", where,
                         Describe(stated));
    case Conflict::Kind::kSelfRelation:
      return Contradicts(where, stated, "a joint cannot be related to itself");
    case Conflict::Kind::kSelfPerpendicular:
      return Contradicts(where, stated, "a direction would be perpendicular to itself");
    case Conflict::Kind::kNotParallelLost:
      return Contradicts(where, stated, fmt::format("{} and {} must not be parallel",
                                                    name(conflict.x), name(conflict.y)));
    case Conflict::Kind::kNone:
      break;
  }
  return {};
}

std::string Closure::Contradicts(const std::string& where, const Stated& stated,
                                 const std::string& detail) const {
  return fmt::format("{}: {} contradicts the other relations ({})", where, Describe(stated),
                     detail);
}

bool Closure::Report(const std::string& where, const Stated& stated, const Conflict& conflict,
                     std::string* why) const {
  if (!conflict) return true;
  if (why != nullptr) *why = Message(where, stated, conflict);
  return false;
}

void Closure::ThrowOn(bool ok, const std::string& why) {
  if (!ok) throw InvalidMechanism(why);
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

bool Closure::Apply(int a, int b, Relation relation, Conflict* conflict) {
  POCSYNTH_CHECK(a >= 0 && a < size() && b >= 0 && b < size());
  if (a == b) {
    if (relation != Relation::kArbitrary) conflict->kind = Conflict::Kind::kSelfRelation;
    return false;
  }
  const bool a_prismatic = types_[a] == JointType::kPrismatic;
  const bool b_prismatic = types_[b] == JointType::kPrismatic;
  // The closure is a fixpoint after every call, so a relation that already
  // holds needs no new round (most clauses of a closed leg matrix).
  switch (relation) {
    case Relation::kArbitrary:
      return false;
    case Relation::kParallel:
      return direction_.Union(a, b);
    case Relation::kCoaxial:
      if (!a_prismatic && !b_prismatic) {
        if (line_.Same(a, b)) return false;
        line_.Union(a, b);
        direction_.Union(a, b);
        return true;
      }
      return direction_.Union(a, b);
    case Relation::kPerpendicular:
      if (Perpendicular(a, b)) return false;
      perpendicular_.push_back({a, b});
      return true;
    case Relation::kCommonPoint:
      if (a_prismatic || b_prismatic) {
        conflict->kind = Conflict::Kind::kPointWithPrismatic;
        return false;
      }
      return UnionPoint(a, b);
    case Relation::kCoplanar:
      return UnionPlane(a, b);
  }
  return false;
}

Closure::Conflict Closure::AddQuietly(int a, int b, Relation relation) {
  Conflict conflict;
  if (Apply(a, b, relation, &conflict)) return Saturate();
  return conflict;
}

bool Closure::TryAdd(int a, int b, Relation relation, const std::string& where,
                     std::string* why) {
  return Report(where, {Stated::Kind::kRelation, relation, a, b}, AddQuietly(a, b, relation),
                why);
}

void Closure::Add(int a, int b, Relation relation, const std::string& where) {
  std::string why;
  ThrowOn(TryAdd(a, b, relation, where, &why), why);
}

bool Closure::TryAddArrangement(const std::vector<std::pair<int, int>>& pairs, Relation relation,
                                const std::vector<std::pair<int, int>>& not_parallel,
                                const std::string& where, std::string* why) {
  const Stated stated{Stated::Kind::kArrangement, relation, 0, 0, &pairs};
  bool changed = false;
  for (const auto& [a, b] : pairs) {
    Conflict conflict;
    changed |= Apply(a, b, relation, &conflict);
    if (!Report(where, stated, conflict, why)) return false;
  }
  for (const auto& pair : not_parallel) not_parallel_.push_back(pair);
  if (changed || !not_parallel.empty()) return Report(where, stated, Saturate(), why);
  return true;
}

void Closure::AddArrangement(const std::vector<std::pair<int, int>>& pairs, Relation relation,
                             const std::vector<std::pair<int, int>>& not_parallel,
                             const std::string& where) {
  std::string why;
  ThrowOn(TryAddArrangement(pairs, relation, not_parallel, where, &why), why);
}

void Closure::RequireNotParallel(int a, int b, const std::string& where) {
  not_parallel_.push_back({a, b});
  std::string why;
  ThrowOn(Report(where, {Stated::Kind::kNotParallel, Relation::kArbitrary, a, b}, Saturate(),
                 &why),
          why);
}

bool Closure::TryFinalize(std::string* why) {
  if (assume_generic_planes_) return true;
  assume_generic_planes_ = true;
  return Report("closure", {Stated::Kind::kGenericPlanes}, Saturate(), why);
}

void Closure::Finalize() {
  std::string why;
  ThrowOn(TryFinalize(&why), why);
}

void Closure::RebuildTables() {
  const int nodes = direction_.size();
  perpendicular_table_.Reset(nodes);
  for (const auto& [x, y] : perpendicular_) {
    perpendicular_table_.Set(direction_.Find(x), direction_.Find(y));
  }
  not_parallel_table_.Reset(nodes);
  for (const auto& [x, y] : not_parallel_) {
    not_parallel_table_.Set(direction_.Find(x), direction_.Find(y));
  }
  if (!assume_generic_planes_) return;
  // Axes of one coplanar class are generic lines of that plane: not parallel
  // unless stated (the paper's 3-RRC base, written with code 5, is a
  // triangle). Only assumed in Finalize, once every stated relation is in,
  // so that the assumption never precedes a relation that contradicts it.
  const int n = size();
  for (int a = 0; a < n; ++a) {
    if (!in_plane_[a]) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!in_plane_[b] || !plane_.Same(a, b)) continue;
      const int x = direction_.Find(a);
      const int y = direction_.Find(b);
      if (x != y) not_parallel_table_.Set(x, y);
    }
  }
  // A line that also lies in a second plane is generic in it too: not
  // parallel to that plane's members, nor to the plane's other such lines.
  for (std::size_t k = 0; k < also_in_plane_.size(); ++k) {
    const auto& [line, member] = also_in_plane_[k];
    const int x = direction_.Find(line);
    for (int b = 0; b < n; ++b) {
      if (!in_plane_[b] || !plane_.Same(b, member)) continue;
      const int y = direction_.Find(b);
      if (x != y) not_parallel_table_.Set(x, y);
    }
    for (std::size_t m = k + 1; m < also_in_plane_.size(); ++m) {
      const auto& [other, other_member] = also_in_plane_[m];
      if (other == line || !plane_.Same(other_member, member)) continue;
      const int y = direction_.Find(other);
      if (x != y) not_parallel_table_.Set(x, y);
    }
  }
}

// Coaxial lines are one line: they share point and plane classes.
bool Closure::CoaxialLinesShareClasses() {
  const std::vector<int>& line_root = scratch_line_root_;
  const int n = size();
  bool changed = false;
  for (int i = 0; i < n; ++i) {
    if (line_root[i] < 0) continue;
    for (int j = i + 1; j < n; ++j) {
      if (line_root[j] != line_root[i]) continue;
      if ((in_point_[i] || in_point_[j]) && !CommonPoint(i, j)) changed |= UnionPoint(i, j);
      if ((in_plane_[i] || in_plane_[j]) && !Coplanar(i, j)) changed |= UnionPlane(i, j);
    }
  }
  return changed;
}

// Parallel lines through one common point are coaxial.
bool Closure::ParallelLinesThroughAPointAreCoaxial() {
  const std::vector<int>& direction_root = scratch_direction_root_;
  const std::vector<int>& line_root = scratch_line_root_;
  const std::vector<int>& point_root = scratch_point_root_;
  const int n = size();
  bool changed = false;
  for (int i = 0; i < n; ++i) {
    if (point_root[i] < 0) continue;
    for (int j = i + 1; j < n; ++j) {
      if (point_root[j] != point_root[i] || direction_root[j] != direction_root[i]) continue;
      if (line_root[j] != line_root[i] && line_.Union(i, j)) changed = true;
    }
  }
  return changed;
}

// A line through a point of a plane, with its direction in the plane, lies
// in the plane: a revolute axis that shares a common point with an axis lying
// in a coplanar class's plane and is normal to that class's normal lies in
// it. An axis in no plane class joins the class; an axis already in another
// one is recorded in also_in_plane_ (two planes meet in a line; joining would
// make them one), so that the plane's general position covers it all the
// same: else the closure would depend on a coplanarity a stronger code hides
// (fuzzer: `U_|_S_|_R; 3_|_6; 4_|_6; 6#5; 1_|_4; 2_|_4; 3#1; 1_|_5; 2#4`
// closed, but its closed matrix, without the hidden `2#4`, put R4 in the
// plane of R1, R3 and was rejected). Only once every relation is stated
// (Finalize): derived earlier, the membership would let a later `#` on that
// axis merge the two planes, so the closure would depend on the order of the
// clauses (fuzzer: `R#R*R#R; 1||3` read back from its closed matrix put R4 in
// the plane of R1, R2).
bool Closure::LinesThroughAPointOfAPlaneJoinIt() {
  if (!assume_generic_planes_) return false;
  const std::vector<int>& point_root = scratch_point_root_;
  const int n = size();
  bool changed = false;
  // Whether line i lies in the plane of `member`'s class.
  auto lies_in = [&](int i, int member) {
    if (in_plane_[i] && plane_.Same(i, member)) return true;
    for (const auto& [line, other] : also_in_plane_) {
      if (line == i && plane_.Same(other, member)) return true;
    }
    return false;
  };
  // Line i meets line `through`, which lies in the plane of `member`'s class.
  auto try_join = [&](int i, int through, int member) {
    if (!CommonPoint(i, through) || lies_in(i, member)) return;
    if (!Perpendicular(i, n + plane_.Find(member))) return;
    if (!in_plane_[i]) {
      UnionPlane(i, member);
    } else {
      also_in_plane_.push_back({i, member});
    }
    changed = true;
  };
  for (int i = 0; i < n; ++i) {
    if (types_[i] != JointType::kRevolute || point_root[i] < 0) continue;
    for (int j = 0; j < n; ++j) {
      if (j != i && in_plane_[j]) try_join(i, j, j);
    }
    for (std::size_t k = 0; k < also_in_plane_.size(); ++k) {
      const auto [line, member] = also_in_plane_[k];
      if (line != i) try_join(i, line, member);
    }
  }
  return changed;
}

// Every member direction of a coplanar class is normal to its normal.
bool Closure::PlaneMembersAreNormalToTheNormal() {
  const int n = size();
  bool changed = false;
  for (int j = 0; j < n; ++j) {
    if (!in_plane_[j]) continue;
    const int normal = n + plane_.Find(j);
    if (!Perpendicular(j, normal)) {
      perpendicular_.push_back({j, normal});
      changed = true;
    }
  }
  return changed;
}

// A class normal to itself is a contradiction (this also catches a fourth
// mutually perpendicular direction, through the common normal).
bool Closure::SelfPerpendicular() const {
  for (const auto& [x, y] : perpendicular_) {
    if (direction_.Same(x, y)) return true;
  }
  return false;
}

// Common normal: two classes normal to the same two non-parallel classes
// are parallel. X and Y normal to A and B means X || Y or A || B; only when
// A and B are known not to be parallel (perpendicular, or a coplanar preset
// or plane) is X || Y forced. Joins one pair per call (the tables go stale
// with it).
bool Closure::CommonNormalsAreParallel() {
  RebuildTables();
  const int nodes = direction_.size();
  const int words = perpendicular_table_.words();
  auto popcount = [words](const std::uint64_t* row) {
    int count = 0;
    for (int w = 0; w < words; ++w) count += __builtin_popcountll(row[w]);
    return count;
  };
  std::vector<int>& candidates = scratch_candidates_;
  candidates.clear();
  for (int x = 0; x < nodes; ++x) {
    if (popcount(perpendicular_table_.Row(x)) >= 2) candidates.push_back(x);
  }
  for (std::size_t cx = 0; cx < candidates.size(); ++cx) {
    const int x = candidates[cx];
    const std::uint64_t* px = perpendicular_table_.Row(x);
    for (std::size_t cy = cx + 1; cy < candidates.size(); ++cy) {
      const int y = candidates[cy];
      const std::uint64_t* py = perpendicular_table_.Row(y);
      bool forced = false;
      for (int w = 0; w < words && !forced; ++w) {
        std::uint64_t common = px[w] & py[w];
        while (common != 0 && !forced) {
          const int a = 64 * w + __builtin_ctzll(common);
          common &= common - 1;
          const std::uint64_t* pa = perpendicular_table_.Row(a);
          const std::uint64_t* na = not_parallel_table_.Row(a);
          for (int v = 0; v < words && !forced; ++v) {
            forced = ((pa[v] | na[v]) & px[v] & py[v]) != 0;
          }
        }
      }
      if (forced) {
        direction_.Union(x, y);
        return true;
      }
    }
  }
  return false;
}

Closure::Conflict Closure::NotParallelLost() const {
  for (const auto& [x, y] : not_parallel_) {
    if (direction_.Same(x, y)) return {Conflict::Kind::kNotParallelLost, x, y};
  }
  return {};
}

// The rules to a fixpoint. Class roots are read as of the start of a round:
// a union later in the round can only make a premise read from them miss
// (classes only grow), never hold falsely, and any union starts another
// round; actions re-check for real. The common-normal rule, the costliest,
// runs only in a round where the others changed nothing.
Closure::Conflict Closure::Saturate() {
  const int n = size();
  const int nodes = direction_.size();
  scratch_direction_root_.resize(nodes);
  scratch_line_root_.resize(n);
  scratch_point_root_.resize(n);
  scratch_plane_root_.resize(n);
  bool changed = true;
  while (changed) {
    RebuildTables();
    for (int x = 0; x < nodes; ++x) scratch_direction_root_[x] = direction_.Find(x);
    for (int j = 0; j < n; ++j) {
      scratch_line_root_[j] = types_[j] == JointType::kRevolute ? line_.Find(j) : -1 - j;
      scratch_point_root_[j] = in_point_[j] ? point_.Find(j) : -1;
      scratch_plane_root_[j] = in_plane_[j] ? plane_.Find(j) : -1;
    }
    changed = CoaxialLinesShareClasses();
    changed |= ParallelLinesThroughAPointAreCoaxial();
    changed |= LinesThroughAPointOfAPlaneJoinIt();
    changed |= PlaneMembersAreNormalToTheNormal();
    if (SelfPerpendicular()) return {Conflict::Kind::kSelfPerpendicular};
    if (!changed) changed = CommonNormalsAreParallel();
    if (const Conflict lost = NotParallelLost()) return lost;
  }
  return {};
}

}  // namespace pocsynth::engine
