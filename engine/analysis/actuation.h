// Actuation: which joints, driven by motors, control the platform.
// A set of driven joints is valid when, with them locked, the platform cannot
// move; internal motions of a leg that leave the platform still need no
// motor. Decided at the reference configuration of a regular motion, where
// the first-order answer is the finite one (actuation.cc says why).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/model/topology.h"
#include "engine/numeric/finite_mobility.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/poc/direction_names.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Driven joints, sorted by leg then joint.
using DrivenJoints = std::vector<JointRef>;

/// At most kMaxMechanismJoints joints: the actuation's matrices stay on the
/// stack.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMechanismJoints,
                                  kMaxMechanismJoints>;

/// Reads "L1.J1,L2.J1,L3.J1" (joint references as the POC output prints
/// them) or the compact form "1/1/1" (per leg, base to platform, the driven
/// joint positions joined by '+', '-' for a leg without a motor). Throws
/// InvalidMechanism naming `where`, the item and what is wrong (a leg or
/// joint the mechanism does not have, a joint given twice).
DrivenJoints ParseDrivenJoints(std::string_view text, const Mechanism& mechanism,
                               std::string_view where = "--actuated");

/// "L1.J1,L2.J1,L3.J1".
std::string DrivenJointsText(const DrivenJoints& joints);
/// The compact form: "1/1/1", "1+3/-/2".
std::string CompactScheme(const DrivenJoints& joints, int legs);
/// Per leg l, bits 6l..6l+5 hold its driven joints (bit j = joint j + 1):
/// the catalogue's packed form, and back.
std::uint64_t PackScheme(const DrivenJoints& joints);
DrivenJoints UnpackScheme(std::uint64_t packed, int legs);
/// The packed scheme drives first joints only (motors on the base).
constexpr bool IsBaseMounted(std::uint64_t packed) {
  return (packed & ~std::uint64_t{0x41041041}) == 0;
}

struct ActuationVerdict {
  DrivenJoints joints;
  /// With the joints locked the platform cannot move.
  bool valid = false;
  /// More driven joints than the platform's DOF: accepted, never a scheme.
  bool redundant = false;
  /// Platform DOF left with the joints locked, its translations and
  /// rotations, and their directions by joint reference.
  int uncontrolled = 0;
  int uncontrolled_t = 0;
  int uncontrolled_r = 0;
  OutputDirections translations;
  OutputDirections rotations;
  /// False when the actuation is undecided (ActuationAnalysis::reason) or a
  /// rank decision was unclear; the verdict is then invalid.
  bool clear = true;
};

struct ActuationSchemes {
  /// False when the actuation could not be decided (`reason` says why).
  bool decided = false;
  std::string reason;
  /// The platform's DOF: the motors of a scheme.
  int dof = 0;
  /// Valid schemes, best first (at most the `listed` asked for).
  std::vector<DrivenJoints> schemes;
  /// Valid schemes of the shape (every candidate is tried).
  int count = 0;
  /// The schemes drive one joint per leg (DOF = legs); else other shapes.
  bool per_leg = false;
  /// The best scheme drives only first joints (motors on the base).
  bool base_mounted = false;
};

/// The platform's first-order motion over the closure kernel at the
/// reference configuration of `realisation`, once per mechanism; every
/// verdict is then a few small ranks.
class ActuationAnalysis {
 public:
  /// `mobility` is the mechanism's finite mobility on the same realisation:
  /// decided only where it is regular.
  ActuationAnalysis(const Mechanism& mechanism, const Realisation& realisation,
                    const FiniteMobility& mobility);
  /// The same for a POC result on `realisation` (AnalyzePoc with it):
  /// undecided also where its geometry is (undecided-geometry).
  ActuationAnalysis(const Mechanism& mechanism, const Realisation& realisation,
                    const PocResult& poc);

  bool decided() const { return decided_; }
  const std::string& reason() const { return reason_; }
  /// The platform's DOF (the number of motors of a scheme).
  int dof() const { return dof_; }

  /// The verdict on `joints` (sorted, distinct, of this mechanism).
  ActuationVerdict Check(const DrivenJoints& joints) const;
  /// The valid schemes: one driven joint per leg where DOF = legs, the same
  /// position in every leg first, base-adjacent first, prismatic before
  /// revolute at equal position; other shapes (two in one leg, legs without
  /// a motor) where no such scheme exists. At most `listed` are kept (0:
  /// only the count); every candidate is checked, at most C(36, 6).
  ActuationSchemes Schemes(int listed) const;
  /// How well a valid scheme drives the platform at the reference
  /// configuration: the smallest over the largest singular value of the map
  /// from motor rates to platform twist (1: every direction equally, near 0:
  /// close to a singularity). 0 for an invalid scheme or an undecided
  /// actuation.
  double Conditioning(const DrivenJoints& joints) const;

 private:
  struct Ranks {
    int uncontrolled = 0;
    bool clear = true;
  };
  Ranks Uncontrolled(const DrivenJoints& joints) const;
  /// K_S: the kernel's rows of the driven joints.
  SmallMatrix LockedRows(const DrivenJoints& joints) const;
  void Prepare(const FiniteMobility& mobility);

  const Mechanism& mechanism_;
  const Realisation& realisation_;
  bool decided_ = false;
  std::string reason_;
  int dof_ = 0;
  // Closure kernel at q0 (joints x m, orthonormal columns), the platform
  // twists over it (6 x m), and an orthonormal basis of the kernel
  // coordinates that leave the platform still (m x (m - dof), the internal
  // motions: the null space of the platform twists).
  SmallMatrix kernel_;
  Eigen::MatrixXd platform_;
  SmallMatrix internal_;
};

}  // namespace pocsynth::engine
