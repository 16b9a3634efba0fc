// The relation closure of mechanism-format.md section 2: completes every pair
// of joint axes from the stated relations and detects contradictions.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/topology.h"
#include "engine/model/union_find.h"

namespace pocsynth::engine {

/// Closure over a set of joints (one leg, or every joint of a mechanism).
///
/// Model: every joint has a direction class; revolute joints also have a
/// line (coaxial class), and may belong to one common-point class and to one
/// coplanar class; prismatic joints may belong to a coplanar class (their
/// direction lies in the plane). Each coplanar class owns a normal direction.
/// Perpendicularity is a relation between direction classes.
///
/// Derived rules (applied to a fixpoint after every stated relation):
///  - parallel/coaxial/common point/coplanar are equivalence relations;
///  - coaxial lines share their point and plane classes;
///  - parallel lines through one common point are coaxial;
///  - every direction of a coplanar class is perpendicular to its normal;
///  - two directions perpendicular to the same two directions that are known
///    not to be parallel (perpendicular, or a coplanar preset) are parallel
///    (the common normal), which also rules out a fourth mutually
///    perpendicular direction.
class Closure {
 public:
  /// `names[i]` names joint i in messages ("joint 3", "L2.J3").
  Closure(std::vector<JointType> types, std::vector<std::string> names);

  /// The closure of independent parts side by side (joint i of part p
  /// becomes joint offset_p + i, offsets in part order), exactly as if each
  /// part's relations had been stated on the union: no rule relates joints
  /// of two parts that share no relation. Parts must not be finalized.
  /// Joint i of part p is named like a mechanism's, "L<p+1>.J<i+1>".
  static Closure DisjointUnion(const std::vector<const Closure*>& parts);

  /// States a relation between joints a and b. Throws InvalidMechanism,
  /// naming `where`, when it contradicts what is known or has no meaning
  /// (common point with a prismatic joint).
  /// A relation that already holds changes nothing and costs a few lookups.
  void Add(int a, int b, Relation relation, const std::string& where);
  /// Add without an exception, for the searches that try relations (the leg
  /// generator, the chain printer): false when the relation contradicts what
  /// is known, with Add's message in `why` if given (formatted only then).
  /// After a false return the closure is unusable: only assign or destroy it.
  bool TryAdd(int a, int b, Relation relation, const std::string& where,
              std::string* why = nullptr);
  /// States the relations of one base or platform arrangement (`relation`
  /// on every pair, and `not_parallel` pairs), then closes once: the same
  /// closure as stating them one by one, in one fixpoint instead of one per
  /// relation. Throws InvalidMechanism, naming `where`, on a contradiction.
  void AddArrangement(const std::vector<std::pair<int, int>>& pairs, Relation relation,
                      const std::vector<std::pair<int, int>>& not_parallel,
                      const std::string& where);
  /// AddArrangement without an exception, as TryAdd: false on a
  /// contradiction, with AddArrangement's message in `why` if given.
  bool TryAddArrangement(const std::vector<std::pair<int, int>>& pairs, Relation relation,
                         const std::vector<std::pair<int, int>>& not_parallel,
                         const std::string& where, std::string* why = nullptr);
  /// States that the directions of a and b are not parallel (coplanar preset).
  void RequireNotParallel(int a, int b, const std::string& where);
  /// Called once every relation is stated: assumes the axes of a coplanar
  /// class to be in general position in their plane (not parallel unless
  /// stated) and closes again. Idempotent. Throws InvalidMechanism when the
  /// assumption contradicts the stated relations.
  void Finalize();
  /// Finalize without an exception, as TryAdd: after a false return the
  /// closure is unusable (a second call would return true).
  bool TryFinalize(std::string* why = nullptr);

  int size() const { return static_cast<int>(types_.size()); }
  JointType type(int j) const { return types_[j]; }
  std::string name(int j) const;

  bool Parallel(int a, int b) const { return direction_.Same(a, b); }
  bool Coaxial(int a, int b) const;
  bool CommonPoint(int a, int b) const;
  bool Perpendicular(int a, int b) const;
  bool Coplanar(int a, int b) const;

  /// The one code a pair shows in a matrix: the first of coaxial, parallel,
  /// common point, perpendicular, coplanar that holds; else arbitrary.
  Relation DisplayCode(int a, int b) const;

  /// Class ids (representatives); stable for a given set of relations.
  int DirectionClass(int j) const { return direction_.Find(j); }
  int LineClass(int j) const { return line_.Find(j); }
  /// -1 when the joint is in no common-point / coplanar class.
  int PointClass(int j) const { return in_point_[j] ? point_.Find(j) : -1; }
  int PlaneClass(int j) const { return in_plane_[j] ? plane_.Find(j) : -1; }
  /// Direction node of the normal of coplanar class `plane` (a PlaneClass id).
  int PlaneNormalNode(int plane) const { return direction_.Find(size() + plane); }
  /// Direction-node count (joints, then one normal node per joint slot).
  int DirectionNodeCount() const { return direction_.size(); }
  int DirectionOfNode(int node) const { return direction_.Find(node); }
  /// Perpendicular pairs of direction classes (representatives, a < b).
  std::vector<std::pair<int, int>> PerpendicularPairs() const;
  /// Pairs of direction classes that must stay non-parallel.
  std::vector<std::pair<int, int>> NotParallelPairs() const;

