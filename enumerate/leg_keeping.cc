// Leg generator: the invariance rules of relations under the leg's motion,
// the validity predicate, and the joint-by-joint enumeration.
//
// ---------------------------------------------------------------------------
// Which relations a moving leg keeps (design.md section 3)
// ---------------------------------------------------------------------------
// Joint k (0-based) has its axis on links k and k+1 (link 0 the base, link f
// the platform). Take two axes a < b. Joint a's own motion turns everything
// beyond it about a's axis, joint b's motion does not move b's axis, so
// neither changes a relation between a and b: only the intermediate joints
// a+1..b-1 do. Neighbours (b = a+1) have none and keep every relation.
//
// In product-of-exponentials form with home twists, b seen from a's link is
// e_1(q_1)...e_m(q_m) b, the e_i the intermediate joints, and the relation
// holds for all q iff Rel(a, e_1...e_m b) does:
//  - if e_1 fixes what the relation needs of a, Rel(a, e_1 X) =
//    Rel(e_1^-1 a, X) = Rel(a, X): drop e_1; the same for e_m and b;
//  - a joint that fixes the relation's common object (the common direction,
//    line, point or plane) keeps it wherever it stands between;
//  - anything else breaks it on generic geometry: a rotation about w keeps
//    the angle between x and y iff w || x or w || y (x.Ry is constant in the
//    angle only then), a translation moves every point, and every line not
//    parallel to it. And once a joint that fixes neither end nor the object
//    has acted, no later joint can undo it for every value of its angle.
// So the intermediate joints must read  A* O* B*: first joints that fix a,
// then joints that fix the object, then joints that fix b. For a class
// (several members) A means "fixes every member before it", B "fixes every
// member after it", and the joints checked are all those strictly between
// the first and the last member, members included (KeptAlong below).
//
// What a joint fixes (R: rotation about its line; P: translation along it):
//  - a direction u: every P; an R parallel to u;
//  - a line L: an R coaxial with L; a P parallel to L;
//  - a point X: an R whose line passes through X (in X's common-point class);
//  - a plane: an R normal to it; a P parallel to it.
// The rules for each relation of the closure, i < j not neighbours:
//  - i || j, i _|_ j (Rule D): the revolute intermediates are first all
//    parallel to i, then all parallel to j (P joints turn nothing). Example:
//    R||R||R keeps 1||3; R1||R3 across an R2 parallel to neither is lost;
//    R_|_P_|_R; 1||3 keeps it (a P between).
//  - i / j (coaxial): every intermediate fixes the line (a P across it is
//    a P along it; a P at an angle moves the line off).
//  - a common-point class: members' lines, object the point. R*R*R (S)
//    keeps it: each R turns the next ones about a line through the point.
//    A P along the first member's line may come first (the point slides
//    along that line: R||P-R*R; 1*3), a P along the last member's line
//    last. A class of exactly two lines says only that they
//    meet, i.e. that they are coplanar: their plane is a second object (an R
//    normal to both turns the second line inside the plane:
//    R_|_R_|_R; 1*3 is kept).
//  - a coplanar class with two or more lines: R members by their line, P
//    members by their direction, object the plane.
//  - a coplanar class with at most one line and three or more directions:
//    a relation of directions only (their common normal); object the normal.
//  - a coplanar class with at most one line and at most two directions says
//    nothing (a line and a direction always lie in a plane): not a relation.
//
// Held platform orientation (the brief's "kept only while the platform keeps
// its orientation"): with the last link's orientation fixed, base and
// platform are one body as far as rotations go, the leg's rotations close a
// loop, and the relative orientation of two links is also the product of the
// rotations the other way round. A relation of directions only (parallel,
// perpendicular, a directional coplanar class) that fails along the leg but
// passes the same test along the other way round (the loop cut at another
// arc between cyclically consecutive members) holds in every motion that
// keeps the platform's orientation: Tsai's R_|_R-P-R_|_R; 1||5; 2||4 keeps
// 2||4 anyway (a P between) and 1||5 this way (nothing the other way round);
// P#R||R-P; 1#4 keeps P4 in the plane of P1 and R2 this way (R2 and R3
// counter-rotate). Positional relations get no such help: the platform
// still translates.
// Such a relation is kept (the leg is marked leg_invariant = 0) even where
// that motion locks a joint. P-R||R_|_R_|_R; 2||5 keeps 2||5 the way round
// (only P1 there), and with the platform's orientation held R4 cannot turn
// (sum(qdot_k u_k) = 0 over the revolutes, and R4 is the only one off the
// common direction): in a translational mechanism R4 is an idle joint, and
// the leg is still one of its legs (a peer catalogue of 3-leg translational
// mechanisms has such legs). Whether a mechanism keeps its platform's
// orientation is its own finite-motion analysis's question
// (keeps_relations), not the leg's.
//
// Each relation is judged on its own. A class that the other relations imply
// (though the closure does not derive it) is kept with them whatever its own
// rule says; such a matrix describes the same geometry as the matrix without
// that class and is not emitted (canonical form, below).
//
// Every rule above is checked against finite random motions of realised legs
// in tests/enumerate/leg_generator_test.cc: for every closed matrix of up to
// four joints the rules and the motion agree both ways (kept / lost, and with
// the orientation held: kept), and on a seeded
// sample of 5- and 6-joint matrices.
//
#include "enumerate/leg_keeping.h"

