// Directions first (RealiseDirections), then the positional relations, which
// are linear once the directions are fixed: a random start is projected onto
// their solution set by a minimum-norm least-squares correction.
#include "engine/realisation/geometric_realisation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "engine/check.h"
#include "engine/error.h"
#include "engine/realisation/direction_realisation.h"
#include "engine/random.h"

namespace pocsynth::engine {

namespace {

// Positional samples tried before a relation seen in every one of them is
// taken as forced (random lines come within kGenericDistance of each other
// with probability ~1e-4 per pair, so 16 failures in a row are no accident).
constexpr int kAttempts = 16;

// Second-smallest singular value of a plane's member matrix above which the
// members fix the plane's normal (distinct member directions are at least
// kGenericAngleTolerance apart in a realisation, so a fixed normal sits ~1e-3
// or higher; a plane of one line leaves it at round-off).
constexpr double kNormalDeterminacy = 1e-6;

// Below this |u x v| two unit directions are treated as parallel when a line
// distance is computed (the skew-line formula divides by it).
constexpr double kParallelForDistance = 1e-6;

double PointLineDistance(const Eigen::Vector3d& x, const Axis& line) {
  return (x - line.point).cross(line.direction).norm();
}

// Members of each class, keyed by the class id (a joint index).
std::vector<std::vector<int>> PlaneMembers(const Closure& closure) {
  std::vector<std::vector<int>> members(closure.size());
  for (int j = 0; j < closure.size(); ++j) {
    if (closure.PlaneClass(j) >= 0) members[closure.PlaneClass(j)].push_back(j);
  }
  return members;
}

std::vector<std::vector<int>> PointMembers(const Closure& closure) {
  std::vector<std::vector<int>> members(closure.size());
  for (int j = 0; j < closure.size(); ++j) {
    if (closure.PointClass(j) >= 0) members[closure.PointClass(j)].push_back(j);
  }
  return members;
}

std::string NameList(const Closure& closure, const std::vector<int>& joints) {
  std::string names;
  for (int j : joints) names += (names.empty() ? "" : ", ") + closure.name(j);
  return names;
}

struct PlaneFit {
  double residual = 0.0;  // smallest singular value of the member matrix
  bool normal_fixed = false;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// The R factor of a growing matrix of 3-vectors, row by row (Givens
// rotations): its singular values and right singular vectors are those of
// the whole matrix, without storing it.
class TriangularFactor {
 public:
  void AddRow(Eigen::Vector3d row) {
    for (int i = 0; i < 3; ++i) {
      if (row(i) == 0.0) continue;
      const double h = std::hypot(r_(i, i), row(i));
      const double c = r_(i, i) / h;
      const double s = row(i) / h;
      for (int j = i; j < 3; ++j) {
        const double x = r_(i, j);
        const double y = row(j);
        r_(i, j) = c * x + s * y;
        row(j) = -s * x + c * y;
      }
    }
  }
  const Eigen::Matrix3d& r() const { return r_; }

 private:
  Eigen::Matrix3d r_ = Eigen::Matrix3d::Zero();
};

// Members lie in one plane iff some n is normal to every member direction and
// to every difference of points on the revolute members.
PlaneFit FitPlane(const Closure& closure, const std::vector<Axis>& axes,
                  const std::vector<int>& members) {
  TriangularFactor factor;
  int reference = -1;
  for (int j : members) {
    factor.AddRow(axes[j].direction);
    if (closure.type(j) != JointType::kRevolute) continue;
    if (reference < 0) {
      reference = j;
      continue;
    }
    factor.AddRow(axes[j].point - axes[reference].point);
  }
  PlaneFit fit;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(factor.r(), Eigen::ComputeFullV);
  fit.residual = svd.singularValues()(2);
  fit.normal_fixed = svd.singularValues()(1) > kNormalDeterminacy;
  fit.normal = svd.matrixV().col(2);
  return fit;
}

}  // namespace

Eigen::Vector3d MeetingPoint(const Axis& a, const Axis& b) {
  const Eigen::Vector3d w = a.point - b.point;
  const double c = a.direction.dot(b.direction);
  const double d = a.direction.dot(w);
  const double e = b.direction.dot(w);
  const double denominator = 1.0 - c * c;
  const double s = (c * e - d) / denominator;
  const double t = (e - c * d) / denominator;
  return 0.5 * (a.point + s * a.direction + b.point + t * b.direction);
}


std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double LineDistance(const Axis& a, const Axis& b) {
  const Eigen::Vector3d normal = a.direction.cross(b.direction);
  const double sine = normal.norm();
  if (sine < kParallelForDistance) return PointLineDistance(b.point, a);
  return std::abs((b.point - a.point).dot(normal)) / sine;
}

namespace {

// FindViolatedRelation's checks in its order, each giving the first relation
// it finds broken (empty: none): unit directions, direction classes,
// coplanar classes (their normals join the direction classes), the
// perpendicular and not-parallel pairs of those classes, coaxial lines,
// common points.
class RelationCheck {
 public:
  RelationCheck(const Closure& closure, const std::vector<Axis>& axes, double tolerance)
      : closure_(closure),
        axes_(axes),
        tolerance_(tolerance),
        n_(closure.size()),
        nodes_(closure.DirectionNodeCount()),
        class_vector_(nodes_, Eigen::Vector3d::Zero()),
        class_known_(nodes_, 0),
        class_source_(nodes_, 0),
        planes_(PlaneMembers(closure)) {}

