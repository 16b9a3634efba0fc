// Equations of the declared relations inside the legs, evaluated with their
// first derivatives along one joint at a time (forward differentiation of
// the axis positions and directions).
#include "engine/numeric/relation_residuals.h"

#include <algorithm>
#include <cstdlib>
#include <initializer_list>
#include <utility>

#include <Eigen/QR>

namespace pocsynth::engine {

namespace {

// A vector and its derivative along one joint rate.
struct Dual3 {
  Eigen::Vector3d value;
  Eigen::Vector3d rate;
};
struct Dual {
  double value;
  double rate;
};

Dual3 Cross(const Dual3& a, const Dual3& b) {
  return {a.value.cross(b.value), a.rate.cross(b.value) + a.value.cross(b.rate)};
}
Dual Dot(const Dual3& a, const Dual3& b) {
  return {a.value.dot(b.value), a.rate.dot(b.value) + a.value.dot(b.rate)};
}
Dual3 Minus(const Dual3& a, const Dual3& b) { return {a.value - b.value, a.rate - b.rate}; }

}  // namespace

int RelationResiduals::RowsOf(Kind kind) {
  return kind == Kind::kParallel || kind == Kind::kCoaxial ? 3 : 1;
}

namespace {

// The joints j in 0..n-1 with in_class(j), in index order.
template <typename InClass>
std::vector<int> Members(int n, InClass&& in_class) {
  std::vector<int> out;
  for (int j = 0; j < n; ++j) {
    if (in_class(j)) out.push_back(j);
  }
  return out;
}

// First time a class is met (class ids are joint or node indices); flags,
// not sets: this runs on every mobile candidate of an enumeration.
bool FirstTime(std::vector<char>& done, int id) {
  if (done[id]) return false;
  done[id] = 1;
  return true;
}

}  // namespace

RelationResiduals::RelationResiduals(const Mechanism& mechanism) : mechanism_(mechanism) {
  const int n = mechanism.closure().size();
  leg_of_.resize(n);
  position_.resize(n);
  last_.assign(n, 0);
  for (int leg = 0; leg < mechanism.leg_count(); ++leg) {
    const int f = mechanism.joint_count(leg);
    for (int i = 0; i < f; ++i) {
      const int g = mechanism.Global(leg, i);
      leg_of_[g] = leg;
      position_[g] = i;
      last_[g] = i == f - 1;
    }
  }
  AddDirectionAndLineEquations();
  AddPerpendicularEquations();
  AddPointEquations();
  AddPlaneEquations();
}

// Axes on one body keep their relation: neighbours in a leg share a link,
// the first joints sit on the base, the last ones on the platform (once the
// loops close, which the closure equations ask).
bool RelationResiduals::Together(int a, int b) const {
  if (leg_of_[a] == leg_of_[b]) return std::abs(position_[a] - position_[b]) <= 1;
  return (position_[a] == 0 && position_[b] == 0) || (last_[a] && last_[b]);
}

bool RelationResiduals::OneBody(std::initializer_list<int> joints) const {
  const int first = *joints.begin();
  bool base = true;
  bool platform = true;
  bool one_link = true;
  int low = position_[first];
  int high = position_[first];
  for (int j : joints) {
    base = base && position_[j] == 0;
    platform = platform && last_[j];
    one_link = one_link && leg_of_[j] == leg_of_[first];
    low = std::min(low, position_[j]);
    high = std::max(high, position_[j]);
  }
  // Joints j and j + 1 of a leg both sit on link j.
  return base || platform || (one_link && high - low <= 1);
}

bool RelationResiduals::Revolute(int j) const {
  return mechanism_.closure().type(j) == JointType::kRevolute;
}

void RelationResiduals::Add(Kind kind, int a, int b, int c, int d) {
  equations_.push_back({kind, a, b, c, d});
  rows_ += RowsOf(kind);
}

// Parallel and coaxial: every member against the class's first one.
void RelationResiduals::AddDirectionAndLineEquations() {
  const Closure& closure = mechanism_.closure();
  const int n = closure.size();
  std::vector<char> done_direction(closure.DirectionNodeCount(), 0);
  std::vector<char> done_line(n, 0);
  for (int g = 0; g < n; ++g) {
    const int direction = closure.DirectionClass(g);
    if (FirstTime(done_direction, direction)) {
      const auto same = Members(n, [&](int j) { return closure.DirectionClass(j) == direction; });
      for (std::size_t m = 1; m < same.size(); ++m) {
        if (!Together(same[0], same[m])) Add(Kind::kParallel, same[0], same[m]);
      }
    }
    if (!Revolute(g)) continue;
    const int line = closure.LineClass(g);
    if (FirstTime(done_line, line)) {
      const auto same =
          Members(n, [&](int j) { return Revolute(j) && closure.LineClass(j) == line; });
      for (std::size_t m = 1; m < same.size(); ++m) {
        if (!Together(same[0], same[m])) Add(Kind::kCoaxial, same[0], same[m]);
      }
    }
  }
}

// Perpendicular classes: one equation per pair of classes with joints, none
// where two joints on one body carry it (the parallel equations pass it on).
// A plane normal without a joint is carried by the plane's.
void RelationResiduals::AddPerpendicularEquations() {
  const Closure& closure = mechanism_.closure();
  const int n = closure.size();
  for (const auto& classes : closure.PerpendicularPairs()) {
    // Named copies: a lambda may not capture a structured binding (clang 14).
    const int class_a = classes.first;
    const int class_b = classes.second;
    const auto in_a = Members(n, [&](int j) { return closure.DirectionClass(j) == class_a; });
    const auto in_b = Members(n, [&](int j) { return closure.DirectionClass(j) == class_b; });
    if (in_a.empty() || in_b.empty()) continue;
    bool carried = false;
    for (int a : in_a) {
      for (int b : in_b) carried = carried || Together(a, b);
    }
    if (!carried) Add(Kind::kPerpendicular, in_a[0], in_b[0]);
  }
}

// Common point: every pair of lines meets (not parallel ones: parallel lines
// through one point are coaxial, a line class).
void RelationResiduals::AddPointEquations() {
  const Closure& closure = mechanism_.closure();
  const int n = closure.size();
  std::vector<char> done_point(n, 0);
  for (int g = 0; g < n; ++g) {
    const int point = closure.PointClass(g);
    if (point < 0 || !FirstTime(done_point, point)) continue;
    const auto lines = Members(n, [&](int j) { return closure.PointClass(j) == point; });
    for (std::size_t x = 0; x < lines.size(); ++x) {
      for (std::size_t y = x + 1; y < lines.size(); ++y) {
        const int a = lines[x];
        const int b = lines[y];
        if (!Together(a, b) && !closure.Parallel(a, b)) Add(Kind::kMeet, a, b);
      }
    }
  }
}

// Coplanar: the plane of two non-parallel members (two on one body where
// there are such), through a line of the class; every other member's
// direction lies in it, and every other line passes through it.
void RelationResiduals::AddPlaneEquations() {
  const Closure& closure = mechanism_.closure();
  const int n = closure.size();
  std::vector<char> done_plane(n, 0);
  for (int g = 0; g < n; ++g) {
    const int plane = closure.PlaneClass(g);
    if (plane < 0 || !FirstTime(done_plane, plane)) continue;
    const auto in_plane = Members(n, [&](int j) { return closure.PlaneClass(j) == plane; });
    int a = -1;
    int b = -1;
    for (std::size_t x = 0; x < in_plane.size() && (b < 0 || !Together(a, b)); ++x) {
      for (std::size_t y = x + 1; y < in_plane.size(); ++y) {
        const int u = in_plane[x];
        const int v = in_plane[y];
        if (closure.Parallel(u, v)) continue;
        if (b < 0 || Together(u, v)) {
          a = u;
          b = v;
        }
        if (Together(a, b)) break;
      }
    }
    if (b < 0) continue;  // one direction only: nothing to keep
    int anchor = Revolute(a) ? a : (Revolute(b) ? b : -1);
    for (int j : in_plane) {
      if (anchor < 0 && Revolute(j)) anchor = j;
    }
    if (Revolute(a) && Revolute(b) && !Together(a, b)) Add(Kind::kMeet, a, b);
    for (int c : in_plane) {
      if (c == a || c == b) continue;
      // An equation holds by itself only where every axis in it is on one
      // body: the plane's normal comes from a and b, so two platform lines
      // c and anchor leave the plane of two base directions when the
      // platform turns.
      if (!closure.Parallel(c, a) && !closure.Parallel(c, b) && !OneBody({a, b, c})) {
        Add(Kind::kDirectionInPlane, a, b, c);
      }
      if (Revolute(c) && c != anchor && !OneBody({a, b, c, anchor})) {
        Add(Kind::kPointInPlane, a, b, c, anchor);
      }
    }
  }
}

Eigen::VectorXd RelationResiduals::Residual(const std::vector<Axis>& axes) const {
  Eigen::VectorXd out(rows_);
  int row = 0;
  for (const Equation& e : equations_) {
    const Axis& a = axes[e.a];
    const Axis& b = axes[e.b];
    switch (e.kind) {
      case Kind::kParallel:
        out.segment<3>(row) = a.direction.cross(b.direction);
        break;
      case Kind::kPerpendicular:
        out(row) = a.direction.dot(b.direction);
        break;
      case Kind::kCoaxial:
        out.segment<3>(row) = (b.point - a.point).cross(a.direction);
        break;
      case Kind::kMeet:
        out(row) = (b.point - a.point).dot(a.direction.cross(b.direction));
        break;
      case Kind::kDirectionInPlane:
        out(row) = axes[e.c].direction.dot(a.direction.cross(b.direction));
        break;
      case Kind::kPointInPlane:
        out(row) = (axes[e.c].point - axes[e.d].point).dot(a.direction.cross(b.direction));
        break;
    }
    row += RowsOf(e.kind);
  }
  return out;
}

Eigen::MatrixXd RelationResiduals::Jacobian(const std::vector<Axis>& axes,
                                            const LoopState& state) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(rows_, mechanism_.total_joints());
  int row = 0;
  for (const Equation& e : equations_) {
    const int joints[4] = {e.a, e.b, e.c, e.d};
    // A joint moves the axes after it in its own leg only.
    for (int leg = 0; leg < mechanism_.leg_count(); ++leg) {
      int last = -1;
      for (int j : joints) {
        if (j >= 0 && leg_of_[j] == leg) last = std::max(last, position_[j]);
      }
      for (int i = 0; i < last; ++i) {
        const Twist& twist = state.twists[leg].col(i);
        const Eigen::Vector3d w = twist.head<3>();
        const Eigen::Vector3d v = twist.tail<3>();
        auto moves = [&](int j) { return leg_of_[j] == leg && position_[j] > i; };
        auto direction = [&](int j) {
          const Axis& axis = axes[j];
          return Dual3{axis.direction,
                       moves(j) ? Eigen::Vector3d(w.cross(axis.direction)) : Eigen::Vector3d::Zero()};
        };
        auto point = [&](int j) {
          const Axis& axis = axes[j];
          return Dual3{axis.point,
                       moves(j) ? Eigen::Vector3d(w.cross(axis.point) + v) : Eigen::Vector3d::Zero()};
        };
        const int column = mechanism_.Global(leg, i);
        switch (e.kind) {
          case Kind::kParallel:
            out.block<3, 1>(row, column) = Cross(direction(e.a), direction(e.b)).rate;
            break;
          case Kind::kPerpendicular:
            out(row, column) = Dot(direction(e.a), direction(e.b)).rate;
            break;
          case Kind::kCoaxial:
            out.block<3, 1>(row, column) =
                Cross(Minus(point(e.b), point(e.a)), direction(e.a)).rate;
            break;
          case Kind::kMeet:
            out(row, column) =
                Dot(Minus(point(e.b), point(e.a)), Cross(direction(e.a), direction(e.b))).rate;
            break;
          case Kind::kDirectionInPlane:
            out(row, column) = Dot(direction(e.c), Cross(direction(e.a), direction(e.b))).rate;
            break;
          case Kind::kPointInPlane:
            out(row, column) =
                Dot(Minus(point(e.c), point(e.d)), Cross(direction(e.a), direction(e.b))).rate;
            break;
        }
      }
    }
    row += RowsOf(e.kind);
  }
  return out;
}

