// Joint placement along the realised axes, and forward kinematics of the
// placed points by product of exponentials (the screw check's convention:
// the current axis of a joint is its home axis moved by the joints before it).
#include "draw/mechanism_geometry.h"

#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "engine/check.h"

namespace pocsynth::draw {

using namespace engine;  // this unit builds on the engine's model throughout

namespace {

// Below this |u x v| two unit directions count as parallel when the meeting
// point of two lines is computed (the formula divides by |u x v|^2); members
// of one common-point class that are not coaxial are far more apart.
constexpr double kParallelForMeeting = 1e-6;

Eigen::Vector3d ClosestOnLine(const Axis& line, const Eigen::Vector3d& x) {
  return line.point + (x - line.point).dot(line.direction) * line.direction;
}

// The common point of joint g's point class, and whether joints of other legs
// share it; nullopt when g is in no class or every member is coaxial with it.
struct SharedPoint {
  Eigen::Vector3d point;
  bool across_legs = false;
};
std::optional<SharedPoint> CommonPointOf(const Mechanism& mechanism, const Realisation& real,
                                         int g, int leg) {
  const Closure& closure = mechanism.closure();
  const int point_class = closure.PointClass(g);
  if (point_class < 0) return std::nullopt;
  std::optional<SharedPoint> out;
  bool across = false;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    for (int j = 0; j < mechanism.joint_count(l); ++j) {
      const int h = mechanism.Global(l, j);
      if (h == g || closure.PointClass(h) != point_class) continue;
      if (l != leg) across = true;
      if (!out && real.axes[g].direction.cross(real.axes[h].direction).norm() >
                      kParallelForMeeting) {
        out = SharedPoint{MeetingPoint(real.axes[g], real.axes[h]), false};
      }
    }
  }
  if (out) out->across_legs = across;
  return out;
}

// Rigid motion of one joint: rotation about its line by q, or translation
// along its direction by q.
Eigen::Isometry3d JointMotion(JointType type, const Axis& axis, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (type == JointType::kRevolute) {
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(q, axis.direction).toRotationMatrix();
    motion.linear() = rotation;
    motion.translation() = axis.point - rotation * axis.point;
  } else {
    motion.translation() = q * axis.direction;
  }
  return motion;
}

// The unit vector of `direction`'s line whose z component is >= 0 (up) or
// <= 0 (down), so that free guides point away from base or platform.
Eigen::Vector3d Oriented(const Eigen::Vector3d& direction, bool up) {
  return (direction.z() >= 0.0) == up ? direction : Eigen::Vector3d(-direction);
}

void PlaceLeg(const Mechanism& mechanism, const Realisation& real, int leg,
              RevolutePlacement revolute, Realisation& placed) {
  const int f = mechanism.joint_count(leg);
  const Closure& closure = mechanism.closure();
  std::vector<std::optional<Eigen::Vector3d>> location(f);
  // Revolute joints first, in order, each from the location before it.
  std::optional<Eigen::Vector3d> cursor;
  for (int j = 0; j < f; ++j) {
    const int g = mechanism.Global(leg, j);
    if (closure.type(g) != JointType::kRevolute) continue;
    const Axis& axis = real.axes[g];
    const Eigen::Vector3d from = cursor.value_or(axis.point);
    if (const auto shared = CommonPointOf(mechanism, real, g, leg)) {
      if (shared->across_legs) {
        // Spread around the common point: the first joint below it, the
        // others on the side of the joint before them.
        Eigen::Vector3d u = axis.direction;
        if (!cursor) {
          u = Oriented(u, /*up=*/false);
        } else if ((from - shared->point).dot(u) < 0.0) {
          u = -u;
        }
        location[j] = shared->point + kDisplaySphereRadius * u;
      } else {
        location[j] = shared->point;  // the joints of an S (or a U written with *)
      }
    } else if (revolute == RevolutePlacement::kAsRealised) {
      location[j] = axis.point;
    } else {
      location[j] = ClosestOnLine(axis, from);
    }
    cursor = location[j];
  }
  // Prismatic runs: evenly between the revolute joints around them; a run at
  // a free end gets a guide of kDisplayGuideLength along its first joint.
  for (int j = 0; j < f;) {
    const int g = mechanism.Global(leg, j);
    if (closure.type(g) != JointType::kPrismatic) {
      ++j;
      continue;
    }
    int end = j;
    while (end < f && closure.type(mechanism.Global(leg, end)) == JointType::kPrismatic) ++end;
    const int n = end - j;
    std::optional<Eigen::Vector3d> before = j > 0 ? location[j - 1] : std::nullopt;
    std::optional<Eigen::Vector3d> after = end < f ? location[end] : std::nullopt;
    const Eigen::Vector3d u = real.axes[g].direction;
    if (!before && !after) {
      // A leg of prismatic joints only: start at the leg's slot on a circle.
      const double angle = 2.0 * M_PI * leg / mechanism.leg_count();
      before = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0) * 0.5;
    }
    if (!before) before = *after - kDisplayGuideLength * Oriented(u, /*up=*/true);
    if (!after) after = *before + kDisplayGuideLength * Oriented(u, /*up=*/true);
    for (int i = 0; i < n; ++i) {
      const double s = static_cast<double>(i + 1) / (n + 1);
      location[j + i] = *before + s * (*after - *before);
    }
    j = end;
  }
  for (int j = 0; j < f; ++j) {
    POCSYNTH_CHECK(location[j].has_value());
    placed.axes[mechanism.Global(leg, j)].point = *location[j];
  }
}

}  // namespace