  std::string Units() const {
    for (int j = 0; j < n_; ++j) {
      if (std::abs(axes_[j].direction.norm() - 1.0) > tolerance_) {
        return fmt::format("{}: direction is not a unit vector", closure_.name(j));
      }
    }
    return {};
  }

  // Every member parallel to the first joint of its class, which gives the
  // class its vector.
  std::string Directions() {
    std::vector<int> first_joint(nodes_, -1);
    for (int j = 0; j < n_; ++j) {
      int& first = first_joint[closure_.DirectionClass(j)];
      if (first < 0) {
        first = j;
      } else if (axes_[j].direction.cross(axes_[first].direction).norm() > tolerance_) {
        return fmt::format("{} and {} are not parallel", closure_.name(first), closure_.name(j));
      }
    }
    for (int c = 0; c < nodes_; ++c) {
      if (first_joint[c] < 0) continue;
      class_vector_[c] = axes_[first_joint[c]].direction;
      class_known_[c] = 1;
      class_source_[c] = first_joint[c];
    }
    return {};
  }

  std::string Planes() {
    for (int p = 0; p < n_; ++p) {
      if (planes_[p].empty()) continue;
      const PlaneFit fit = FitPlane(closure_, axes_, planes_[p]);
      if (fit.residual > tolerance_) {
        return fmt::format("{} do not lie in one plane", NameList(closure_, planes_[p]));
      }
      if (!fit.normal_fixed) continue;
      const int c = closure_.DirectionOfNode(closure_.PlaneNormalNode(p));
      if (class_known_[c]) {
        if (fit.normal.cross(class_vector_[c]).norm() > tolerance_) {
          return fmt::format("the normal of the plane of {} is not parallel to {}",
                             NameList(closure_, planes_[p]), ClassName(c));
        }
      } else {
        class_vector_[c] = fit.normal;
        class_known_[c] = 1;
        class_source_[c] = -1 - p;
      }
    }
    return {};
  }

  std::string Pairs() const {
    for (const auto& [a, b] : closure_.PerpendicularPairs()) {
      if (!class_known_[a] || !class_known_[b]) continue;
      if (std::abs(class_vector_[a].dot(class_vector_[b])) > tolerance_) {
        return fmt::format("{} and {} are not perpendicular", ClassName(a), ClassName(b));
      }
    }
    for (const auto& [a, b] : closure_.NotParallelPairs()) {
      if (!class_known_[a] || !class_known_[b]) continue;
      if (class_vector_[a].cross(class_vector_[b]).norm() <= tolerance_) {
        return fmt::format("{} and {} are parallel, the arrangement requires them not to be",
                           ClassName(a), ClassName(b));
      }
    }
    return {};
  }

  std::string Lines() const {
    std::vector<int> first_on_line(n_, -1);
    for (int j = 0; j < n_; ++j) {
      if (closure_.type(j) != JointType::kRevolute) continue;
      int& first = first_on_line[closure_.LineClass(j)];
      if (first < 0) {
        first = j;
      } else if (PointLineDistance(axes_[j].point, axes_[first]) > tolerance_) {
        return fmt::format("{} and {} are not coaxial", closure_.name(first), closure_.name(j));
      }
    }
    return {};
  }

  std::string Points() const {
    const auto points = PointMembers(closure_);
    for (int c = 0; c < n_; ++c) {
      if (points[c].size() < 2) continue;
      // Least-squares point nearest to every member line.
      Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      for (int j : points[c]) {
        const Eigen::Matrix3d projector =
            Eigen::Matrix3d::Identity() - axes_[j].direction * axes_[j].direction.transpose();
        normal_matrix += projector;
        rhs += projector * axes_[j].point;
      }
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(normal_matrix,
                                            Eigen::ComputeFullU | Eigen::ComputeFullV);
      svd.setThreshold(1e-9);
      const Eigen::Vector3d x = svd.solve(rhs);
      for (int j : points[c]) {
        if (PointLineDistance(x, axes_[j]) > tolerance_) {
          return fmt::format("{} do not pass through one point", NameList(closure_, points[c]));
        }
      }
    }
    return {};
  }

