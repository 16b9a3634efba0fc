// Textbook start, then projection onto the closure: directions are the
// nonlinear part (unit vectors, parallel classes, perpendicular pairs, plane
// normals), solved by minimum-norm Newton steps; with them fixed the points
// (coaxial lines, common points, plane offsets) are a linear system, solved
// by minimum-norm corrections of the start. Every residual is written for
// every pair of a class, so that the system is invariant under turning the
// legs of a group onto each other and its minimum-norm steps keep a
// symmetric start symmetric up to round-off; each step is then made exactly
// symmetric again (SymmetriseDirections, SymmetrisePoints).
#include "engine/realisation/presentation_realisation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/check.h"
#include "engine/random.h"

namespace pocsynth::engine {

namespace {

// Starts tried: each round turns one more joint's start off its role (or all
// of them, after a failed projection); a mechanism of 36 joints needs at most
// a few per leg.
constexpr int kRounds = 32;
constexpr int kDirectionIterations = 60;
// Residual of the direction system at which Newton has converged: far below
// kRealisationTolerance, at round-off for unit vectors.
constexpr double kDirectionConverged = 1e-13;
// Relative rank cut of the minimum-norm steps: the systems are redundant by
// construction (every pair of a class), so their Jacobians are rank-deficient.
constexpr double kStepCut = 1e-10;
// Projections of the points, each followed by making the legs of a group
// exact turned copies again.
constexpr int kSymmetricRounds = 4;
// Sideways offset of a leg's middle joints (an elbow, so that a planar leg
// reads as links and not as one line), at the scale of the base radius.
constexpr double kElbow = 0.25;
constexpr double kRadialElbow = 0.6;
// Size of the first turn of a joint's start off its role direction, and
// its growth when the joint needs turning again.
constexpr double kFirstTurn = 0.5;
// The first revolute axis of a leg starts on the tangent tilted up by this
// angle, and each further one of the leg is turned about the leg by kFan, so
// that no two starts are parallel or perpendicular by accident.
constexpr double kTilt = M_PI / 6.0;
constexpr double kFan = M_PI / 3.0;
constexpr double kTurnGrowth = 1.6;

bool EqualLegs(const Mechanism& mechanism, int a, int b) {
  if (mechanism.joint_count(a) != mechanism.joint_count(b)) return false;
  const Closure& closure = mechanism.closure();
  const int f = mechanism.joint_count(a);
  for (int i = 0; i < f; ++i) {
    if (closure.type(mechanism.Global(a, i)) != closure.type(mechanism.Global(b, i))) return false;
    for (int j = i + 1; j < f; ++j) {
      if (closure.DisplayCode(mechanism.Global(a, i), mechanism.Global(a, j)) !=
          closure.DisplayCode(mechanism.Global(b, i), mechanism.Global(b, j))) {
        return false;
      }
    }
  }
  return true;
}

LegStation OnCircle(double angle, int group) {
  LegStation station;
  const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
  station.base = kPresentationBaseRadius * radial;
  station.platform =
      kPresentationPlatformRadius * radial + kPresentationHeight * Eigen::Vector3d::UnitZ();
  station.angle = angle;
  station.group = group;
  return station;
}

LegStation OnAxis(int group) {
  LegStation station;
  station.platform = kPresentationHeight * Eigen::Vector3d::UnitZ();
  station.central = true;
  station.group = group;
  return station;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// How far each joint's start is turned off its role direction, by group and
// joint of the leg, with the direction of the turn in the leg's own frame
// (radial, tangent, up), so that every leg of a group is turned alike.
struct Turn {
  double size = 0.0;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
};

class Layout {
 public:
  explicit Layout(const Mechanism& mechanism)
      : mechanism_(mechanism),
        closure_(mechanism.closure()),
        n_(closure_.size()),
        stations_(LegStations(mechanism)) {
    int groups = 0;
    for (const LegStation& s : stations_) groups = std::max(groups, s.group + 1);
    turns_.assign(groups, std::vector<Turn>(kMaxLegJoints));
    group_legs_.assign(groups, {});
    for (int leg = 0; leg < mechanism.leg_count(); ++leg) group_legs_[stations_[leg].group].push_back(leg);
    first_of_group_.assign(groups, -1);
    symmetric_.assign(groups, 0);
    for (int g = 0; g < groups; ++g) {
      first_of_group_[g] = group_legs_[g].front();
      symmetric_[g] = group_legs_[g].size() >= 2 && !stations_[group_legs_[g].front()].central;
    }
    for (int j = 0; j < n_; ++j) {
      const int plane = closure_.PlaneClass(j);
      if (plane >= 0 && !plane_var_.count(plane)) {
        const int var = n_ + static_cast<int>(plane_var_.size());
        plane_var_[plane] = var;
        plane_of_var_.push_back(plane);
      }
    }
    vars_ = n_ + static_cast<int>(plane_var_.size());
  }

  std::optional<Realisation> Run(std::string* why) {
    std::string reason = "no start was tried";
    for (int round = 0; round < kRounds; ++round) {
      Start();
      if (!SolveDirections()) {
        reason = "the directions of the relations did not converge from the start";
        TurnAll(round);
        continue;
      }
      SolvePoints();
      Realisation realisation = Assemble();
      const std::string broken =
          FindViolatedRelation(closure_, realisation.axes, kRealisationTolerance);
      if (!broken.empty()) {
        reason = broken;
        TurnAll(round);
        continue;
      }
      const std::optional<UnimpliedRelation> unimplied = FindUnimplied(closure_, realisation);
      if (!unimplied) return realisation;
      reason = unimplied->text + ", which no relation states";
      TurnLater(*unimplied, round);
    }
    if (why != nullptr) *why = reason;
    return std::nullopt;
  }

 private:
  // The leg's frame at its station: radial, tangent, up.
  Eigen::Matrix3d Frame(int leg) const {
    const double angle = stations_[leg].angle;
    Eigen::Matrix3d frame;
    frame.col(0) = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    frame.col(1) = Eigen::Vector3d(-std::sin(angle), std::cos(angle), 0.0);
    frame.col(2) = Eigen::Vector3d::UnitZ();
    return frame;
  }

  // A class with joints in two legs of one group at different angles must
  // be turned onto itself by the symmetry. Under a third of a turn or less
  // only z is; under a half turn (two legs opposite) every horizontal line
  // is too: two coaxial axes then lie on the diameter through both legs
  // (the Exechon's two U axes), two parallel ones along the tangent.
  std::optional<Eigen::Vector3d> Pinned(int g, const Eigen::Matrix3d& frame) const {
    const JointRef ref = mechanism_.RefOf(g);
    const LegStation& station = stations_[ref.leg];
    bool shared = false;
    bool half_turns_only = true;
    bool coaxial = false;
    for (int h = 0; h < n_; ++h) {
      const int leg = mechanism_.RefOf(h).leg;
      if (leg == ref.leg || stations_[leg].group != station.group || !closure_.Parallel(g, h)) {
        continue;
      }
      const double turn = std::abs(std::remainder(stations_[leg].angle - station.angle, 2.0 * M_PI));
      if (turn < 1e-9) continue;
      shared = true;
      half_turns_only = half_turns_only && std::abs(turn - M_PI) < 1e-9;
      coaxial = coaxial || (closure_.type(g) == JointType::kRevolute &&
                            closure_.type(h) == JointType::kRevolute && closure_.Coaxial(g, h));
    }
    if (!shared) return std::nullopt;
    if (!half_turns_only) return Eigen::Vector3d::UnitZ();
    return coaxial ? Eigen::Vector3d(frame.col(0)) : Eigen::Vector3d(frame.col(1));
  }

  // A joint's role direction: revolute axes fan about the leg, starting from
  // the tangent tilted up by kTilt (horizontal tangents of a general base all
  // meet in its plane); prismatic joints along the leg, later ones fanned.
  Eigen::Vector3d Role(int g, const Eigen::Matrix3d& frame, const Eigen::Vector3d& along,
                       int revolute_index, int prismatic_index) const {
    if (const std::optional<Eigen::Vector3d> pinned = Pinned(g, frame)) return *pinned;
    if (closure_.type(g) == JointType::kRevolute) {
      const Eigen::Vector3d tilted =
          std::cos(kTilt) * frame.col(1) + std::sin(kTilt) * frame.col(2);
      return Eigen::AngleAxisd(kFan * revolute_index, along) * tilted;
    }
    return Eigen::AngleAxisd(kFan * prismatic_index, Eigen::Vector3d(frame.col(1))) * along;
  }

  void Start() {
    start_direction_.assign(vars_, Eigen::Vector3d::UnitZ());
    start_point_.assign(n_, Eigen::Vector3d::Zero());
    for (int leg = 0; leg < mechanism_.leg_count(); ++leg) {
      const LegStation& station = stations_[leg];
      const Eigen::Matrix3d frame = Frame(leg);
      const Eigen::Vector3d along = (station.platform - station.base).normalized();
      const int f = mechanism_.joint_count(leg);
      int revolutes = 0;
      int prismatics = 0;
      for (int j = 0; j < f; ++j) {
        const int g = mechanism_.Global(leg, j);
        const double s = f > 1 ? static_cast<double>(j) / (f - 1) : 0.0;
        // Sideways (tangent) by a half wave, and radially by a full one, so
        // that no two middle joints line up along the leg (axes along the
        // leg would be coaxial).
        const Eigen::Vector3d elbow =
            station.central ? Eigen::Vector3d::Zero()
                            : Eigen::Vector3d(kElbow * (std::sin(M_PI * s) * frame.col(1) +
                                                        kRadialElbow * std::sin(2.0 * M_PI * s) *
                                                            frame.col(0)));
        start_point_[g] = station.base + s * (station.platform - station.base) + elbow;
        const bool revolute = closure_.type(g) == JointType::kRevolute;
        const Eigen::Vector3d role =
            Role(g, frame, along, revolute ? revolutes++ : 0, revolute ? 0 : prismatics++);
        const Turn& turn = turns_[station.group][j];
        start_direction_[g] = (role + turn.size * (frame * turn.local)).normalized();
      }
    }
    // The joints of a common point inside one leg (an S, a U written with *)
    // start at one point: the leg's end where the class holds its first or
    // last joint (a platform S centred on the platform circle), else their
    // mean.
    std::map<int, std::vector<int>> points;
    for (int g = 0; g < n_; ++g) {
      if (closure_.PointClass(g) >= 0) points[closure_.PointClass(g)].push_back(g);
    }
    for (const auto& [c, members] : points) {
      const int leg = mechanism_.RefOf(members.front()).leg;
      bool one_leg = true;
      Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
      for (int g : members) {
        one_leg = one_leg && mechanism_.RefOf(g).leg == leg;
        anchor += start_point_[g] / static_cast<double>(members.size());
      }
      if (!one_leg) continue;
      for (int g : members) {
        const int j = mechanism_.RefOf(g).joint;
        if (j == 0 || j == mechanism_.joint_count(leg) - 1) anchor = start_point_[g];
      }
      for (int g : members) start_point_[g] = anchor;
    }
    // A plane's normal starts as the one its members' starts fit best.
    for (const auto& [plane, var] : plane_var_) {
      Eigen::MatrixXd rows(0, 3);
      int reference = -1;
      for (int j = 0; j < n_; ++j) {
        if (closure_.PlaneClass(j) != plane) continue;
        rows.conservativeResize(rows.rows() + 1, 3);
        rows.row(rows.rows() - 1) = start_direction_[j].transpose();
        if (closure_.type(j) != JointType::kRevolute) continue;
        if (reference < 0) {
          reference = j;
          continue;
        }
        rows.conservativeResize(rows.rows() + 1, 3);
        rows.row(rows.rows() - 1) = (start_point_[j] - start_point_[reference]).transpose();
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeFullV);
      Eigen::Vector3d normal = svd.matrixV().col(2);
      if (normal.z() < 0.0) normal = -normal;
      start_direction_[var] = normal;
    }
  }

  int ClassOfVar(int var) const {
    return closure_.DirectionOfNode(var < n_ ? var : n_ + plane_of_var_[var - n_]);
  }

  // Newton on the direction system: unit vectors, every pair of a class
  // parallel, every pair of perpendicular classes perpendicular, a plane's
  // members normal to its normal.
  bool SolveDirections() {
    struct Term {
      int a;
      int b;  // -1: |a| = 1; else a x b = 0 (parallel) or a . b = 0
      bool parallel;
    };
    std::vector<Term> terms;
    std::map<int, std::vector<int>> by_class;
    for (int v = 0; v < vars_; ++v) {
      terms.push_back({v, -1, false});
      by_class[ClassOfVar(v)].push_back(v);
    }
    for (const auto& [c, members] : by_class) {
      for (std::size_t i = 0; i < members.size(); ++i) {
        for (std::size_t k = i + 1; k < members.size(); ++k) {
          terms.push_back({members[i], members[k], true});
        }
      }
    }
    for (const auto& [a, b] : closure_.PerpendicularPairs()) {
      const auto ia = by_class.find(a);
      const auto ib = by_class.find(b);
      if (ia == by_class.end() || ib == by_class.end()) continue;
      for (int u : ia->second) {
        for (int w : ib->second) terms.push_back({u, w, false});
      }
    }
    for (int j = 0; j < n_; ++j) {
      const int plane = closure_.PlaneClass(j);
      if (plane >= 0) terms.push_back({plane_var_.at(plane), j, false});
    }
    int rows = 0;
    for (const Term& t : terms) rows += t.b >= 0 && t.parallel ? 3 : 1;
    direction_ = start_direction_;
    Eigen::MatrixXd jacobian(rows, 3 * vars_);
    Eigen::VectorXd residual(rows);
    for (int iteration = 0; iteration <= kDirectionIterations; ++iteration) {
      jacobian.setZero();
      int row = 0;
      for (const Term& t : terms) {
        const Eigen::Vector3d& a = direction_[t.a];
        if (t.b < 0) {
          residual(row) = a.squaredNorm() - 1.0;
          jacobian.block<1, 3>(row, 3 * t.a) = 2.0 * a.transpose();
          ++row;
          continue;
        }
        const Eigen::Vector3d& b = direction_[t.b];
        if (t.parallel) {
          residual.segment<3>(row) = a.cross(b);
          jacobian.block<3, 3>(row, 3 * t.a) = -Skew(b);
          jacobian.block<3, 3>(row, 3 * t.b) = Skew(a);
          row += 3;
        } else {
          residual(row) = a.dot(b);
          jacobian.block<1, 3>(row, 3 * t.a) = b.transpose();
          jacobian.block<1, 3>(row, 3 * t.b) = a.transpose();
          ++row;
        }
      }
      const double norm = residual.norm();
      if (!std::isfinite(norm)) return false;
      if (norm < kDirectionConverged) {
        for (Eigen::Vector3d& d : direction_) d.normalize();
        return true;
      }
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(jacobian);
      decomposition.setThreshold(kStepCut);
      const Eigen::VectorXd step = decomposition.solve(residual);
      for (int v = 0; v < vars_; ++v) direction_[v] -= step.segment<3>(3 * v);
      SymmetriseDirections();
    }
    return false;
  }

  // The linear point system: coaxial pairs, lines through their class's
  // common point, revolute members of a plane at its offset; the start
  // corrected by the least change that satisfies it.
  void SolvePoints() {
    std::map<int, int> point_var;  // point class -> unknown index (of 3)
    std::vector<int> position(n_, -1);
    int unknowns = 0;
    for (int j = 0; j < n_; ++j) {
      if (closure_.type(j) != JointType::kRevolute) continue;
      position[j] = unknowns;
      unknowns += 3;
    }
    for (int j = 0; j < n_; ++j) {
      const int c = closure_.PointClass(j);
      if (c < 0 || closure_.type(j) != JointType::kRevolute || point_var.count(c)) continue;
      point_var[c] = unknowns;
      unknowns += 3;
    }
    std::map<int, int> offset_var;
    for (int j = 0; j < n_; ++j) {
      const int p = closure_.PlaneClass(j);
      if (p < 0 || closure_.type(j) != JointType::kRevolute || offset_var.count(p)) continue;
      offset_var[p] = unknowns++;
    }
    std::vector<Eigen::RowVectorXd> equations;
    auto add_cross = [&](int first, const Eigen::Matrix3d& a, int second, const Eigen::Matrix3d& b) {
      for (int r = 0; r < 3; ++r) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
        row.segment<3>(first) += a.row(r);
        row.segment<3>(second) += b.row(r);
        equations.push_back(row);
      }
    };
    for (int a = 0; a < n_; ++a) {
      if (position[a] < 0) continue;
      const Eigen::Matrix3d s = Skew(direction_[a]);
      for (int b = a + 1; b < n_; ++b) {
        // (p_b - p_a) x d_a = 0, and the same from b's side, for symmetry.
        if (position[b] < 0 || closure_.LineClass(a) != closure_.LineClass(b)) continue;
        add_cross(position[a], s, position[b], -s);
        const Eigen::Matrix3d t = Skew(direction_[b]);
        add_cross(position[b], t, position[a], -t);
      }
      const int c = closure_.PointClass(a);
      // (x_c - p_a) x d_a = 0.
      if (c >= 0) add_cross(position[a], s, point_var[c], -s);
      const int p = closure_.PlaneClass(a);
      if (p >= 0) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
        row.segment<3>(position[a]) = direction_[plane_var_.at(p)].transpose();
        row(offset_var[p]) = -1.0;
        equations.push_back(row);
      }
    }
    point_ = start_point_;
    if (equations.empty()) return;
    Eigen::MatrixXd a(static_cast<int>(equations.size()), unknowns);
    for (std::size_t r = 0; r < equations.size(); ++r) a.row(static_cast<int>(r)) = equations[r];
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(a);
    decomposition.setThreshold(kStepCut);
    // Projected, then made symmetric again (round-off amplified by the
    // system's conditioning breaks the symmetry at ~1e-8), a few times.
    for (int round = 0; round < kSymmetricRounds; ++round) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(unknowns);
      for (int j = 0; j < n_; ++j) {
        if (position[j] >= 0) x.segment<3>(position[j]) = point_[j];
      }
      std::map<int, int> members;
      for (int j = 0; j < n_; ++j) {
        const int c = closure_.PointClass(j);
        if (c < 0 || position[j] < 0) continue;
        x.segment<3>(point_var[c]) += point_[j];
        ++members[c];
      }
      for (const auto& [c, count] : members) x.segment<3>(point_var[c]) /= count;
      std::map<int, int> plane_members;
      for (int j = 0; j < n_; ++j) {
        const int p = closure_.PlaneClass(j);
        if (p < 0 || position[j] < 0) continue;
        x(offset_var[p]) += direction_[plane_var_.at(p)].dot(point_[j]);
        ++plane_members[p];
      }
      for (const auto& [p, count] : plane_members) x(offset_var[p]) /= count;
      x -= decomposition.solve(a * x);
      for (int j = 0; j < n_; ++j) {
        if (position[j] >= 0) point_[j] = x.segment<3>(position[j]);
      }
      SymmetrisePoints();
    }
  }

