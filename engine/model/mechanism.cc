// Mechanism closure: legs' own relations, then base and platform.
#include "engine/model/mechanism.h"

#include <fmt/format.h>

#include "engine/check.h"
#include "engine/error.h"
#include "engine/model/leg_closure.h"

namespace pocsynth::engine {

namespace {

// An arrangement that cannot be stated: its message where asked for.
bool Fail(std::string* why, std::string message) {
  if (why != nullptr) *why = std::move(message);
  return false;
}

}  // namespace

namespace {

// The first joint with every other: enough for an equivalence relation.
std::vector<std::pair<int, int>> Star(const std::vector<int>& joints) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 1; i < joints.size(); ++i) pairs.push_back({joints[0], joints[i]});
  return pairs;
}

std::vector<std::pair<int, int>> AllPairs(const std::vector<int>& joints) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    for (std::size_t j = i + 1; j < joints.size(); ++j) pairs.push_back({joints[i], joints[j]});
  }
  return pairs;
}

}  // namespace

std::pair<std::vector<JointType>, std::vector<std::string>> Mechanism::Layout(
    const LegRefs& legs, std::vector<int>* offsets, bool with_names) {
  std::vector<JointType> types;
  std::vector<std::string> names;
  if (legs.empty()) throw InvalidMechanism("mechanism: no legs");
  if (legs.size() > kMaxLegs) {
    throw InvalidMechanism(fmt::format("mechanism: {} legs, at most {} are supported",
                                       legs.size(), kMaxLegs));
  }
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const std::vector<JointType>& joints = legs[l]->joints;
    if (joints.empty()) {
      throw InvalidMechanism(fmt::format("leg {}: no joints", l + 1));
    }
    if (joints.size() > kMaxLegJoints) {
      throw InvalidMechanism(fmt::format("leg {}: {} joints, at most {} are supported", l + 1,
                                         joints.size(), kMaxLegJoints));
    }
    offsets->push_back(static_cast<int>(types.size()));
    for (std::size_t j = 0; j < joints.size(); ++j) {
      types.push_back(joints[j]);
      if (with_names) names.push_back(JointRef{static_cast<int>(l), static_cast<int>(j)}.ToString());
    }
  }
  return {std::move(types), std::move(names)};
}

Closure Mechanism::MakeClosure(const LegRefs& legs, std::vector<int>* offsets) {
  auto [types, names] = Layout(legs, offsets, /*with_names=*/true);
  return Closure(std::move(types), std::move(names));
}

Mechanism::LegRefs Mechanism::RefsOf(const std::vector<LegSpec>& legs) {
  LegRefs refs;
  for (const LegSpec& leg : legs) refs.push_back(&leg);
  return refs;
}

Mechanism::LegRefs Mechanism::RefsOf(const std::vector<const ClosedLeg*>& legs) {
  LegRefs refs;
  for (const ClosedLeg* leg : legs) refs.push_back(&leg->spec);
  return refs;
}

Closure Mechanism::UnionOf(const std::vector<const ClosedLeg*>& legs) {
  std::vector<const Closure*> parts;
  for (const ClosedLeg* leg : legs) parts.push_back(&leg->clauses);
  return Closure::DisjointUnion(parts);
}

// Each leg enters as its closed matrix read back (LegFromMatrix), as the
// enumerator's and the catalogue's legs do: the closure is not independent
// of the order of its derivations (a line that joins a second coplanar
// class merges the two, one derived after the presets does not), so a chain
// whose own closure puts an axis in a coplanar class gives the mechanism of
// that closed leg, and a catalogue row's notation analyses to the row's
// mechanism. Errors of the leg itself come from CloseLeg, with the clauses'
// own positions.
Mechanism::Mechanism(MechanismSpec spec)
    : name_(std::move(spec.name)),
      owned_legs_(std::make_shared<const std::vector<LegSpec>>(std::move(spec.legs))),
      legs_(RefsOf(*owned_legs_)),
      base_(std::move(spec.base)),
      platform_(std::move(spec.platform)),
      closure_(MakeClosure(legs_, &offsets_)) {
  for (int l = 0; l < leg_count(); ++l) {
    const LegSpec closed = LegFromMatrix(ClosedMatrix(CloseLeg(leg(l))), leg(l).label);
    for (const auto& clause : closed.clauses) {
      closure_.Add(Global(l, clause.a), Global(l, clause.b), clause.relation, clause.where);
    }
  }
  std::string why;
  if (!Finish(&why)) throw InvalidMechanism(why);
}

// Layout checks the sizes (and fills offsets_) before the union is built.
Mechanism::Mechanism(Unfinished, const std::vector<const ClosedLeg*>& legs, Arrangement base,
                     Arrangement platform, std::string name)
    : name_(std::move(name)),
      legs_(RefsOf(legs)),
      base_(std::move(base)),
      platform_(std::move(platform)),
      closure_((Layout(legs_, &offsets_, /*with_names=*/false), UnionOf(legs))) {}