 private:
  // What a class's vector was taken from, named only for a message: a joint
  // (>= 0) or the normal of plane class p (-1 - p).
  std::string ClassName(int c) const {
    const int source = class_source_[c];
    if (source >= 0) return closure_.name(source);
    return fmt::format("the normal of the plane of {}", NameList(closure_, planes_[-1 - source]));
  }

  const Closure& closure_;
  const std::vector<Axis>& axes_;
  const double tolerance_;
  const int n_;
  const int nodes_;
  // The direction each class of nodes stands for, once known.
  std::vector<Eigen::Vector3d> class_vector_;
  std::vector<char> class_known_;
  std::vector<int> class_source_;
  const std::vector<std::vector<int>> planes_;
};

}  // namespace

std::string FindViolatedRelation(const Closure& closure, const std::vector<Axis>& axes,
                                 double tolerance) {
  POCSYNTH_CHECK(static_cast<int>(axes.size()) == closure.size());
  // In order, each only after the ones before it passed (the planes and the
  // pairs read the class vectors that the earlier checks found).
  RelationCheck check(closure, axes, tolerance);
  std::string broken = check.Units();
  if (broken.empty()) broken = check.Directions();
  if (broken.empty()) broken = check.Planes();
  if (broken.empty()) broken = check.Pairs();
  if (broken.empty()) broken = check.Lines();
  if (broken.empty()) broken = check.Points();
  return broken;
}

std::optional<UnimpliedRelation> FindUnimplied(const Closure& closure,
                                               const Realisation& realisation) {
  const int n = closure.size();
  const auto& axes = realisation.axes;
  auto name = [&closure](int j) { return closure.name(j); };
  struct Meeting {
    int a;
    int b;
    Eigen::Vector3d point;
  };
  std::vector<Meeting> meetings;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const bool parallel = closure.Parallel(a, b);
      const Eigen::Vector3d& u = axes[a].direction;
      const Eigen::Vector3d& v = axes[b].direction;
      if (!parallel && u.cross(v).norm() < kGenericAngleTolerance) {
        return UnimpliedRelation{a, b, -1, Relation::kParallel,
                                 fmt::format("{} and {} are parallel", name(a), name(b))};
      }
      if (!parallel && !closure.Perpendicular(a, b) && std::abs(u.dot(v)) < kGenericAngleTolerance) {
        return UnimpliedRelation{a, b, -1, Relation::kPerpendicular,
                                 fmt::format("{} and {} are perpendicular", name(a), name(b))};
      }
      if (closure.type(a) != JointType::kRevolute || closure.type(b) != JointType::kRevolute) {
        continue;
      }
      if (parallel) {
        if (!closure.Coaxial(a, b) && LineDistance(axes[a], axes[b]) < kGenericDistance) {
          return UnimpliedRelation{a, b, -1, Relation::kCoaxial,
                                   fmt::format("{} and {} are coaxial", name(a), name(b))};
        }
        continue;
      }
      const bool common_point = closure.CommonPoint(a, b);
      if (!common_point && !closure.Coplanar(a, b)) {
        if (LineDistance(axes[a], axes[b]) < kGenericDistance) {
          return UnimpliedRelation{a, b, -1, Relation::kCommonPoint,
                                   fmt::format("{} and {} intersect", name(a), name(b))};
        }
        continue;
      }
      meetings.push_back({a, b, MeetingPoint(axes[a], axes[b])});
    }
  }
  // A third axis through the meeting point of two is a common point that the
  // closure states only if all three are in one common-point class (or the
  // third is coaxial with one of the two, and so is that line).
  for (const Meeting& meeting : meetings) {
    for (int c = 0; c < n; ++c) {
      if (c == meeting.a || c == meeting.b || closure.type(c) != JointType::kRevolute) continue;
      if (closure.CommonPoint(meeting.a, meeting.b) && closure.CommonPoint(meeting.a, c)) continue;
      if (closure.Coaxial(meeting.a, c) || closure.Coaxial(meeting.b, c)) continue;
      if (PointLineDistance(meeting.point, axes[c]) < kGenericDistance) {
        return UnimpliedRelation{
            meeting.a, meeting.b, c, Relation::kCommonPoint,
            fmt::format("{} passes through the point where {} and {} meet", name(c),
                        name(meeting.a), name(meeting.b))};
      }
    }
  }
  return std::nullopt;
}

std::string FindUnimpliedRelation(const Closure& closure, const Realisation& realisation) {
  const std::optional<UnimpliedRelation> found = FindUnimplied(closure, realisation);
  return found ? found->text : std::string();
}

Realisation Transformed(const Realisation& realisation, const Eigen::Isometry3d& motion) {
  Realisation moved = realisation;
  const Eigen::Matrix3d rotation = motion.linear();
  for (Axis& axis : moved.axes) {
    axis.direction = rotation * axis.direction;
    axis.point = motion * axis.point;
  }
  for (Eigen::Vector3d& v : moved.node_direction) v = rotation * v;
  return moved;
}

