// Driving coordinates from the first order (the rotations' image and the
// pure translations, each on the coordinates it projects on best), then
// finite steps along the motion with the driving coordinates prescribed:
// a coordinate moved by a step follows, whatever the order of the coupling
// (the symmetric 3-RPS couples x and y to its tilts at second order
// only, which a first-order reading would miss).
#include "engine/analysis/parasitic_motion.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/numeric/first_order.h"
#include "engine/numeric/loop_kinematics.h"

namespace pocsynth::engine {

namespace {

using Coordinates = Eigen::Matrix<double, kPlatformCoordinates, 1>;

// The driving coordinates are reached to this, far below
// kParasiticTolerance; the steps converge at least linearly, by the
// rotation vector's O(angle) difference from the angular velocity.
constexpr double kPathConverged = 1e-11;
constexpr int kPathIterations = 30;
constexpr int kPathStages = 5;
// Two projections count as equally good when their scores (|det| of an
// orthonormal basis's rows) differ by less than this: the first in
// coordinate order is taken, so a symmetric layout names x before y.
constexpr double kEquallyGood = 1e-6;

// Where a leg meets the platform: its last joint's point, or the centre of
// the common point it belongs to inside the leg (a platform S).
Eigen::Vector3d AttachmentOf(const Mechanism& mechanism, const Realisation& realisation, int leg) {
  const Closure& closure = mechanism.closure();
  const int last = mechanism.Global(leg, mechanism.joint_count(leg) - 1);
  const Axis& axis = realisation.axes[last];
  if (closure.PointClass(last) < 0) return axis.point;
  for (int j = 0; j + 1 < mechanism.joint_count(leg); ++j) {
    const int g = mechanism.Global(leg, j);
    if (closure.PointClass(g) != closure.PointClass(last) ||
        closure.type(g) != JointType::kRevolute) {
      continue;
    }
    if (axis.direction.cross(realisation.axes[g].direction).norm() > 1e-6) {
      return MeetingPoint(axis, realisation.axes[g]);
    }
  }
  return axis.point;
}

Eigen::Vector3d CentreOf(const Mechanism& mechanism, const Realisation& realisation) {
  Eigen::Vector3d revolute = Eigen::Vector3d::Zero();
  Eigen::Vector3d all = Eigen::Vector3d::Zero();
  int revolutes = 0;
  for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
    const int g = mechanism.Global(leg, mechanism.joint_count(leg) - 1);
    const Eigen::Vector3d attachment = AttachmentOf(mechanism, realisation, leg);
    all += attachment;
    if (mechanism.closure().type(g) != JointType::kRevolute) continue;
    revolute += attachment;
    ++revolutes;
  }
  return revolutes > 0 ? Eigen::Vector3d(revolute / revolutes)
                       : Eigen::Vector3d(all / mechanism.leg_count());
}

Coordinates CoordinatesOf(const LoopState& state, const Eigen::Vector3d& centre) {
  const Pose& platform = state.platform.front();
  Coordinates c;
  c.head<3>() = platform.rotation * centre + platform.translation - centre;
  const Eigen::AngleAxisd rotation(platform.rotation);
  c.tail<3>() = rotation.angle() * rotation.axis();
  return c;
}

// The `size` of the three coordinates (offset `first`) on which the columns
// of `basis` (orthonormal, 3 x size) project best.
std::vector<int> BestCoordinates(const Eigen::MatrixXd& basis, int first) {
  const int size = static_cast<int>(basis.cols());
  std::vector<std::vector<int>> subsets;
  for (int mask = 0; mask < 8; ++mask) {
    if (__builtin_popcount(mask) != size) continue;
    std::vector<int> subset;
    for (int i = 0; i < 3; ++i) {
      if (mask & (1 << i)) subset.push_back(i);
    }
    subsets.push_back(subset);
  }
  std::sort(subsets.begin(), subsets.end());
  std::vector<double> score;
  double best = 0.0;
  for (const auto& subset : subsets) {
    Eigen::MatrixXd rows(size, size);
    for (int i = 0; i < size; ++i) rows.row(i) = basis.row(subset[i]);
    score.push_back(size == 0 ? 1.0 : std::abs(rows.determinant()));
    best = std::max(best, score.back());
  }
  for (std::size_t s = 0; s < subsets.size(); ++s) {
    if (score[s] < best - kEquallyGood) continue;
    std::vector<int> out;
    for (int i : subsets[s]) out.push_back(first + i);
    return out;
  }
  return {};
}

// Follows the motion to prescribed driving coordinates by Newton steps on
// the motion: at each configuration the closure kernel and the driving
// coordinates' rates over it (the first order there), a step in the kernel
// towards the target, a projection back onto the loop closure
// (LoopKinematics::Project). The target is approached in kPathStages
// stages, so that each starts within the first order's reach.
class PathFollower {
 public:
  PathFollower(const LoopKinematics& kinematics, const Eigen::Vector3d& centre,
               std::vector<int> driving)
      : kinematics_(kinematics), centre_(centre), driving_(std::move(driving)) {}

