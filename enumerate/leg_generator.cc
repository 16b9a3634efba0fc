// The leg generator's search: joint by joint, every valid leg
// (leg_check.h) once, in the order of LegOrder.
#include "enumerate/leg_generator.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/notation/chain_notation.h"

namespace pocsynth::enumerate {

using engine::Closure;
using engine::JointType;
using engine::Relation;
using engine::TopologyMatrix;
using keeping_rules::IsRevolute;
using leg_validity::Evaluate;
using leg_validity::Evaluation;

bool LegOrder(const TopologyMatrix& a, const TopologyMatrix& b) {
  if (a.size() != b.size()) return a.size() < b.size();
  return a < b;
}

// ---------------------------------------------------------------------------
// Generation: joint by joint. The first k joints of a valid leg are a closed,
// consistent, non-degenerate matrix whose pairwise direction and coaxial
// relations are keepable (Evaluate's `extendable`): closure only adds
// relations as joints are added, so the k x k block of a closed matrix shows
// what the closure of that block shows; a rank of k columns cannot exceed
// the generic rank of their own closure; and those pairwise rules depend on
// the parallels of the joints between only (the way round: on those known,
// later joints fill a gap in the middle). So every valid leg is reached from
// its first joints by choosing the next joint's type and its row of codes,
// and each leg once (its first joints and last row are unique).
//
// Pruning by construction, all of it exact:
//  - the row is chosen code by code from the last neighbour down, and a code
//    is tried only if a closed row can show it next to the codes already
//    chosen (a parallel class relates to the new joint as one, coaxial lines
//    and point and plane classes merge), and only if the joints between
//    allow a relation of that kind (Rule D, the coaxial rule, and for a
//    point or plane of two revolutes a fixer for each revolute between);
//  - codes that make a leg degenerate are never tried (two coaxial R, two
//    parallel P, a fourth P), and the whole row must keep every direction
//    pair, along the leg or the way round, before it is closed;
//  - on the last joint count the geometric realisation is skipped for rows
//    that fail for a combinatorial reason.
// Class relations (common point, coplanar) and the canonical form are
// decided on the whole leg only: a later joint may join a class, or make a
// joint between two members a fixer (see Evaluate).
// ---------------------------------------------------------------------------

namespace {

// Codes a pair of a valid leg can show: coaxial needs two R (with a P it
// shows parallel), and two coaxial R have one twist (degenerate); common
// point needs two R; two parallel P are degenerate.
bool CodeFits(int code, bool revolute_a, bool revolute_b) {
  if (code == static_cast<int>(Relation::kCoaxial)) return false;
  if (revolute_a && revolute_b) return true;
  if (code == static_cast<int>(Relation::kCommonPoint)) return false;
  return revolute_a || revolute_b || code != static_cast<int>(Relation::kParallel);
}

class Generator {
 public:
  Generator(int max_joints, GenerationStats* stats) : max_joints_(max_joints), stats_(stats) {}

  void Run() {
    for (JointType type : {JointType::kRevolute, JointType::kPrismatic}) {
      Consider(TopologyMatrix{{engine::JointCode(type)}});
    }
  }

  std::vector<GeneratedLeg>& legs() { return legs_; }

 private:
  void Consider(const TopologyMatrix& matrix) {
    const int f = static_cast<int>(matrix.size());
    ++stats_->candidates_by_joints[f];
    const Evaluation evaluation = Evaluate(matrix, /*need_extendable=*/f < max_joints_);
    ++stats_->candidates_by_status[static_cast<int>(evaluation.check.status)];
    // Emitted and extended from the closure the check built: a matrix is
    // closed once.
    if (evaluation.check.status == LegStatus::kValid) Emit(matrix, evaluation);
    if (evaluation.extendable && f < max_joints_) {
      ++stats_->prefixes_by_joints[f];
      ++stats_->prefixes_by_status[static_cast<int>(evaluation.check.status)];
      Extend(matrix, *evaluation.closure);
    }
  }