Realisation PlaceJoints(const Mechanism& mechanism, const Realisation& realisation,
                        RevolutePlacement revolute) {
  POCSYNTH_CHECK(static_cast<int>(realisation.axes.size()) == mechanism.total_joints());
  Realisation placed = realisation;
  for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
    PlaceLeg(mechanism, realisation, leg, revolute, placed);
  }
  return placed;
}

Realisation DisplayRealisation(const Mechanism& mechanism, const NumericOptions& options) {
  return DisplayGeometry(mechanism, engine::GeometryChoice::kGeneric, options).realisation;
}

engine::ShownGeometry DisplayGeometry(const Mechanism& mechanism, engine::GeometryChoice choice,
                                      const NumericOptions& options) {
  engine::ShownGeometry shown = engine::ChooseGeometry(mechanism, choice, options);
  // The layout spread its joints along the leg on purpose; the generic
  // realisation's points are random, so they are walked along the lines.
  shown.realisation = PlaceJoints(mechanism, shown.realisation,
                                  shown.presentation ? RevolutePlacement::kAsRealised
                                                     : RevolutePlacement::kNearestToPrevious);
  return shown;
}

MechanismGeometry PlaceAt(const Mechanism& mechanism, const Realisation& realisation,
                          const Eigen::VectorXd& q) {
  POCSYNTH_CHECK(q.size() == 0 || q.size() == mechanism.total_joints());
  MechanismGeometry out;
  out.seed = realisation.seed;
  for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
    PlacedLeg placed;
    Eigen::Isometry3d prefix = Eigen::Isometry3d::Identity();
    for (int j = 0; j < mechanism.joint_count(leg); ++j) {
      const int g = mechanism.Global(leg, j);
      const JointType type = mechanism.closure().type(g);
      const Axis& home = realisation.axes[g];
      const Eigen::Isometry3d after =
          prefix * JointMotion(type, home, q.size() == 0 ? 0.0 : q(g));
      PlacedJoint joint;
      joint.ref = {leg, j};
      joint.type = type;
      joint.axis.direction = prefix.linear() * home.direction;
      joint.axis.point = prefix * home.point;
      joint.slider = after * home.point;
      placed.joints.push_back(joint);
      prefix = after;
    }
    placed.base_attachment = placed.joints.front().axis.point;
    placed.platform_attachment = placed.joints.back().slider;
    out.legs.push_back(std::move(placed));
  }
  return out;
}

}  // namespace pocsynth::draw