  // The coordinates where the driving ones are `target`; nullopt when a
  // projection or the steps do not converge.
  std::optional<Coordinates> At(const Eigen::VectorXd& target) const {
    JointVector q = JointVector::Zero(kinematics_.total());
    LoopState state;
    kinematics_.Evaluate(q, state);
    Coordinates c = CoordinatesOf(state, centre_);
    for (int stage = 1; stage <= kPathStages; ++stage) {
      const Eigen::VectorXd goal = target * (static_cast<double>(stage) / kPathStages);
      bool reached = false;
      for (int iteration = 0; iteration < kPathIterations && !reached; ++iteration) {
        const Eigen::VectorXd error = Driving(c) - goal;
        if (!error.allFinite()) return std::nullopt;
        if (error.norm() < kPathConverged) {
          reached = true;
          break;
        }
        q -= KernelStep(state, error);
        if (!kinematics_.Project(q, state)) return std::nullopt;
        c = CoordinatesOf(state, centre_);
      }
      if (!reached) return std::nullopt;
    }
    return c;
  }

 private:
  Eigen::VectorXd Driving(const Coordinates& c) const {
    Eigen::VectorXd out(driving_.size());
    for (std::size_t i = 0; i < driving_.size(); ++i) out(static_cast<int>(i)) = c(driving_[i]);
    return out;
  }

  // The joint step in the closure kernel at `state` whose first-order change
  // of the driving coordinates is `error` (least norm).
  JointVector KernelStep(const LoopState& state, const Eigen::VectorXd& error) const {
    const first_order::FirstOrder first =
        first_order::FirstOrderAt(state.twists, kinematics_.total());
    const LegTwists& leg = state.twists.front();
    const int f = static_cast<int>(leg.cols());
    const Pose& platform = state.platform.front();
    const Eigen::Vector3d moved_centre = platform.rotation * centre_ + platform.translation;
    Eigen::MatrixXd map(driving_.size(), first.kernel.cols());
    for (int k = 0; k < first.kernel.cols(); ++k) {
      const Twist twist = leg * first.kernel.col(k).head(f);
      Coordinates rate;
      rate.head<3>() = twist.tail<3>() + twist.head<3>().cross(moved_centre);
      // The rotation vector's rate is the angular velocity up to O(angle).
      rate.tail<3>() = twist.head<3>();
      for (std::size_t i = 0; i < driving_.size(); ++i) map(i, k) = rate(driving_[i]);
    }
    const Eigen::VectorXd a = map.completeOrthogonalDecomposition().solve(error);
    return first.kernel * a;
  }

  const LoopKinematics& kinematics_;
  const Eigen::Vector3d centre_;
  const std::vector<int> driving_;
};

std::string Joined(const std::vector<std::string>& words) {
  if (words.size() <= 1) return words.empty() ? std::string() : words.front();
  std::vector<std::string> head(words.begin(), words.end() - 1);
  return fmt::format("{} and {}", fmt::join(head, ", "), words.back());
}

}  // namespace

const char* CoordinateName(int coordinate) {
  static constexpr const char* kNames[kPlatformCoordinates] = {"x", "y", "z", "rx", "ry", "rz"};
  return kNames[coordinate];
}

std::string CoordinateList(const std::vector<int>& coordinates) {
  std::vector<std::string> names;
  for (int c : coordinates) names.emplace_back(CoordinateName(c));
  return Joined(names);
}

std::string FollowingText(const ParasiticMotion& motion) {
  std::vector<std::pair<std::vector<int>, std::vector<int>>> groups;  // on -> followers
  for (const FollowingCoordinate& f : motion.following) {
    auto found = std::find_if(groups.begin(), groups.end(),
                              [&f](const auto& group) { return group.first == f.on; });
    if (found == groups.end()) {
      groups.push_back({f.on, {f.coordinate}});
    } else {
      found->second.push_back(f.coordinate);
    }
  }
  if (groups.empty()) return "none";
  std::vector<std::string> parts;
  for (const auto& [on, followers] : groups) {
    parts.push_back(fmt::format("{} {} {}", CoordinateList(followers),
                                followers.size() == 1 ? "follows" : "follow", CoordinateList(on)));
  }
  return fmt::format("{}", fmt::join(parts, "; "));
}