  void Emit(const TopologyMatrix& matrix, const Evaluation& evaluation) {
    GeneratedLeg leg;
    leg.matrix = matrix;
    leg.chain = engine::PrintChain(*evaluation.closure);
    leg.joint_count = static_cast<int>(matrix.size());
    leg.leg_invariant = evaluation.check.leg_invariant;
    leg.t = evaluation.check.t;
    leg.r = evaluation.check.r;
    ++stats_->legs_by_joints[leg.joint_count];
    legs_.push_back(std::move(leg));
  }

  void Extend(const TopologyMatrix& parent, const Closure& closure) {
    const int k = static_cast<int>(parent.size());
    // Direction pairs of the prefix lost along the leg: kept only the way
    // round, where the new joint will stand (see PrefixPairsKeepable).
    std::vector<std::pair<int, int>> round_pairs;
    for (int a = 0; a < k; ++a) {
      for (int b = a + 2; b < k; ++b) {
        if (!closure.Parallel(a, b) && !closure.Perpendicular(a, b)) continue;
        if (!keeping_rules::DirectionPairKeptAlong(closure, a, b)) round_pairs.push_back({a, b});
      }
    }
    int prismatics = 0;
    for (int i = 0; i < k; ++i) prismatics += !IsRevolute(closure, i);
    for (JointType type : {JointType::kRevolute, JointType::kPrismatic}) {
      if (type == JointType::kPrismatic && prismatics == 3) continue;  // 4 P: degenerate
      TopologyMatrix matrix(k + 1, std::vector<int>(k + 1, 0));
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) matrix[i][j] = parent[i][j];
      }
      matrix[k][k] = engine::JointCode(type);
      Row row{closure, type == JointType::kRevolute, round_pairs, matrix};
      ChooseRow(row, k - 1);
    }
  }

  struct Row {
    const Closure& parent;
    bool revolute;  // the new joint
    const std::vector<std::pair<int, int>>& round_pairs;
    TopologyMatrix& matrix;
    int code(int i) const { return matrix[parent.size()][i]; }
  };

  // Chooses the code between the new joint k and joint j, for j = k-1 down
  // to 0, keeping only codes that a closed, keepable row can show.
  void ChooseRow(Row& row, int j) {
    const int k = row.parent.size();
    if (j < 0) {
      if (RowKeepable(row)) Consider(row.matrix);
      return;
    }
    const bool revolute_j = IsRevolute(row.parent, j);
    for (int code = 0; code <= 5; ++code) {
      if (!CodeFits(code, row.revolute, revolute_j)) continue;
      if (!RowConsistent(row, j, code)) continue;
      if (j < k - 1 && !NonNeighbourPossible(row, j, code)) continue;
      row.matrix[k][j] = row.matrix[j][k] = code;
      ChooseRow(row, j - 1);
    }
    row.matrix[k][j] = row.matrix[j][k] = 0;
  }

  static bool ParallelCode(int code) {
    return code == static_cast<int>(Relation::kParallel) ||
           code == static_cast<int>(Relation::kCoaxial);
  }

  // What a code says of two directions: parallel (1, 3), perpendicular (2),
  // perhaps perpendicular (4: common point shows over perpendicular), neither
  // (0, 5: perpendicular would show over coplanar).
  enum class DirectionState : std::uint8_t { kParallel, kPerpendicular, kMaybe, kNeither };
  static DirectionState StateOf(int code) {
    switch (static_cast<Relation>(code)) {
      case Relation::kParallel:
      case Relation::kCoaxial: return DirectionState::kParallel;
      case Relation::kPerpendicular: return DirectionState::kPerpendicular;
      case Relation::kCommonPoint: return DirectionState::kMaybe;
      default: return DirectionState::kNeither;
    }
  }
  static bool StatesAgree(DirectionState x, DirectionState y) {
    if (x == DirectionState::kParallel || y == DirectionState::kParallel) return x == y;
    return x == y || x == DirectionState::kMaybe || y == DirectionState::kMaybe;
  }

