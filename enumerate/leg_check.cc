// ---------------------------------------------------------------------------
// Canonical form
// ---------------------------------------------------------------------------
// The closed matrix is the leg's identity, but some geometries have two
// closed matrices: a coplanar class that holds in every geometry (R#P is
// R-P), a class implied by the other relations, and two lines that meet,
// which may be written as a two-line common point (R*R) or a two-line plane
// (R#R). Only one is emitted: the one without the implied class, and for
// lone intersections the labelling with * at the first pair.
#include "enumerate/leg_check.h"

#include <algorithm>
#include <optional>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/model/union_find.h"
#include "engine/poc/leg_poc.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"
#include "enumerate/leg_keeping.h"

namespace pocsynth::enumerate {

using engine::Closure;
using engine::JointType;
using engine::Relation;
using engine::TopologyMatrix;
using engine::kMaxLegJoints;
using keeping_rules::Carrier;
using keeping_rules::ClassInfo;
using keeping_rules::Classes;
using keeping_rules::IsRevolute;
using keeping_rules::IsVacuousPlane;
using keeping_rules::JointList;
using keeping_rules::Member;

using leg_validity::Evaluation;

const char* LegStatusName(LegStatus status) {
  switch (status) {
    case LegStatus::kValid: return "valid";
    case LegStatus::kMalformed: return "malformed";
    case LegStatus::kInconsistent: return "inconsistent";
    case LegStatus::kNotClosed: return "not-closed";
    case LegStatus::kNotKeepable: return "not-keepable";
    case LegStatus::kAmbiguous: return "ambiguous";
    case LegStatus::kDegenerate: return "degenerate";
    case LegStatus::kNotCanonical: return "not-canonical";
  }
  return "?";
}

namespace {

// ---------------------------------------------------------------------------
// Degeneracy that needs no realisation: more twists than the dimension of a
// linear space that holds them all. R = (u, p x u), P = (0, u).
//  - coaxial R: one twist; parallel P: one direction;
//  - P: 3 translations; P normal to one direction: 2;
//  - R parallel to u and P normal to u: (u, w), w _|_ u: 3;
//  - R parallel to u and any P: (a u, anything): 4;
//  - R through one point X: (u, X x u): 3;
//  - R in one plane (normal n): (u, a n), u in the plane: 3; with P parallel
//    to the plane: 5.
// A shortcut only: the realisation decides every other case.
// ---------------------------------------------------------------------------
std::string ObviousDegeneracy(const Closure& c) {
  const int f = c.size();
  std::vector<int> revolutes, prismatics;
  for (int k = 0; k < f; ++k) (IsRevolute(c, k) ? revolutes : prismatics).push_back(k);
  for (std::size_t i = 0; i < revolutes.size(); ++i) {
    for (std::size_t j = i + 1; j < revolutes.size(); ++j) {
      if (c.Coaxial(revolutes[i], revolutes[j])) {
        return fmt::format("joints {} and {} are coaxial revolutes", revolutes[i] + 1, revolutes[j] + 1);
      }
    }
  }
  for (std::size_t i = 0; i < prismatics.size(); ++i) {
    for (std::size_t j = i + 1; j < prismatics.size(); ++j) {
      if (c.Parallel(prismatics[i], prismatics[j])) {
        return fmt::format("joints {} and {} are parallel prismatics", prismatics[i] + 1,
                           prismatics[j] + 1);
      }
    }
  }
  const int p = static_cast<int>(prismatics.size());
  if (p > 3) return fmt::format("{} prismatic joints", p);
  for (int w = 0; w < c.DirectionNodeCount(); ++w) {
    if (c.DirectionOfNode(w) != w) continue;
    int parallel_r = 0, normal_p = 0;
    for (int k : revolutes) parallel_r += c.Parallel(k, w);
    for (int k : prismatics) normal_p += c.Perpendicular(k, w);
    if (normal_p > 2) return fmt::format("{} prismatic joints normal to one direction", normal_p);
    if (parallel_r + normal_p > 3) {
      return fmt::format("{} parallel revolutes and {} prismatics normal to them", parallel_r,
                         normal_p);
    }
    if (parallel_r > 0 && parallel_r + p > 4) {
      return fmt::format("{} parallel revolutes and {} prismatics", parallel_r, p);
    }
  }
  for (bool point : {true, false}) {
    for (int id = 0; id < f; ++id) {
      int lines = 0, in_plane_p = 0;
      for (int k = 0; k < f; ++k) {
        const int cls = point ? c.PointClass(k) : c.PlaneClass(k);
        if (cls != id) continue;
        if (IsRevolute(c, k)) {
          ++lines;  // coaxial revolutes returned above: one line each
        } else {
          ++in_plane_p;
        }
      }
      if (lines > 3) return fmt::format("{} revolutes through one {}", lines, point ? "point" : "plane");
      if (!point && lines + in_plane_p > 5) return "more than 5 axes in one plane";
    }
  }
  return {};
}

// ---------------------------------------------------------------------------
// Canonical form.
// ---------------------------------------------------------------------------

// A matrix closes to itself and its closure does not contradict itself.
bool ClosesToItself(const TopologyMatrix& matrix) {
  const std::optional<Closure> closure = engine::TryCloseMatrix(matrix);
  return closure && engine::ClosedMatrix(*closure) == matrix;
}

// Two lines that meet, and nothing else, can be written as a common point
// (a two-line * class) or as a plane (a two-line # class, no P member). An
// axis is in at most one class of each kind, so the lone intersections of a
// leg form paths and cycles whose labels alternate, and each connected group
// can be flipped as a whole when the flipped matrix is closed too. The
// canonical form has a * at the group's first pair. Returns the first group
// that is not in canonical form, as text; empty when canonical.
std::string NonCanonicalIntersection(const Closure& c, const TopologyMatrix& matrix) {
  const int f = c.size();
  struct Lone {
    std::vector<int> joints;
    bool point;
    std::pair<int, int> first_pair;  // first pair of members on different lines
  };
  std::vector<Lone> lones;
  for (bool point : {true, false}) {
    for (const ClassInfo& info : Classes(c, point)) {
      if (info.line_representatives.size() != 2) continue;
      if (!point && (info.has_prismatic ||
                     c.Parallel(info.line_representatives[0], info.line_representatives[1]))) {
        continue;
      }
      Lone lone{{}, point, {f, f}};
      for (const Member& m : info.members) lone.joints.push_back(m.joint);
      for (int i : lone.joints) {
        for (int j : lone.joints) {
          if (i < j && !c.Coaxial(i, j)) lone.first_pair = std::min(lone.first_pair, {i, j});
        }
      }
      lones.push_back(std::move(lone));
    }
  }
  if (lones.empty()) return {};
  // Groups: lone classes that share a line.
  const int count = static_cast<int>(lones.size());
  engine::UnionFind groups(count);
  for (int x = 0; x < count; ++x) {
    for (int y = x + 1; y < count; ++y) {
      for (int i : lones[x].joints) {
        for (int j : lones[y].joints) {
          if (c.LineClass(i) == c.LineClass(j)) groups.Union(x, y);
        }
      }
    }
  }
  for (int root = 0; root < count; ++root) {
    if (groups.Find(root) != root) continue;
    int first = -1;
    for (int x = 0; x < count; ++x) {
      if (groups.Find(x) == root && (first < 0 || lones[x].first_pair < lones[first].first_pair)) {
        first = x;
      }
    }
    if (lones[first].point) continue;
    TopologyMatrix flipped = matrix;
    for (int x = 0; x < count; ++x) {
      if (groups.Find(x) != root) continue;
      const int from = static_cast<int>(lones[x].point ? Relation::kCommonPoint : Relation::kCoplanar);
      const int to = static_cast<int>(lones[x].point ? Relation::kCoplanar : Relation::kCommonPoint);
      for (int i : lones[x].joints) {
        for (int j : lones[x].joints) {
          if (i != j && flipped[i][j] == from) flipped[i][j] = to;
        }
      }
    }
    if (ClosesToItself(flipped)) {
      return fmt::format("the intersection {}#{} is written {}*{} in the canonical form",
                         lones[first].first_pair.first + 1, lones[first].first_pair.second + 1,
                         lones[first].first_pair.first + 1, lones[first].first_pair.second + 1);
    }
  }
  return {};
}

// The POC engine's realisation of a closed leg; nothing when no geometry
// satisfies its closure (a closure that is consistent as relations but not
// as geometry).
std::optional<engine::Realisation> Realise(const engine::Mechanism& leg,
                                           std::string* why = nullptr) {
  return engine::TryRealiseGeometry(leg, engine::kDefaultPocSeed, why);
}

// A common-point or coplanar class that the other relations already imply,
// though the closure does not derive it (a relation that holds in every
// realisation of the rest): the matrix without its codes is closed, has a
// generic realisation, and that realisation satisfies the class. Then both
// matrices describe the same geometry and only the smaller one is emitted.
// Vacuous coplanar classes are the simplest case. Returns the class as text;
// empty when none.
std::string RedundantClass(const Closure& c, const TopologyMatrix& matrix) {
  for (bool point : {true, false}) {
    const int code = static_cast<int>(point ? Relation::kCommonPoint : Relation::kCoplanar);
    for (const ClassInfo& info : Classes(c, point)) {
      if (info.members.size() < 2) continue;
      TopologyMatrix without = matrix;
      bool shown = false;
      for (const Member& a : info.members) {
        for (const Member& b : info.members) {
          if (a.joint != b.joint && without[a.joint][b.joint] == code) {
            without[a.joint][b.joint] = 0;
            shown = true;
          }
        }
      }
      if (!shown || !ClosesToItself(without)) continue;
      engine::MechanismSpec spec;
      spec.legs.push_back(engine::LegFromMatrix(without, "leg"));
      const engine::Mechanism rest(std::move(spec));  // closes: `without` does
      const std::optional<engine::Realisation> realisation = Realise(rest);
      if (!realisation || !realisation->generic) continue;  // no geometry: no implication
      if (engine::FindViolatedRelation(c, realisation->axes, engine::kRealisationTolerance).empty()) {
        return fmt::format("the {} class of {} follows from the other relations",
                           point ? "common-point" : "coplanar", JointList(info.members));
      }
    }
  }
  return {};
}

// ---------------------------------------------------------------------------
// The predicate, in stages the generator can stop between.
// ---------------------------------------------------------------------------

}  // namespace

namespace leg_validity {

namespace {

// The first failure of a stage, or nothing.
using Failure = std::optional<LegCheck>;

Failure Fail(LegStatus status, std::string detail) {
  LegCheck check;
  check.status = status;
  check.leg_invariant = false;
  check.detail = std::move(detail);
  return check;
}

// The checks a closure decides alone, which no later joint changes: well
// formed, consistent, closed, pairwise relations keepable, not obviously
// degenerate. Sets `closure` when they pass.
Failure CombinatorialChecks(const TopologyMatrix& matrix, std::optional<Closure>& closure) {
  if (std::string problem = engine::MatrixProblem(matrix, "leg"); !problem.empty()) {
    return Fail(LegStatus::kMalformed, problem);
  }
  std::string why;
  closure = engine::TryCloseMatrix(matrix, &why);
  if (!closure) return Fail(LegStatus::kInconsistent, why);
  if (engine::ClosedMatrix(*closure) != matrix) {
    closure.reset();  // the closure of another matrix
    return Fail(LegStatus::kNotClosed, "its closure shows other codes");
  }
  if (!keeping_rules::PrefixPairsKeepable(*closure)) {
    return Fail(LegStatus::kNotKeepable, "a relation of two directions or lines is lost");
  }
  if (std::string degenerate = ObviousDegeneracy(*closure); !degenerate.empty()) {
    return Fail(LegStatus::kDegenerate, degenerate);
  }
  return std::nullopt;
}

// The checks of the whole leg that a longer leg may pass although this one
// fails them: class relations (common point, coplanar) are decided on the
// whole leg only, as a later joint can make a joint between two members a
// fixer through a relation this block does not show (R_|_R*R||P; 1#3;
// 2_|_4: R2 _|_ R3 follows from P4). The first such failure goes to
// `failure`.
struct Deferred {
  KeepingResult keeping;
  Failure failure;
};

Deferred DeferredChecks(const Closure& closure) {
  Deferred deferred;
  auto reject = [&deferred](LegStatus status, std::string text) {
    if (!deferred.failure) deferred.failure = *Fail(status, std::move(text));
  };
  deferred.keeping = ClassifyKeeping(closure);
  const KeepingResult& keeping = deferred.keeping;
  if (keeping.keeping == Keeping::kLost) {
    reject(LegStatus::kNotKeepable, fmt::format("{} is lost when the leg moves", keeping.relation));
  }
  for (const ClassInfo& info : Classes(closure, /*point=*/false)) {
    if (!info.members.empty() && IsVacuousPlane(info)) {
      reject(LegStatus::kNotCanonical, fmt::format("the coplanar class of {} holds in every geometry",
                                                   JointList(info.members)));
    }
  }
  return deferred;
}

// Rank: the leg's POC space at a generic realisation, exactly as AnalyzePoc
// computes it (same seed, same function). Sets `generic` to whether the
// realisation is generic, and `non_generic` to what it shares otherwise.
Failure RankCheck(const TopologyMatrix& matrix, bool& generic, std::string& non_generic,
                  LegCheck& check) {
  const int f = static_cast<int>(matrix.size());
  engine::MechanismSpec one_leg;
  one_leg.legs.push_back(engine::LegFromMatrix(matrix, "leg"));
  const engine::Mechanism mechanism(std::move(one_leg));  // closes: the matrix did
  std::string why;
  const std::optional<engine::Realisation> found = Realise(mechanism, &why);
  if (!found) return Fail(LegStatus::kInconsistent, why);
  const engine::Realisation& realisation = *found;
  const engine::LegPoc poc = engine::ComputeLegPoc(mechanism.closure(), 0, f, realisation.axes);
  if (poc.space.dim() < f) {
    return Fail(LegStatus::kDegenerate, fmt::format("rank {} below {} joints", poc.space.dim(), f));
  }
  generic = realisation.generic;
  non_generic = realisation.non_generic;
  // AnalyzePoc of the leg alone: no loop, so the platform is the leg's space.
  check.t = poc.space.Translations().dim();
  check.r = poc.space.Rotations().dim();
  return std::nullopt;
}

// The canonical form among the matrices of one geometry.
Failure CanonicalChecks(const Closure& closure, const TopologyMatrix& matrix) {
  if (std::string lone = NonCanonicalIntersection(closure, matrix); !lone.empty()) {
    return Fail(LegStatus::kNotCanonical, lone);
  }
  if (std::string redundant = RedundantClass(closure, matrix); !redundant.empty()) {
    return Fail(LegStatus::kNotCanonical, redundant);
  }
  return std::nullopt;
}

}  // namespace

// Runs the checks; the first that fails is reported. `extendable` is set
// when the checks that the first k joints of every valid leg pass have
// passed (closed, consistent, pairwise relations keepable, non-degenerate).
// With `need_extendable` false (the
// last joint count of a run, and CheckLeg) the costlier geometric checks are
// skipped once the matrix is known to fail anyway. The stages run in order, the
// costly geometric ones last.
Evaluation Evaluate(const TopologyMatrix& matrix, bool need_extendable) {
  Evaluation out;
  std::optional<Closure>& closure = out.closure;
  if (Failure failure = CombinatorialChecks(matrix, closure)) {
    out.check = *failure;
    return out;
  }
  const Deferred deferred = DeferredChecks(*closure);
  const int f = static_cast<int>(matrix.size());
  const bool may_extend = need_extendable && f < kMaxLegJoints;
  if (deferred.failure && !may_extend) {
    out.check = *deferred.failure;
    return out;
  }
  bool generic = true;
  std::string non_generic;
  if (Failure failure = RankCheck(matrix, generic, non_generic, out.check)) {
    out.check = *failure;
    return out;
  }
  out.extendable = may_extend;
  if (deferred.failure) {
    out.check = *deferred.failure;
    return out;
  }
  if (!generic) {
    out.check = *Fail(LegStatus::kAmbiguous,
                      fmt::format("in every realisation {}, which the closure does not state",
                                  non_generic));
    return out;
  }
  if (Failure failure = CanonicalChecks(*closure, matrix)) {
    out.check = *failure;
    return out;
  }
  out.check.status = LegStatus::kValid;
  out.check.leg_invariant = deferred.keeping.keeping == Keeping::kLegInvariant;
  return out;
}

}  // namespace leg_validity

using leg_validity::Evaluate;

LegCheck CheckLeg(const TopologyMatrix& matrix) { return Evaluate(matrix, false).check; }

std::string ImpliedClass(const TopologyMatrix& matrix) {
  const std::optional<Closure> closure = engine::TryCloseMatrix(matrix);
  return closure ? RedundantClass(*closure, matrix) : std::string();
}

bool IsValidLeg(const TopologyMatrix& matrix, bool* leg_invariant) {
  const LegCheck check = CheckLeg(matrix);
  if (leg_invariant != nullptr) *leg_invariant = check.leg_invariant;
  return check.status == LegStatus::kValid;
}

}  // namespace pocsynth::enumerate
