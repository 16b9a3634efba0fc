// A MuJoCo model (MJCF XML) of a mechanism's realisation: each leg a chain
// of bodies from the world with hinge (R) and slide (P) joints, the platform
// a body of the first leg, the other legs' last bodies welded to it.
#pragma once

#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/model/topology.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::mjcf {

struct MjcfOptions {
  std::string model_name = "pocsynth";
  /// A <motor> on each joint given here: `export` passes the best valid
  /// actuation scheme (engine/analysis/actuation.h); empty writes no actuator and a
  /// comment that says so.
  std::vector<engine::JointRef> actuated;
  /// The realisation is the presentation one (engine::ChooseGeometry), as
  /// the file's first comment says; else the generic one of its seed.
  bool presentation = false;
};

/// Names used in the model: joint "L1.J2", the body after it "L1.B2", the
/// platform body "platform", the weld of leg l "close.L<l>".
std::string JointName(const engine::JointRef& ref);
std::string BodyName(const engine::JointRef& ref);

/// The model of `realisation` (a display realisation: see
/// draw::DisplayRealisation) at its own pose, lengths in realisation units
/// (unit box). Every body frame coincides with the world frame at that pose,
/// so joint positions and axes are the base-frame axes. MuJoCo's mobility
/// (joint DOF less the rank of the weld rows) is the instantaneous DOF of the
/// screw check at this pose.
std::string MjcfModel(const engine::Mechanism& mechanism, const engine::Realisation& realisation,
                      const MjcfOptions& options = {});

}  // namespace pocsynth::mjcf