Eigen::Isometry3d RandomRigidMotion(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Quaterniond q;
  do {
    q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng));
  } while (q.norm() < 1e-6);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = q.normalized().toRotationMatrix();
  motion.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
  return motion;
}

namespace {

// Points from the directions: unknowns are one point per common-point class,
// one point per line class outside any common-point class, and one offset per
// coplanar class with a revolute member; each revolute member of a coplanar
// class gives the linear equation normal . point - offset = 0.
std::vector<Axis> RealisePoints(const Closure& closure, const DirectionRealisation& directions,
                                Random& rng) {
  const int n = closure.size();
  std::vector<int> point_variable(n, -1);  // by PointClass / LineClass id
  std::vector<int> line_variable(n, -1);
  std::vector<int> position(n, -1);  // variable of each revolute joint's point
  int points = 0;
  for (int j = 0; j < n; ++j) {
    if (closure.type(j) != JointType::kRevolute) continue;
    const int point_class = closure.PointClass(j);
    if (point_class >= 0) {
      if (point_variable[point_class] < 0) point_variable[point_class] = points++;
      position[j] = point_variable[point_class];
    } else {
      const int line = closure.LineClass(j);
      if (line_variable[line] < 0) line_variable[line] = points++;
      position[j] = line_variable[line];
    }
  }
  std::vector<int> offset_variable(n, -1);
  int offsets = 0;
  std::set<std::pair<int, int>> equations;  // (point variable, plane class)
  for (int j = 0; j < n; ++j) {
    const int plane = closure.PlaneClass(j);
    if (plane < 0 || closure.type(j) != JointType::kRevolute) continue;
    if (offset_variable[plane] < 0) offset_variable[plane] = offsets++;
    equations.insert({position[j], plane});
  }
  const int unknowns = 3 * points + offsets;
  Eigen::VectorXd x(unknowns);
  for (int i = 0; i < unknowns; ++i) x(i) = rng.Uniform(-0.5, 0.5);
  if (!equations.empty()) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<int>(equations.size()), unknowns);
    int row = 0;
    for (const auto& [variable, plane] : equations) {
      const Eigen::Vector3d& normal = directions.node[closure.PlaneNormalNode(plane)];
      a.block<1, 3>(row, 3 * variable) = normal.transpose();
      a(row, 3 * points + offset_variable[plane]) = -1.0;
      ++row;
    }
    // Minimum-norm correction: the nearest point of the solution set.
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(a);
    const Eigen::VectorXd residual = a * x;
    x -= decomposition.solve(residual);
  }
  std::vector<Axis> axes(n);
  for (int j = 0; j < n; ++j) {
    axes[j].direction = directions.Of(j);
    if (position[j] >= 0) axes[j].point = x.segment<3>(3 * position[j]);
  }
  return axes;
}

}  // namespace

std::optional<Realisation> TryRealiseGeometry(const Mechanism& mechanism, std::uint64_t seed,
                                              std::string* why) {
  const Closure& closure = mechanism.closure();
  std::string violation;
  Realisation last_valid;
  bool any_valid = false;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::uint64_t sample_seed = DeriveSeed(seed, attempt);
    std::optional<DirectionRealisation> realised = TryRealiseDirections(closure, sample_seed, why);
    if (!realised) return std::nullopt;
    DirectionRealisation& directions = *realised;
    Random rng(DeriveSeed(sample_seed, 0x9017));
    Realisation realisation;
    realisation.seed = seed;
    realisation.axes = RealisePoints(closure, directions, rng);
    realisation.node_direction = std::move(directions.node);
    violation = FindViolatedRelation(closure, realisation.axes, kRealisationTolerance);
    if (!violation.empty()) continue;
    const std::string unimplied = FindUnimpliedRelation(closure, realisation);
    if (unimplied.empty()) return realisation;  // generic
    any_valid = true;
    last_valid = std::move(realisation);
    last_valid.generic = false;
    last_valid.non_generic = unimplied;
    // RealiseDirections already drew many direction samples: a direction
    // relation seen here is forced, and more positional samples cannot help.
    if (!directions.generic) break;
  }
  if (any_valid) return last_valid;
  if (why != nullptr) {
    *why = fmt::format("mechanism: no geometry satisfies the relations ({})", violation);
  }
  return std::nullopt;
}

Realisation RealiseGeometry(const Mechanism& mechanism, std::uint64_t seed) {
  std::string why;
  std::optional<Realisation> realisation = TryRealiseGeometry(mechanism, seed, &why);
  if (!realisation) throw InvalidMechanism(why);
  return std::move(*realisation);
}

}  // namespace pocsynth::engine
