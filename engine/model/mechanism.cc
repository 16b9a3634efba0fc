// Mechanism closure: legs' own relations, then base and platform.
#include "engine/model/mechanism.h"

#include <fmt/format.h>

#include "engine/check.h"
#include "engine/error.h"
#include "engine/model/leg_closure.h"

namespace pocsynth::engine {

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
  ApplyArrangement(base_, /*last_joint=*/false);
  ApplyArrangement(platform_, /*last_joint=*/true);
  closure_.Finalize();
}

// Layout checks the sizes (and fills offsets_) before the union is built.
Mechanism::Mechanism(const std::vector<const ClosedLeg*>& legs, Arrangement base,
                     Arrangement platform, std::string name)
    : name_(std::move(name)),
      legs_(RefsOf(legs)),
      base_(std::move(base)),
      platform_(std::move(platform)),
      closure_((Layout(legs_, &offsets_, /*with_names=*/false), UnionOf(legs))) {
  ApplyArrangement(base_, /*last_joint=*/false);
  ApplyArrangement(platform_, /*last_joint=*/true);
  closure_.Finalize();
}

JointRef Mechanism::RefOf(int global) const {
  for (int l = leg_count() - 1; l >= 0; --l) {
    if (global >= offsets_[l]) return {l, global - offsets_[l]};
  }
  return {0, global};
}

void Mechanism::ApplyArrangement(const Arrangement& arrangement, bool last_joint) {
  const int k = leg_count();
  if (k < 2 && arrangement.preset != ArrangementPreset::kMatrix) return;  // nothing to relate
  std::vector<int> joints;
  for (int l = 0; l < k; ++l) joints.push_back(Global(l, last_joint ? joint_count(l) - 1 : 0));
  const std::string& where = arrangement.where;
  switch (arrangement.preset) {
    case ArrangementPreset::kGeneral:
      return;
    case ArrangementPreset::kParallel:
      closure_.AddArrangement(Star(joints), Relation::kParallel, {}, where);
      return;
    case ArrangementPreset::kConcurrent:
      closure_.AddArrangement(Star(joints), Relation::kCommonPoint, {}, where + " (concurrent)");
      return;
    case ArrangementPreset::kCoplanar:
      closure_.AddArrangement(Star(joints), Relation::kCoplanar, AllPairs(joints),
                              where + " (coplanar)");
      return;
    case ArrangementPreset::kOrthogonal:
      if (k > 3) {
        throw InvalidMechanism(fmt::format(
            "{}: preset 'orthogonal' needs at most 3 legs, the mechanism has {}", where, k));
      }
      closure_.AddArrangement(AllPairs(joints), Relation::kPerpendicular, {},
                              where + " (orthogonal)");
      return;
    case ArrangementPreset::kMatrix: {
      const auto& m = arrangement.matrix;
      if (static_cast<int>(m.size()) != k) {
        throw InvalidMechanism(fmt::format("{}: matrix has {} rows, the mechanism has {} legs",
                                           where, m.size(), k));
      }
      for (int i = 0; i < k; ++i) {
        if (static_cast<int>(m[i].size()) != k) {
          throw InvalidMechanism(fmt::format("{}: matrix row {} has {} entries, expected {}",
                                             where, i + 1, m[i].size(), k));
        }
      }
      for (int i = 0; i < k; ++i) {
        const int expected = JointCode(closure_.type(joints[i]));
        if (m[i][i] != 0 && m[i][i] != expected) {
          throw InvalidMechanism(fmt::format(
              "{}: row {}, column {}: joint code {} does not match leg {}'s {} joint ({})",
              where, i + 1, i + 1, m[i][i], i + 1, last_joint ? "last" : "first", expected));
        }
        for (int j = 0; j < k; ++j) {
          if (i == j) continue;
          const std::string cell = fmt::format("{}: row {}, column {}", where, i + 1, j + 1);
          if (m[i][j] < 0 || m[i][j] > 5) {
            throw InvalidMechanism(
                fmt::format("{}: relation code {} is not one of 0..5", cell, m[i][j]));
          }
          if (m[j][i] != m[i][j]) {
            throw InvalidMechanism(fmt::format("{}: matrix is not symmetric", cell));
          }
          if (j > i) {
            closure_.Add(joints[i], joints[j], static_cast<Relation>(m[i][j]), cell);
          }
        }
      }
      return;
    }
  }
}

}  // namespace pocsynth::engine
