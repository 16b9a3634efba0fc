// A closed mechanism: every joint of every leg in one relation closure, with
// the base and platform arrangements joining the legs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/closure.h"
#include "engine/leg_closure.h"  // LegClauseClosure, the leg part of a mechanism
#include "engine/topology.h"

namespace pocsynth::engine {

class Mechanism {
 public:
  /// Closes the spec. Throws InvalidMechanism on contradictions, a bad
  /// arrangement matrix, or a size mismatch with the number of legs.
  explicit Mechanism(MechanismSpec spec);
  /// The same mechanism from each leg's own clause closure (LegClauseClosure
  /// of spec.legs[l], computed once per leg by an enumeration): the legs are
  /// not closed again, only the arrangements are added.
  Mechanism(MechanismSpec spec, const std::vector<const Closure*>& leg_closures);

  const MechanismSpec& spec() const { return spec_; }
  const Closure& closure() const { return closure_; }
  int leg_count() const { return static_cast<int>(spec_.legs.size()); }
  int joint_count(int leg) const { return static_cast<int>(spec_.legs[leg].joints.size()); }
  int total_joints() const { return closure_.size(); }
  /// Global index (in the closure) of joint `joint` of leg `leg`.
  int Global(int leg, int joint) const { return offsets_[leg] + joint; }
  JointRef RefOf(int global) const;

 private:
  // Checks the sizes, fills `offsets`, returns the joint types and names.
  static std::pair<std::vector<JointType>, std::vector<std::string>> Layout(
      const MechanismSpec& spec, std::vector<int>* offsets, bool with_names);
  static Closure MakeClosure(const MechanismSpec& spec, std::vector<int>* offsets);
  void ApplyArrangement(const Arrangement& arrangement, bool last_joint);

  MechanismSpec spec_;
  std::vector<int> offsets_;
  Closure closure_;
};

}  // namespace pocsynth::engine
