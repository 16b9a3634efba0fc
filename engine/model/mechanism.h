// A closed mechanism: every joint of every leg in one relation closure, with
// the base and platform arrangements joining the legs.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/closed_leg.h"
#include "engine/model/closure.h"
#include "engine/model/leg_closure.h"  // LegClauseClosure, the leg part of a mechanism
#include "engine/model/topology.h"

namespace pocsynth::engine {

class Mechanism {
 public:
  /// Closes the spec. Throws InvalidMechanism on contradictions, a bad
  /// arrangement matrix, or a size mismatch with the number of legs.
  explicit Mechanism(MechanismSpec spec);
  /// A mechanism of closed legs that many mechanisms share (an enumeration's
  /// leg table, a catalogue scan's legs): the legs are referenced, not
  /// copied, so they must outlive the mechanism, and not closed again; only
  /// the arrangements are added to their clause closures. The same closure
  /// as Mechanism(MechanismSpec) of their specs.
  Mechanism(const std::vector<const ClosedLeg*>& legs, Arrangement base, Arrangement platform,
            std::string name = {});
  /// The same without an exception for arrangements that contradict the
  /// legs (an expected outcome of an enumeration, not an error): nullopt,
  /// with the constructor's message in `why` if given (for the presets,
  /// formatted only then; a malformed matrix's message always is). Throws
  /// InvalidMechanism only for what Layout refuses (no legs, too many legs or
  /// joints).
  static std::optional<Mechanism> TryOf(const std::vector<const ClosedLeg*>& legs,
                                        Arrangement base, Arrangement platform,
                                        std::string name = {}, std::string* why = nullptr);

  /// Adds a relation that the legs and the arrangements force together (one
  /// every generic realisation shows although the closure does not derive it:
  /// engine/realisation/forced_relations.h) and closes again. False, the
  /// mechanism unchanged, when it contradicts the closure (`why` says how).
  bool TryAddForced(int a, int b, Relation relation, std::string* why = nullptr);

  const std::string& name() const { return name_; }
  const LegSpec& leg(int l) const { return *legs_[l]; }
  const Arrangement& base() const { return base_; }
  const Arrangement& platform() const { return platform_; }
  const Closure& closure() const { return closure_; }
  int leg_count() const { return static_cast<int>(legs_.size()); }
  int joint_count(int leg) const { return static_cast<int>(legs_[leg]->joints.size()); }
  int total_joints() const { return closure_.size(); }
  /// Global index (in the closure) of joint `joint` of leg `leg`.
  int Global(int leg, int joint) const { return offsets_[leg] + joint; }
  JointRef RefOf(int global) const;

 private:
  using LegRefs = std::vector<const LegSpec*>;
  // Checks the sizes, fills `offsets`, returns the joint types and names.
  static std::pair<std::vector<JointType>, std::vector<std::string>> Layout(
      const LegRefs& legs, std::vector<int>* offsets, bool with_names);
  static Closure MakeClosure(const LegRefs& legs, std::vector<int>* offsets);
  static LegRefs RefsOf(const std::vector<LegSpec>& legs);
  static LegRefs RefsOf(const std::vector<const ClosedLeg*>& legs);
  static Closure UnionOf(const std::vector<const ClosedLeg*>& legs);
  // The closed legs' union, before the arrangements (TryOf, and the
  // constructor of closed legs).
  struct Unfinished {};
  Mechanism(Unfinished, const std::vector<const ClosedLeg*>& legs, Arrangement base,
            Arrangement platform, std::string name);
  // States the arrangements and finalizes; false on a contradiction.
  bool Finish(std::string* why);
  bool TryApplyArrangement(const Arrangement& arrangement, bool last_joint, std::string* why);

  std::string name_;
  // The legs of a spec given by value (shared by copies, so that legs_
  // stays valid); empty for closed legs, which the caller owns.
  std::shared_ptr<const std::vector<LegSpec>> owned_legs_;
  LegRefs legs_;
  Arrangement base_;
  Arrangement platform_;
  std::vector<int> offsets_;
  Closure closure_;
};

}  // namespace pocsynth::engine