  // The turn about z from the first leg of `leg`'s group to `leg`; identity
  // for a leg on the axis or alone in its group.
  Eigen::Matrix3d TurnOf(int leg) const {
    const int first = first_of_group_[stations_[leg].group];
    return Eigen::AngleAxisd(stations_[leg].angle - stations_[first].angle,
                             Eigen::Vector3d::UnitZ())
        .matrix();
  }

  // Legs of groups of two or more on the circle: their joint directions
  // replaced by the turned mean of the group's (signs aligned to the first
  // leg's), and each plane normal of one such leg by its first leg's, turned.
  void SymmetriseDirections() {
    for (int leg = 0; leg < mechanism_.leg_count(); ++leg) {
      const int first = first_of_group_[stations_[leg].group];
      if (leg != first || !symmetric_[stations_[leg].group]) continue;
      for (int j = 0; j < mechanism_.joint_count(leg); ++j) {
        const Eigen::Vector3d reference = direction_[mechanism_.Global(first, j)];
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int other : group_legs_[stations_[leg].group]) {
          const Eigen::Vector3d back = TurnOf(other).transpose() * direction_[mechanism_.Global(other, j)];
          mean += back.dot(reference) >= 0.0 ? back : Eigen::Vector3d(-back);
        }
        if (mean.norm() < 1e-12) continue;
        mean.normalize();
        for (int other : group_legs_[stations_[leg].group]) {
          Eigen::Vector3d& d = direction_[mechanism_.Global(other, j)];
          const Eigen::Vector3d turned = TurnOf(other) * mean;
          d = turned.dot(d) >= 0.0 ? turned : Eigen::Vector3d(-turned);
        }
      }
    }
    for (const auto& [plane, var] : plane_var_) {
      const JointRef member = mechanism_.RefOf(plane);
      const int group = stations_[member.leg].group;
      if (!symmetric_[group] || !PlaneInOneLeg(plane)) continue;
      const int first = first_of_group_[group];
      if (member.leg == first) continue;
      const int mirror = closure_.PlaneClass(mechanism_.Global(first, member.joint));
      if (mirror < 0 || !plane_var_.count(mirror)) continue;
      const Eigen::Vector3d turned = TurnOf(member.leg) * direction_[plane_var_.at(mirror)];
      Eigen::Vector3d& n = direction_[var];
      n = turned.dot(n) >= 0.0 ? turned : Eigen::Vector3d(-turned);
    }
  }

  bool PlaneInOneLeg(int plane) const {
    const int leg = mechanism_.RefOf(plane).leg;
    for (int j = 0; j < n_; ++j) {
      if (closure_.PlaneClass(j) == plane && mechanism_.RefOf(j).leg != leg) return false;
    }
    return true;
  }

  void SymmetrisePoints() {
    for (int group = 0; group < static_cast<int>(group_legs_.size()); ++group) {
      if (!symmetric_[group]) continue;
      const int first = first_of_group_[group];
      for (int j = 0; j < mechanism_.joint_count(first); ++j) {
        if (closure_.type(mechanism_.Global(first, j)) != JointType::kRevolute) continue;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int leg : group_legs_[group]) {
          mean += TurnOf(leg).transpose() * point_[mechanism_.Global(leg, j)];
        }
        mean /= static_cast<double>(group_legs_[group].size());
        for (int leg : group_legs_[group]) point_[mechanism_.Global(leg, j)] = TurnOf(leg) * mean;
      }
    }
  }

  Realisation Assemble() const {
    Realisation realisation;
    realisation.axes.resize(n_);
    for (int j = 0; j < n_; ++j) {
      realisation.axes[j].direction = direction_[j];
      realisation.axes[j].point = point_[j];
    }
    // Every node of a class holds the class's vector (as RealiseDirections
    // gives); a node in no class with a member keeps z, which nothing reads.
    std::map<int, Eigen::Vector3d> class_vector;
    for (int v = 0; v < vars_; ++v) class_vector.emplace(ClassOfVar(v), direction_[v]);
    realisation.node_direction.assign(closure_.DirectionNodeCount(), Eigen::Vector3d::UnitZ());
    for (int node = 0; node < closure_.DirectionNodeCount(); ++node) {
      const auto found = class_vector.find(closure_.DirectionOfNode(node));
      if (found != class_vector.end()) realisation.node_direction[node] = found->second;
    }
    return realisation;
  }

  void TurnJoint(int group, int joint, int round) {
    Turn& turn = turns_[group][joint];
    Random rng(DeriveSeed(static_cast<std::uint64_t>(group) * kMaxLegJoints + joint, round));
    turn.local = Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    turn.size = turn.size == 0.0 ? kFirstTurn : turn.size * kTurnGrowth;
  }

  // A failed projection: turn every joint but the legs' first ones, which
  // keep their textbook role, until that too has failed.
  void TurnAll(int round) {
    bool any = false;
    for (int leg = 0; leg < mechanism_.leg_count(); ++leg) {
      for (int j = 1; j < mechanism_.joint_count(leg); ++j) {
        if (turns_[stations_[leg].group][j].size == 0.0) {
          TurnJoint(stations_[leg].group, j, round);
          any = true;
        }
      }
    }
    if (any) return;
    for (int leg = 0; leg < mechanism_.leg_count(); ++leg) {
      for (int j = 0; j < mechanism_.joint_count(leg); ++j) TurnJoint(stations_[leg].group, j, round);
    }
  }

  // An unstated relation: turn the joint of it that is furthest along its
  // leg, so that the base joints keep their role longest.
  void TurnLater(const UnimpliedRelation& relation, int round) {
    int chosen = relation.a;
    for (int g : {relation.b, relation.c}) {
      if (g < 0) continue;
      const int here = mechanism_.RefOf(g).joint;
      const int best = mechanism_.RefOf(chosen).joint;
      if (here > best || (here == best && g > chosen)) chosen = g;
    }
    const JointRef ref = mechanism_.RefOf(chosen);
    TurnJoint(stations_[ref.leg].group, ref.joint, round);
  }

  const Mechanism& mechanism_;
  const Closure& closure_;
  const int n_;
  const std::vector<LegStation> stations_;
  std::vector<std::vector<Turn>> turns_;
  std::vector<std::vector<int>> group_legs_;
  std::vector<int> first_of_group_;
  std::vector<char> symmetric_;  // a group of two or more legs on the circle
  std::map<int, int> plane_var_;  // plane class -> variable (after the joints)
  std::vector<int> plane_of_var_;
  int vars_ = 0;
  std::vector<Eigen::Vector3d> start_direction_;
  std::vector<Eigen::Vector3d> start_point_;
  std::vector<Eigen::Vector3d> direction_;
  std::vector<Eigen::Vector3d> point_;
};

}  // namespace

