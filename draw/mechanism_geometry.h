// The geometry of a mechanism's realisation that a picture or a simulator
// needs: where each joint sits on its axis, the legs' attachments to base and
// platform, and the same placed at any joint configuration (forward
// kinematics by product of exponentials).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "engine/analysis/shown_geometry.h"
#include "engine/model/mechanism.h"
#include "engine/model/topology.h"
#include "engine/numeric/screw_check.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::draw {

using engine::Axis;
using engine::JointRef;
using engine::JointType;
using engine::Mechanism;
using engine::NumericOptions;
using engine::Realisation;

/// Length (unit scale of the realisation, points in a box of size ~1) given
/// to a run of prismatic joints at the free end of a leg, and the radius at
/// which the joints of a common point shared by several legs (a spherical
/// mechanism) sit around that point: large enough to read, small against the
/// box.
inline constexpr double kDisplayGuideLength = 0.5;
inline constexpr double kDisplaySphereRadius = 0.45;

/// The realisation on which CheckNumerically(mechanism, options) computes its
/// results (the seed after any resampling for an ambiguous rank), with each
/// axis point moved to where its joint is drawn: a revolute joint's point
/// moves along its own line (the line, and so every result, is unchanged); a
/// prismatic joint's point, which carries no kinematic meaning, is placed
/// between its neighbours. `seed` is the numeric check's seed. Throws
/// InvalidMechanism when the closure admits no geometry.
Realisation DisplayRealisation(const Mechanism& mechanism, const NumericOptions& options = {});

/// The realisation a picture or a model shows (engine::ChooseGeometry: the
/// textbook layout where it moves as the generic realisation does), its
/// joints placed: the textbook layout's revolute joints where the layout put
/// them, the generic one's as DisplayRealisation places them.
engine::ShownGeometry DisplayGeometry(const Mechanism& mechanism, engine::GeometryChoice choice,
                                      const NumericOptions& options = {});

/// Where PlaceJoints draws a revolute joint outside a common point.
enum class RevolutePlacement {
  kNearestToPrevious,  ///< the point of its line nearest the joint before it
  kAsRealised,         ///< the realisation's own point of the line
};

/// Places the joints of `realisation` for display (see DisplayRealisation):
/// a revolute joint at the point of its line nearest the joint before it; the
/// joints of a common point of one leg (an S) at that point; the joints of a
/// common point that several legs share at kDisplaySphereRadius from it; a
/// prismatic joint between its neighbours. Deterministic.
Realisation PlaceJoints(const Mechanism& mechanism, const Realisation& realisation,
                        RevolutePlacement revolute = RevolutePlacement::kNearestToPrevious);

/// One joint at a configuration, in the base frame.
struct PlacedJoint {
  JointRef ref;
  JointType type = JointType::kRevolute;
  /// The axis as the link before the joint carries it; `axis.point` is where
  /// the joint is drawn (for a prismatic joint: its guide).
  Axis axis;
  /// The same point carried by the link after the joint: equal to
  /// `axis.point` for a revolute joint, moved along the axis by the joint
  /// displacement for a prismatic one (its slider).
  Eigen::Vector3d slider = Eigen::Vector3d::Zero();
};

struct PlacedLeg {
  std::vector<PlacedJoint> joints;  ///< base to platform
  /// Where the leg meets the base (its first joint) and the platform (the
  /// slider of its last joint).
  Eigen::Vector3d base_attachment = Eigen::Vector3d::Zero();
  Eigen::Vector3d platform_attachment = Eigen::Vector3d::Zero();
};

struct MechanismGeometry {
  std::vector<PlacedLeg> legs;
  std::uint64_t seed = 0;  ///< of the realisation (RealiseGeometry)
};

/// The joints of a display realisation at joint values `q` (one per global
/// joint, radians or realisation length units; empty means all zero, the
/// realisation's own pose). Each leg is moved by its own joints, so the
/// platform attachments close only where `q` satisfies the loop closure.
MechanismGeometry PlaceAt(const Mechanism& mechanism, const Realisation& realisation,
                          const Eigen::VectorXd& q = {});

}  // namespace pocsynth::draw