Mechanism::Mechanism(const std::vector<const ClosedLeg*>& legs, Arrangement base,
                     Arrangement platform, std::string name)
    : Mechanism(Unfinished{}, legs, std::move(base), std::move(platform), std::move(name)) {
  std::string why;
  if (!Finish(&why)) throw InvalidMechanism(why);
}

std::optional<Mechanism> Mechanism::TryOf(const std::vector<const ClosedLeg*>& legs,
                                          Arrangement base, Arrangement platform,
                                          std::string name, std::string* why) {
  Mechanism mechanism(Unfinished{}, legs, std::move(base), std::move(platform), std::move(name));
  if (!mechanism.Finish(why)) return std::nullopt;
  return mechanism;
}

bool Mechanism::Finish(std::string* why) {
  return TryApplyArrangement(base_, /*last_joint=*/false, why) &&
         TryApplyArrangement(platform_, /*last_joint=*/true, why) && closure_.TryFinalize(why);
}

JointRef Mechanism::RefOf(int global) const {
  for (int l = leg_count() - 1; l >= 0; --l) {
    if (global >= offsets_[l]) return {l, global - offsets_[l]};
  }
  return {0, global};
}

bool Mechanism::TryApplyArrangement(const Arrangement& arrangement, bool last_joint,
                                    std::string* why) {
  const int k = leg_count();
  if (k < 2 && arrangement.preset != ArrangementPreset::kMatrix) return true;  // nothing to relate
  std::vector<int> joints;
  for (int l = 0; l < k; ++l) joints.push_back(Global(l, last_joint ? joint_count(l) - 1 : 0));
  const std::string& where = arrangement.where;
  switch (arrangement.preset) {
    case ArrangementPreset::kGeneral:
      return true;
    case ArrangementPreset::kParallel:
      return closure_.TryAddArrangement(Star(joints), Relation::kParallel, {}, where, why);
    case ArrangementPreset::kConcurrent:
      return closure_.TryAddArrangement(Star(joints), Relation::kCommonPoint, {},
                                        where + " (concurrent)", why);
    case ArrangementPreset::kCoplanar:
      return closure_.TryAddArrangement(Star(joints), Relation::kCoplanar, AllPairs(joints),
                                        where + " (coplanar)", why);
    case ArrangementPreset::kOrthogonal:
      if (k > 3) {
        return Fail(why, fmt::format(
            "{}: preset 'orthogonal' needs at most 3 legs, the mechanism has {}", where, k));
      }
      return closure_.TryAddArrangement(AllPairs(joints), Relation::kPerpendicular, {},
                                        where + " (orthogonal)", why);
    case ArrangementPreset::kMatrix: {
      const auto& m = arrangement.matrix;
      if (static_cast<int>(m.size()) != k) {
        return Fail(why, fmt::format("{}: matrix has {} rows, the mechanism has {} legs",
                                           where, m.size(), k));
      }
      for (int i = 0; i < k; ++i) {
        if (static_cast<int>(m[i].size()) != k) {
          return Fail(why, fmt::format("{}: matrix row {} has {} entries, expected {}",
                                             where, i + 1, m[i].size(), k));
        }
      }
      for (int i = 0; i < k; ++i) {
        const int expected = JointCode(closure_.type(joints[i]));
        if (m[i][i] != 0 && m[i][i] != expected) {
          return Fail(why, fmt::format(
              "{}: row {}, column {}: joint code {} does not match leg {}'s {} joint ({})",
              where, i + 1, i + 1, m[i][i], i + 1, last_joint ? "last" : "first", expected));
        }
        for (int j = 0; j < k; ++j) {
          if (i == j) continue;
          const std::string cell = fmt::format("{}: row {}, column {}", where, i + 1, j + 1);
          if (m[i][j] < 0 || m[i][j] > 5) {
            return Fail(why, fmt::format("{}: relation code {} is not one of 0..5", cell, m[i][j]));
          }
          if (m[j][i] != m[i][j]) {
            return Fail(why, fmt::format("{}: matrix is not symmetric", cell));
          }
          if (j > i &&
              !closure_.TryAdd(joints[i], joints[j], static_cast<Relation>(m[i][j]), cell, why)) {
            return false;
          }
        }
      }
      return true;
    }
  }
  return true;
}

bool Mechanism::TryAddForced(int a, int b, Relation relation, std::string* why) {
  // On a copy: a closure that refused a relation is unusable.
  Closure closure = closure_;
  if (!closure.TryAdd(a, b, relation, "a relation the legs and arrangements force", why) ||
      !closure.TryFinalize(why)) {
    return false;
  }
  closure_ = std::move(closure);
  return true;
}

}  // namespace pocsynth::engine