std::vector<int> EqualLegGroups(const Mechanism& mechanism) {
  const int k = mechanism.leg_count();
  std::vector<int> group(k, -1);
  int groups = 0;
  for (int leg = 0; leg < k; ++leg) {
    for (int earlier = 0; earlier < leg && group[leg] < 0; ++earlier) {
      if (EqualLegs(mechanism, earlier, leg)) group[leg] = group[earlier];
    }
    if (group[leg] < 0) group[leg] = groups++;
  }
  return group;
}

std::vector<LegStation> LegStations(const Mechanism& mechanism) {
  const int k = mechanism.leg_count();
  const std::vector<int> group = EqualLegGroups(mechanism);
  std::vector<int> size(k, 0);
  for (int g : group) ++size[g];
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  const int m = size[largest];
  const int others = k - m;
  std::vector<LegStation> stations(k);
  if (others == 0 || others > m) {
    for (int leg = 0; leg < k; ++leg) stations[leg] = OnCircle(2.0 * M_PI * leg / k, group[leg]);
    return stations;
  }
  int on_circle = 0;
  int in_gap = 0;
  for (int leg = 0; leg < k; ++leg) {
    if (group[leg] == largest) {
      stations[leg] = OnCircle(2.0 * M_PI * on_circle++ / m, group[leg]);
    } else if (others == 1 && m >= 3) {
      stations[leg] = OnAxis(group[leg]);
    } else {
      stations[leg] = OnCircle(2.0 * M_PI * (in_gap++ + 0.5) / m, group[leg]);
    }
  }
  return stations;
}

std::optional<Realisation> TryRealisePresentation(const Mechanism& mechanism, std::string* why) {
  return Layout(mechanism).Run(why);
}

}  // namespace pocsynth::engine