 private:
  // Either `names` (one per joint) or, for DisjointUnion, the first joint of
  // each part, the names then formatted on demand.
  Closure(std::vector<JointType> types, std::vector<std::string> names,
          std::vector<int> leg_offsets);

  /// What a Saturate call was triggered by; formatted only for a message.
  struct Stated {
    enum class Kind : std::uint8_t { kRelation, kNotParallel, kGenericPlanes, kArrangement } kind;
    Relation relation = Relation::kArbitrary;
    int a = 0;
    int b = 0;
    const std::vector<std::pair<int, int>>* pairs = nullptr;  // kArrangement
  };
  /// A contradiction Apply or Saturate found; its message is formatted
  /// (Message) only for a caller that asks for it.
  struct Conflict {
    enum class Kind : std::uint8_t {
      kNone,
      kSelfRelation,        // a joint related to itself
      kPointWithPrismatic,  // a common point has no meaning for a P
      kSelfPerpendicular,   // a direction class normal to itself
      kNotParallelLost,     // direction nodes x and y must not be parallel
    } kind = Kind::kNone;
    int x = 0;
    int y = 0;
    explicit operator bool() const { return kind != Kind::kNone; }
  };
  // Joins the classes `relation` asks for; false when it already held, or
  // when it has no meaning (then `conflict` says why).
  bool Apply(int a, int b, Relation relation, Conflict* conflict);
  // Apply, then the fixpoint if anything changed.
  Conflict AddQuietly(int a, int b, Relation relation);
  // True when there is no conflict; else false, with the message in `why`.
  bool Report(const std::string& where, const Stated& stated, const Conflict& conflict,
              std::string* why) const;
  static void ThrowOn(bool ok, const std::string& why);
  std::string Message(const std::string& where, const Stated& stated,
                      const Conflict& conflict) const;
  std::string Contradicts(const std::string& where, const Stated& stated,
                          const std::string& detail) const;
  // Square bit matrix over direction nodes, rows of `words_` 64-bit words.
  class BitTable {
   public:
    void Reset(int nodes);
    void Set(int x, int y) {
      rows_[x * words_ + y / 64] |= std::uint64_t{1} << (y % 64);
      rows_[y * words_ + x / 64] |= std::uint64_t{1} << (x % 64);
    }
    bool Test(int x, int y) const { return (rows_[x * words_ + y / 64] >> (y % 64)) & 1U; }
    const std::uint64_t* Row(int x) const { return rows_.data() + x * words_; }
    int words() const { return words_; }

   private:
    int words_ = 0;
    std::vector<std::uint64_t> rows_;
  };

  std::string Describe(const Stated& stated) const;
  // The rules to a fixpoint; stops at the first contradiction.
  Conflict Saturate();
  // Saturate's rules, one round each; true when they joined a class or
  // added a perpendicular pair. They read the class roots of the round's
  // start (the scratch_*_root_ arrays).
  bool CoaxialLinesShareClasses();
  bool ParallelLinesThroughAPointAreCoaxial();
  bool LinesThroughAPointOfAPlaneJoinIt();
  bool PlaneMembersAreNormalToTheNormal();
  bool CommonNormalsAreParallel();
  // The contradictions Saturate checks after its rules.
  bool SelfPerpendicular() const;
  Conflict NotParallelLost() const;
  // Rebuilds perpendicular_table_ (and, for the common-normal rule,
  // not_parallel_table_) on the current class representatives.
  void RebuildTables();
  bool UnionPoint(int a, int b);
  bool UnionPlane(int a, int b);

  std::vector<JointType> types_;
  std::vector<std::string> names_;  // empty when named by leg_offsets_
  std::vector<int> leg_offsets_;    // first joint of each part (DisjointUnion)
  UnionFind direction_;  // nodes [0,n): joints; [n,2n): plane normals
  UnionFind line_;
  UnionFind point_;
  UnionFind plane_;
  bool assume_generic_planes_ = false;
  std::vector<char> in_point_;
  std::vector<char> in_plane_;
  std::vector<std::pair<int, int>> perpendicular_;  // direction nodes
  std::vector<std::pair<int, int>> not_parallel_;   // direction nodes
  // (line, member): a revolute axis already in one coplanar class that also
  // lies in the plane of `member`'s class (LinesThroughAPointOfAPlaneJoinIt).
  // A line can lie in two planes, so it is not joined to the second class
  // (that would make the two planes one); it only takes part in the second
  // plane's general position. Derived in Finalize, so empty before it.
  std::vector<std::pair<int, int>> also_in_plane_;
  // Perpendicular / known-not-parallel classes, indexed by representatives
  // as of the last RebuildTables: exact after every public call; inside
  // Saturate a union can only make them miss a pair (the surviving root's
  // row is a subset of the merged class's), never invent one, and the
  // fixpoint loop rebuilds them before the next round.
  BitTable perpendicular_table_;
  BitTable not_parallel_table_;
  // Saturate's working arrays, kept to avoid an allocation per round.
  std::vector<int> scratch_direction_root_;
  std::vector<int> scratch_line_root_;
  std::vector<int> scratch_point_root_;
  std::vector<int> scratch_plane_root_;
  std::vector<int> scratch_candidates_;
};

}  // namespace pocsynth::engine