// The relation residuals are at unit scale like the loop errors, so one
// tolerance and one relative cut serve the stacked system.
bool ProjectKeeping(const LoopKinematics& kinematics, JointVector& q, LoopState& state,
                    const RelationResiduals& relations, int iterations) {
  if (relations.empty()) return kinematics.Project(q, state, iterations);
  const int closure_rows = 6 * (kinematics.legs() - 1);
  Eigen::VectorXd e(closure_rows + relations.rows());
  auto stack = [&] {
    const std::vector<Axis> axes = kinematics.MovedAxes(state);
    if (closure_rows > 0) e.head(closure_rows) = LoopKinematics::Residual(state);
    e.tail(relations.rows()) = relations.Residual(axes);
    return axes;
  };
  kinematics.Evaluate(q, state);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const std::vector<Axis> axes = stack();
    const double norm = e.norm();
    if (norm < kClosureTolerance) return true;
    if (!(norm < 1.0)) return false;  // diverging, or not a number
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition;
    decomposition.setThreshold(kNewtonCut);
    decomposition.compute(KeepingJacobian(kinematics, state, axes, relations));
    q -= decomposition.solve(e);
    kinematics.Evaluate(q, state);
  }
  stack();
  return e.norm() < kClosureTolerance;
}

Eigen::MatrixXd KeepingJacobian(const LoopKinematics& kinematics, const LoopState& state,
                                const std::vector<Axis>& axes,
                                const RelationResiduals& relations) {
  const int closure_rows = 6 * (kinematics.legs() - 1);
  Eigen::MatrixXd jacobian(closure_rows + relations.rows(), kinematics.total());
  if (closure_rows > 0) {
    jacobian.topRows(closure_rows) = ClosureJacobian(state.twists, kinematics.total());
  }
  jacobian.bottomRows(relations.rows()) = relations.Jacobian(axes, state);
  return jacobian;
}

}  // namespace pocsynth::engine