  // Necessary conditions for the row to close to itself, between the code to
  // j and each code already chosen (to i > j): the closure would otherwise
  // merge classes of the prefix, or show another code for the new joint.
  static bool RowConsistent(const Row& row, int j, int code) {
    const Closure& parent = row.parent;
    const int k = parent.size();
    const auto is = [](int value, Relation relation) { return value == static_cast<int>(relation); };
    for (int i = j + 1; i < k; ++i) {
      const int other = row.code(i);
      const int between = row.matrix[i][j];  // the prefix's code of i and j
      // Directions: a parallel class relates to the new joint as one.
      if (ParallelCode(code) && ParallelCode(other) && !parent.Parallel(i, j)) return false;
      if (parent.Parallel(i, j) && !StatesAgree(StateOf(code), StateOf(other))) return false;
      if (ParallelCode(code) && parent.Perpendicular(i, j) &&
          StateOf(other) != DirectionState::kPerpendicular && StateOf(other) != DirectionState::kMaybe) {
        return false;
      }
      if (ParallelCode(other) && parent.Perpendicular(i, j) &&
          StateOf(code) != DirectionState::kPerpendicular && StateOf(code) != DirectionState::kMaybe) {
        return false;
      }
      // Lines: coaxial is an equivalence; coaxial lines share point and
      // plane classes.
      if (is(code, Relation::kCoaxial) && is(other, Relation::kCoaxial) && !parent.Coaxial(i, j)) {
        return false;
      }
      if (parent.Coaxial(i, j) && is(code, Relation::kCoaxial) != is(other, Relation::kCoaxial)) {
        return false;
      }
      // Common point: joining two axes' classes merges them.
      const bool point_code = is(code, Relation::kCommonPoint) || is(code, Relation::kCoaxial);
      const bool point_other = is(other, Relation::kCommonPoint) || is(other, Relation::kCoaxial);
      if (is(code, Relation::kCommonPoint) && is(other, Relation::kCommonPoint) &&
          !is(between, Relation::kCommonPoint) && !is(between, Relation::kCoaxial)) {
        return false;
      }
      if (parent.CommonPoint(i, j) && (point_code != point_other)) return false;
      // Coplanar: the same; every code shows over coplanar except arbitrary.
      if (is(code, Relation::kCoplanar) && is(other, Relation::kCoplanar) && between == 0) return false;
      const bool plane_code = is(code, Relation::kCoplanar) || is(code, Relation::kCoaxial);
      const bool plane_other = is(other, Relation::kCoplanar) || is(other, Relation::kCoaxial);
      if (parent.Coplanar(i, j) && ((plane_code && other == 0) || (plane_other && code == 0))) {
        return false;
      }
    }
    return true;
  }

  // Necessary conditions from the keeping rules for a code between j and the
  // new joint k across the joints j+1..k-1, whose codes to k are chosen.
  static bool NonNeighbourPossible(const Row& row, int j, int code) {
    const Closure& parent = row.parent;
    const int k = parent.size();
    const auto is = [](int value, Relation relation) { return value == static_cast<int>(relation); };
    switch (static_cast<Relation>(code)) {
      case Relation::kArbitrary:
        return true;
      case Relation::kParallel: {
        // Rule D with both ends parallel: every revolute between is parallel
        // to j, or, the way round, every revolute before j is.
        bool along = true;
        for (int i = j + 1; i < k && along; ++i) along = !IsRevolute(parent, i) || parent.Parallel(i, j);
        if (along) return true;
        for (int i = 0; i < j; ++i) {
          if (IsRevolute(parent, i) && !parent.Parallel(i, j)) return false;
        }
        return true;
      }
      case Relation::kCoaxial:
        for (int i = j + 1; i < k; ++i) {
          const bool fixes = IsRevolute(parent, i) ? parent.Coaxial(i, j) : parent.Parallel(i, j);
          if (!fixes) return false;
        }
        return true;
      case Relation::kPerpendicular:
        return true;  // the way round needs the codes to 0..j-1: RowKeepable
      case Relation::kCommonPoint:
      case Relation::kCoplanar: {
        // Two revolutes on different lines make a positional class, kept only
        // along the leg: every revolute between fixes j's line (coaxial with
        // j, or parallel for a plane), the new joint's, or the class's point
        // or plane (in j's point class, or normal to both). P joints may
        // slide along a member or the plane: not judged here.
        if (!row.revolute || !IsRevolute(parent, j)) return true;
        const bool point = is(code, Relation::kCommonPoint);
        for (int i = j + 1; i < k; ++i) {
          if (!IsRevolute(parent, i)) continue;
          const int to_j = row.matrix[i][j];
          const int to_new = row.code(i);
          bool fixes;
          if (point) {
            fixes = is(to_j, Relation::kCoaxial) || is(to_j, Relation::kCommonPoint) ||
                    is(to_new, Relation::kCoaxial) || is(to_new, Relation::kCommonPoint) ||
                    (is(to_j, Relation::kPerpendicular) && is(to_new, Relation::kPerpendicular));
          } else {
            const DirectionState sj = StateOf(to_j);
            const DirectionState sn = StateOf(to_new);
            fixes = sj == DirectionState::kParallel || sn == DirectionState::kParallel ||
                    ((sj == DirectionState::kPerpendicular || sj == DirectionState::kMaybe) &&
                     (sn == DirectionState::kPerpendicular || sn == DirectionState::kMaybe));
          }
          if (!fixes) return false;
        }
        return true;
      }
    }
    return true;
  }