ParasiticMotion AnalyseParasiticMotion(const Mechanism& mechanism, const Realisation& realisation) {
  ParasiticMotion out;
  out.centre = CentreOf(mechanism, realisation);
  const LoopKinematics kinematics(mechanism, realisation);
  const first_order::FirstOrder first =
      first_order::FirstOrderAt(kinematics.home(), kinematics.total());
  if (!first.clear || !first.platform_clear) {
    out.why = "the ranks at the reference configuration are not clear";
    return out;
  }
  const int d = static_cast<int>(first.platform.cols());
  if (d == 0) {
    out.fixed = {0, 1, 2, 3, 4, 5};
    out.decided = true;  // the platform does not move: nothing follows
    return out;
  }
  // The platform twists at the centre, as coordinates (x y z rx ry rz).
  Eigen::MatrixXd twists(kPlatformCoordinates, d);
  for (int i = 0; i < d; ++i) {
    const Eigen::Vector3d w = first.platform.col(i).head<3>();
    twists.col(i).head<3>() = first.platform.col(i).tail<3>() + w.cross(out.centre);
    twists.col(i).tail<3>() = w;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> angular(twists.bottomRows(3),
                                                  Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int r = first.r;
  const int t = d - r;
  std::vector<int> driving = BestCoordinates(angular.matrixU().leftCols(r), 3);
  if (t > 0) {
    // The pure translations: platform twists with no rotation.
    const Eigen::MatrixXd pure = twists.topRows(3) * angular.matrixV().rightCols(t);
    const Eigen::JacobiSVD<Eigen::MatrixXd> translations(pure, Eigen::ComputeThinU);
    const std::vector<int> chosen = BestCoordinates(translations.matrixU().leftCols(t), 0);
    driving.insert(driving.begin(), chosen.begin(), chosen.end());
  }
  out.driving = driving;

  const PathFollower follower(kinematics, out.centre, driving);
  // Samples: +-step along each driving coordinate alone, then each pair.
  std::map<std::pair<int, int>, Coordinates> single;  // (i, sign)
  std::map<std::pair<int, int>, Coordinates> pair;
  for (int i = 0; i < d; ++i) {
    for (int sign : {1, -1}) {
      Eigen::VectorXd target = Eigen::VectorXd::Zero(d);
      target(i) = sign * kParasiticStep;
      const std::optional<Coordinates> c = follower.At(target);
      if (!c) {
        out.why = fmt::format("the motion could not be followed along {}", CoordinateName(driving[i]));
        return out;
      }
      single[{i, sign}] = *c;
    }
    for (int k = i + 1; k < d; ++k) {
      Eigen::VectorXd target = Eigen::VectorXd::Zero(d);
      target(i) = target(k) = kParasiticStep;
      const std::optional<Coordinates> c = follower.At(target);
      if (!c) {
        out.why = fmt::format("the motion could not be followed along {} and {}",
                              CoordinateName(driving[i]), CoordinateName(driving[k]));
        return out;
      }
      pair[{i, k}] = *c;
    }
  }
  for (int c = 0; c < kPlatformCoordinates; ++c) {
    if (std::find(driving.begin(), driving.end(), c) != driving.end()) continue;
    std::vector<char> depends(d, 0);
    for (int i = 0; i < d; ++i) {
      for (int sign : {1, -1}) {
        if (std::abs(single[{i, sign}](c)) > kParasiticTolerance) depends[i] = 1;
      }
      for (int k = i + 1; k < d; ++k) {
        const double cross = pair[{i, k}](c) - single[{i, 1}](c) - single[{k, 1}](c);
        if (std::abs(cross) > kParasiticTolerance) depends[i] = depends[k] = 1;
      }
    }
    FollowingCoordinate following{c, {}};
    for (int i = 0; i < d; ++i) {
      if (depends[i]) following.on.push_back(driving[i]);
    }
    if (following.on.empty()) {
      out.fixed.push_back(c);
    } else {
      out.following.push_back(std::move(following));
    }
  }
  out.decided = true;
  return out;
}

}  // namespace pocsynth::engine