#include <array>
#include <set>
#include <span>
#include <utility>

#include <fmt/format.h>

namespace pocsynth::enumerate {

using engine::Closure;

namespace keeping_rules {

namespace {

bool FixesMember(const Closure& c, int k, const Member& m) {
  if (m.carrier == Carrier::kDirection) return !IsRevolute(c, k) || c.Parallel(k, m.joint);
  if (IsRevolute(c, k)) return IsRevolute(c, m.joint) && c.Coaxial(k, m.joint);
  return c.Parallel(k, m.joint);
}

// The A* O* B* test along `chain` (joint indices from the first member to the
// last, both included, in the order the links follow each other); `member`
// says which positions are members and what they carry. Greedy is exact:
// staying in an earlier phase never loses an option.
template <typename FixesObject>
bool KeptAlong(const Closure& c, const std::vector<int>& chain,
               const std::vector<const Member*>& member, FixesObject fixes_object) {
  const int length = static_cast<int>(chain.size());
  int phase = 0;  // 0: fixing the members before, 1: the object, 2: the members after
  for (int p = 1; p + 1 < length; ++p) {
    const int k = chain[p];
    if (phase == 0) {
      bool fixes_all = true;
      for (int q = 0; q < p && fixes_all; ++q) {
        if (member[q] != nullptr) fixes_all = FixesMember(c, k, *member[q]);
      }
      if (fixes_all) continue;
      phase = 1;
    }
    if (phase == 1) {
      if (fixes_object(k)) continue;
      phase = 2;
    }
    for (int q = p + 1; q < length; ++q) {
      if (member[q] != nullptr && !FixesMember(c, k, *member[q])) return false;
    }
  }
  return true;
}

// The chain from the first to the last member along the leg (cut = -1), or
// round the loop closed through the platform, cut at the arc after member
// `cut` (the arc from member cut to member cut+1, cyclically).
struct Chain {
  std::vector<int> joints;
  std::vector<const Member*> member;
};

Chain ChainOf(int f, const std::vector<Member>& members, int cut) {
  Chain chain;
  std::vector<const Member*> at(f, nullptr);
  for (const Member& m : members) at[m.joint] = &m;
  const int r = static_cast<int>(members.size());
  if (cut < 0) {
    for (int k = members.front().joint; k <= members.back().joint; ++k) {
      chain.joints.push_back(k);
      chain.member.push_back(at[k]);
    }
    return chain;
  }
  // Start at member cut+1 and go forward (wrapping from the last joint to
  // the first through the platform = base orientation) to member cut.
  const int start = members[(cut + 1) % r].joint;
  const int stop = members[cut].joint;
  for (int k = start;; k = (k + 1) % f) {
    chain.joints.push_back(k);
    chain.member.push_back(at[k]);
    if (k == stop) break;
  }
  return chain;
}

template <typename FixesObject>
Keeping KeepingOfRelation(const Closure& c, const std::vector<Member>& members,
                          bool directions_only, FixesObject fixes_object) {
  const int f = c.size();
  const Chain along = ChainOf(f, members, -1);
  if (KeptAlong(c, along.joints, along.member, fixes_object)) return Keeping::kLegInvariant;
  if (!directions_only) return Keeping::kLost;
  // The arc from the last member round to the first is the one cut above;
  // try the others.
  for (int cut = 0; cut + 1 < static_cast<int>(members.size()); ++cut) {
    const Chain round = ChainOf(f, members, cut);
    if (KeptAlong(c, round.joints, round.member, fixes_object)) return Keeping::kOrientation;
  }
  return Keeping::kLost;
}

// Direction d lies in the plane of the non-parallel directions a and b.
bool InPlaneOf(const Closure& c, int d, int a, int b) {
  if (c.Parallel(d, a) || c.Parallel(d, b)) return true;
  for (int w = 0; w < c.DirectionNodeCount(); ++w) {
    if (c.DirectionOfNode(w) != w) continue;
    if (c.Perpendicular(w, a) && c.Perpendicular(w, b) && c.Perpendicular(w, d)) return true;
  }
  return false;
}

}  // namespace

std::string JointList(const std::vector<Member>& members) {
  std::string text;
  for (const Member& m : members) text += fmt::format("{}{}", text.empty() ? "" : ", ", m.joint + 1);
  return text;
}

// Members of every common-point (point = true) or coplanar class, by class id.
std::vector<ClassInfo> Classes(const Closure& c, bool point) {
  const int f = c.size();
  std::vector<ClassInfo> classes(f);
  std::vector<std::set<int>> lines(f), directions(f);
  for (int j = 0; j < f; ++j) {
    const int id = point ? c.PointClass(j) : c.PlaneClass(j);
    if (id < 0) continue;
    ClassInfo& info = classes[id];
    info.members.push_back({j, Carrier::kDirection});
    if (IsRevolute(c, j)) {
      if (lines[id].insert(c.LineClass(j)).second) info.line_representatives.push_back(j);
    } else {
      info.has_prismatic = true;
    }
    directions[id].insert(c.DirectionClass(j));
  }
  for (int id = 0; id < f; ++id) classes[id].directions = static_cast<int>(directions[id].size());
  return classes;
}

// A coplanar class that every geometry satisfies: at most one line and at
// most two directions (a line and a direction, or two directions, always lie
// in a plane), or a single direction.
bool IsVacuousPlane(const ClassInfo& info) {
  const int lines = static_cast<int>(info.line_representatives.size());
  return info.directions <= 1 || (lines <= 1 && info.directions <= 2);
}

namespace {

// The verdicts of a leg's relations, the worst first: the first relation
// lost, else the first kept only while the platform keeps its orientation.
class Verdicts {
 public:
  // Records one relation's verdict; true once one is lost (nothing worse).
  bool Note(Keeping keeping, std::string relation) {
    if (keeping == Keeping::kLegInvariant) return false;
    if (keeping == Keeping::kLost) {
      result_.keeping = Keeping::kLost;
      result_.relation = std::move(relation);
      return true;
    }
    if (result_.keeping == Keeping::kLegInvariant) {
      result_.keeping = Keeping::kOrientation;
      result_.relation = std::move(relation);
    }
    return false;
  }
  const KeepingResult& result() const { return result_; }