  // The whole row: every direction pair that is lost along the leg must still
  // be possible the way round (Rule D on the joints known), for the new
  // joint's pairs and for the prefix's (the new joint is on their way round).
  static bool RowKeepable(const Row& row) {
    const Closure& parent = row.parent;
    const int k = parent.size();
    const auto parallel_to = [&](int i, int x) {
      if (i == k && x == k) return true;
      if (i == k) return ParallelCode(row.code(x));
      if (x == k) return ParallelCode(row.code(i));
      return parent.Parallel(i, x);
    };
    const auto revolute = [&](int i) { return i == k ? row.revolute : IsRevolute(parent, i); };
    // Rule D along a sequence of joints, ends a and b.
    const auto rule_d = [&](int a, int b, const std::vector<int>& sequence) {
      return keeping_rules::RuleDHolds(
          sequence, revolute, [&](int i) { return parallel_to(i, a); },
          [&](int i) { return parallel_to(i, b); });
    };
    std::vector<int> sequence;
    for (int x = 0; x + 1 < k; ++x) {
      const int code = row.code(x);
      if (StateOf(code) != DirectionState::kParallel && StateOf(code) != DirectionState::kPerpendicular) {
        continue;
      }
      sequence.clear();
      for (int i = x + 1; i < k; ++i) sequence.push_back(i);
      if (rule_d(x, k, sequence)) continue;
      sequence.clear();
      for (int i = x - 1; i >= 0; --i) sequence.push_back(i);
      if (!rule_d(x, k, sequence)) return false;
    }
    for (const auto& [a, b] : row.round_pairs) {
      sequence.clear();
      for (int i = a - 1; i >= 0; --i) sequence.push_back(i);
      for (int i = k; i > b; --i) sequence.push_back(i);
      if (!rule_d(a, b, sequence)) return false;
    }
    return true;
  }

  int max_joints_;
  GenerationStats* stats_;
  std::vector<GeneratedLeg> legs_;
};

}  // namespace

std::vector<GeneratedLeg> GenerateLegs(int max_joints, GenerationStats* stats) {
  if (max_joints < 1 || max_joints > kMaxLegJoints) {
    throw Error(fmt::format("leg generator: max_joints {} is not in 1..{}", max_joints,
                            kMaxLegJoints));
  }
  GenerationStats local;
  GenerationStats* out = stats != nullptr ? stats : &local;
  const int statuses = static_cast<int>(LegStatus::kNotCanonical) + 1;
  out->legs_by_joints.assign(max_joints + 1, 0);
  out->candidates_by_joints.assign(max_joints + 1, 0);
  out->prefixes_by_joints.assign(max_joints + 1, 0);
  out->candidates_by_status.assign(statuses, 0);
  out->prefixes_by_status.assign(statuses, 0);
  const auto start = std::chrono::steady_clock::now();
  Generator generator(max_joints, out);
  generator.Run();
  std::vector<GeneratedLeg> legs = std::move(generator.legs());
  std::sort(legs.begin(), legs.end(), [](const GeneratedLeg& a, const GeneratedLeg& b) {
    return LegOrder(a.matrix, b.matrix);
  });
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return legs;
}

std::vector<GeneratedLeg> GenerateLegs(int max_joints) { return GenerateLegs(max_joints, nullptr); }

}  // namespace pocsynth::enumerate