 private:
  KeepingResult result_;
};

// Pairs: directions (Rule D) and coaxial lines. True once one is lost.
bool NotePairs(const Closure& c, Verdicts& verdicts) {
  const int f = c.size();
  for (int a = 0; a < f; ++a) {
    for (int b = a + 2; b < f; ++b) {
      const bool parallel = c.Parallel(a, b);
      if (parallel || c.Perpendicular(a, b)) {
        const std::vector<Member> members{{a, Carrier::kDirection}, {b, Carrier::kDirection}};
        const Keeping keeping = KeepingOfRelation(c, members, /*directions_only=*/true, [&](int k) {
          return parallel && (!IsRevolute(c, k) || c.Parallel(k, a));
        });
        if (verdicts.Note(keeping, fmt::format("{}{}{}", a + 1, parallel ? "||" : "_|_", b + 1))) {
          return true;
        }
      }
      if (IsRevolute(c, a) && IsRevolute(c, b) && c.Coaxial(a, b)) {
        const std::vector<Member> members{{a, Carrier::kLine}, {b, Carrier::kLine}};
        const Keeping keeping = KeepingOfRelation(
            c, members, /*directions_only=*/false,
            [&](int k) { return FixesMember(c, k, members[0]); });
        if (verdicts.Note(keeping, fmt::format("{}/{}", a + 1, b + 1))) return true;
      }
    }
  }
  return false;
}

// Common-point classes. True once one is lost.
bool NotePointClasses(const Closure& c, Verdicts& verdicts) {
  for (ClassInfo& info : Classes(c, /*point=*/true)) {
    if (info.line_representatives.size() < 2) continue;
    for (Member& m : info.members) m.carrier = Carrier::kLine;
    const int x = info.members.front().joint;
    Keeping keeping = KeepingOfRelation(c, info.members, false, [&](int k) {
      return IsRevolute(c, k) && c.CommonPoint(k, x);
    });
    if (keeping == Keeping::kLost && info.line_representatives.size() == 2) {
      const int a = info.line_representatives[0];
      const int b = info.line_representatives[1];
      keeping = KeepingOfRelation(c, info.members, false, [&](int k) {
        if (IsRevolute(c, k)) return c.Perpendicular(k, a) && c.Perpendicular(k, b);
        return InPlaneOf(c, k, a, b);
      });
    }
    if (verdicts.Note(keeping, fmt::format("common point of {}", JointList(info.members)))) {
      return true;
    }
  }
  return false;
}

// Coplanar classes. True once one is lost.
bool NotePlaneClasses(const Closure& c, Verdicts& verdicts) {
  const auto planes = Classes(c, /*point=*/false);
  for (int id = 0; id < c.size(); ++id) {
    ClassInfo info = planes[id];
    if (info.members.empty() || IsVacuousPlane(info)) continue;
    const int normal = c.PlaneNormalNode(id);
    const bool positional = info.line_representatives.size() >= 2;
    Keeping keeping;
    if (positional) {
      for (Member& m : info.members) {
        m.carrier = IsRevolute(c, m.joint) ? Carrier::kLine : Carrier::kDirection;
      }
      keeping = KeepingOfRelation(c, info.members, false, [&](int k) {
        return IsRevolute(c, k) ? c.Parallel(k, normal) : c.Perpendicular(k, normal);
      });
    } else {
      keeping = KeepingOfRelation(c, info.members, /*directions_only=*/true, [&](int k) {
        return !IsRevolute(c, k) || c.Parallel(k, normal);
      });
    }
    if (verdicts.Note(keeping, fmt::format("plane of {}", JointList(info.members)))) {
      return true;
    }
  }
  return false;
}

}  // namespace


// Pairwise relations whose keepability a prefix already decides: directions
// and coaxial lines depend only on the parallels of the joints between, which
// a closed prefix shows as they will be. False when one is lost whatever
// joints follow (the way round the loop is judged on the joints known).
bool DirectionPairKeptAlong(const Closure& c, int a, int b) {
  std::array<int, engine::kMaxLegJoints> between{};
  int n = 0;
  for (int j = a + 1; j < b; ++j) between[n++] = j;
  return RuleDHolds(
      std::span<const int>(between.data(), n), [&](int j) { return IsRevolute(c, j); },
      [&](int j) { return c.Parallel(j, a); }, [&](int j) { return c.Parallel(j, b); });
}

bool PrefixPairsKeepable(const Closure& c) {
  const int k = c.size();
  for (int a = 0; a < k; ++a) {
    for (int b = a + 2; b < k; ++b) {
      if (c.Parallel(a, b) || c.Perpendicular(a, b)) {
        if (!DirectionPairKeptAlong(c, a, b)) {
          // Rule D on the known part of the way round: a-1..0, then k-1..b+1.
          std::array<int, engine::kMaxLegJoints> round{};
          int n = 0;
          for (int j = a - 1; j >= 0; --j) round[n++] = j;
          for (int j = k - 1; j > b; --j) round[n++] = j;
          if (!RuleDHolds(
                  std::span<const int>(round.data(), n), [&](int j) { return IsRevolute(c, j); },
                  [&](int j) { return c.Parallel(j, a); }, [&](int j) { return c.Parallel(j, b); })) {
            return false;
          }
        }
      }
      if (IsRevolute(c, a) && IsRevolute(c, b) && c.Coaxial(a, b)) {
        for (int j = a + 1; j < b; ++j) {
          if (!FixesMember(c, j, {a, Carrier::kLine})) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace keeping_rules

using keeping_rules::NotePairs;
using keeping_rules::NotePlaneClasses;
using keeping_rules::NotePointClasses;
using keeping_rules::Verdicts;

KeepingResult ClassifyKeeping(const Closure& c) {
  Verdicts verdicts;
  if (!NotePairs(c, verdicts) && !NotePointClasses(c, verdicts)) NotePlaneClasses(c, verdicts);
  return verdicts.result();
}

}  // namespace pocsynth::enumerate
