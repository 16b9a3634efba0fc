// An independent check of the declared topology's motion (issue 23): its own
// forward kinematics (products of exponentials from rotation matrices, not
// the engine's twists), its own relation equations (pairwise, from the
// closure's predicates, not engine/numeric/relation_residuals), Jacobians by
// central differences, and a two-radius local dimension test on the closure
// and the relations together. Only the realisation (a generic geometry of
// the relations) and the closure's statement of which relations hold (with
// the relations the legs and arrangements force, AddForcedRelations) come
// from the engine. Run on a deterministic sample of the 4-joint catalogue's listed
// rows and of its rows whose closure alone moves otherwise; the engine's
// stored DOF, t and r must be the check's.
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "catalog/database.h"
#include "catalog/statement.h"
#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_notation.h"
#include "engine/realisation/forced_relations.h"
#include "engine/realisation/geometric_realisation.h"
#include "tests/support/run_command.h"

namespace pocsynth::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using testing::RunPocsynth;
using testing::ShellQuote;

struct Pose {
  Matrix3d rotation = Matrix3d::Identity();
  Vector3d translation = Vector3d::Zero();
  Pose Then(const Pose& next) const {
    return {rotation * next.rotation, rotation * next.translation + translation};
  }
};

// The displacement of one joint by q about (R) or along (P) its home axis.
Pose JointPose(const Axis& axis, JointType type, double q) {
  Pose out;
  if (type == JointType::kRevolute) {
    out.rotation = Eigen::AngleAxisd(q, axis.direction).toRotationMatrix();
    out.translation = (Matrix3d::Identity() - out.rotation) * axis.point;
  } else {
    out.translation = q * axis.direction;
  }
  return out;
}

class DeclaredSystem {
 public:
  DeclaredSystem(const Mechanism& mechanism, const Realisation& geometry)
      : m_(mechanism), axes_(geometry.axes), n_(mechanism.total_joints()) {
    const Closure& c = m_.closure();
    for (int a = 0; a < n_; ++a) {
      for (int b = a + 1; b < n_; ++b) {
        if (OneBody(a, b)) continue;
        const bool revolutes =
            c.type(a) == JointType::kRevolute && c.type(b) == JointType::kRevolute;
        if (c.Parallel(a, b)) pairs_.push_back({a, b, Kind::kParallel});
        if (c.Perpendicular(a, b)) pairs_.push_back({a, b, Kind::kPerpendicular});
        if (revolutes && c.Coaxial(a, b)) pairs_.push_back({a, b, Kind::kCoaxial});
        if (revolutes && !c.Parallel(a, b) && (c.CommonPoint(a, b) || c.Coplanar(a, b))) {
          pairs_.push_back({a, b, Kind::kMeet});
        }
      }
    }
    // A plane class: every other member's direction (and, for a revolute, a
    // point) in the plane of a revolute member a and a member b not parallel
    // to it.
    std::vector<int> done;
    for (int a = 0; a < n_; ++a) {
      const int plane = c.PlaneClass(a);
      if (plane < 0 || c.type(a) != JointType::kRevolute ||
          std::find(done.begin(), done.end(), plane) != done.end()) {
        continue;
      }
      int b = -1;
      for (int x = 0; x < n_ && b < 0; ++x) {
        if (x != a && c.PlaneClass(x) == plane && !c.Parallel(a, x)) b = x;
      }
      if (b < 0) continue;
      done.push_back(plane);
      for (int x = 0; x < n_; ++x) {
        if (x != a && x != b && c.PlaneClass(x) == plane) planes_.push_back({a, b, x});
      }
    }
  }

  int joints() const { return n_; }

  // Leg l's joints moved to q, and the platform pose of each leg.
  void Move(const VectorXd& q, std::vector<Axis>& moved, std::vector<Pose>& platform) const {
    moved.assign(n_, Axis{});
    platform.clear();
    for (int l = 0; l < m_.leg_count(); ++l) {
      Pose so_far;
      for (int j = 0; j < m_.joint_count(l); ++j) {
        const int g = m_.Global(l, j);
        moved[g].direction = so_far.rotation * axes_[g].direction;
        moved[g].point = so_far.rotation * axes_[g].point + so_far.translation;
        so_far = so_far.Then(JointPose(axes_[g], m_.closure().type(g), q(g)));
      }
      platform.push_back(so_far);
    }
  }

  VectorXd Residual(const VectorXd& q) const {
    std::vector<Axis> moved;
    std::vector<Pose> platform;
    Move(q, moved, platform);
    std::vector<double> out;
    for (std::size_t l = 1; l < platform.size(); ++l) {
      const Matrix3d relative = platform[0].rotation.transpose() * platform[l].rotation;
      const Eigen::AngleAxisd turn(relative);
      const Vector3d w = turn.angle() * turn.axis();
      const Vector3d d = platform[l].translation - platform[0].translation;
      for (int i = 0; i < 3; ++i) out.push_back(w(i));
      for (int i = 0; i < 3; ++i) out.push_back(d(i));
    }
    for (const Pair& p : pairs_) {
      const Axis& a = moved[p.a];
      const Axis& b = moved[p.b];
      switch (p.kind) {
        case Kind::kParallel: {
          const Vector3d x = a.direction.cross(b.direction);
          for (int i = 0; i < 3; ++i) out.push_back(x(i));
          break;
        }
        case Kind::kPerpendicular: out.push_back(a.direction.dot(b.direction)); break;
        case Kind::kCoaxial: {
          const Vector3d x = (b.point - a.point).cross(a.direction);
          for (int i = 0; i < 3; ++i) out.push_back(x(i));
          break;
        }
        case Kind::kMeet:
          out.push_back((b.point - a.point).dot(a.direction.cross(b.direction)));
          break;
      }
    }
    for (const Plane& p : planes_) {
      const Vector3d normal = moved[p.a].direction.cross(moved[p.b].direction);
      out.push_back(moved[p.x].direction.dot(normal));
      if (m_.closure().type(p.x) == JointType::kRevolute) {
        out.push_back((moved[p.x].point - moved[p.a].point).dot(normal));
      }
    }
    return Eigen::Map<VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
  }

  MatrixXd Jacobian(const VectorXd& q) const {
    constexpr double h = 1e-6;
    const VectorXd f0 = Residual(q);
    MatrixXd j(f0.size(), n_);
    for (int i = 0; i < n_; ++i) {
      VectorXd plus = q, minus = q;
      plus(i) += h;
      minus(i) -= h;
      j.col(i) = (Residual(plus) - Residual(minus)) / (2 * h);
    }
    return j;
  }

  // The platform's twist (angular; linear at the origin) per unit rate of
  // each joint of leg 1, at q, by differences.
  MatrixXd PlatformTwists(const VectorXd& q) const {
    constexpr double h = 1e-6;
    MatrixXd out = MatrixXd::Zero(6, n_);
    std::vector<Axis> moved;
    std::vector<Pose> at, plus_pose, minus_pose;
    Move(q, moved, at);
    for (int i = 0; i < m_.joint_count(0); ++i) {
      VectorXd plus = q, minus = q;
      plus(i) += h;
      minus(i) -= h;
      Move(plus, moved, plus_pose);
      Move(minus, moved, minus_pose);
      const Matrix3d dr = (plus_pose[0].rotation - minus_pose[0].rotation) / (2 * h);
      const Matrix3d skew = dr * at[0].rotation.transpose();
      const Vector3d w(skew(2, 1), skew(0, 2), skew(1, 0));
      const Vector3d dt = (plus_pose[0].translation - minus_pose[0].translation) / (2 * h);
      out.block<3, 1>(0, i) = w;
      out.block<3, 1>(3, i) = dt - w.cross(at[0].translation);  // at the origin
    }
    return out;
  }

 private:
  enum class Kind { kParallel, kPerpendicular, kCoaxial, kMeet };
  struct Pair {
    int a;
    int b;
    Kind kind;
  };
  struct Plane {
    int a;
    int b;
    int x;
  };
  // Two joints on one body keep their relation: neighbours in a leg, the
  // first joints (base), the last joints (platform).
  bool OneBody(int a, int b) const {
    const JointRef ra = m_.RefOf(a);
    const JointRef rb = m_.RefOf(b);
    if (ra.leg == rb.leg && std::abs(ra.joint - rb.joint) == 1) return true;
    if (ra.joint == 0 && rb.joint == 0) return true;
    const bool last_a = ra.joint == m_.joint_count(ra.leg) - 1;
    const bool last_b = rb.joint == m_.joint_count(rb.leg) - 1;
    return last_a && last_b;
  }

  const Mechanism& m_;
  std::vector<Axis> axes_;
  int n_;
  std::vector<Pair> pairs_;
  std::vector<Plane> planes_;
};

int Rank(const MatrixXd& m, double tolerance) {
  if (m.size() == 0) return 0;
  const VectorXd s = Eigen::JacobiSVD<MatrixXd>(m).singularValues();
  return static_cast<int>((s.array() > tolerance * std::max(1.0, s(0))).count());
}

MatrixXd Kernel(const MatrixXd& j, double tolerance) {
  if (j.rows() == 0) return MatrixXd::Identity(j.cols(), j.cols());  // no equation
  const Eigen::JacobiSVD<MatrixXd> svd(j, Eigen::ComputeFullV);
  const int rank = Rank(j, tolerance);
  return svd.matrixV().rightCols(j.cols() - rank);
}

// Gauss-Newton with minimum-norm steps onto the residual's zeros.
// Each step is at most `max_step` long, so that a step at a nearly singular
// Jacobian does not jump to another branch far from the sample; convergence
// towards a shaky point is linear, hence the many iterations.
bool Project(const DeclaredSystem& system, VectorXd& q, double max_step) {
  for (int i = 0; i < 200; ++i) {
    const VectorXd f = system.Residual(q);
    if (f.norm() < 1e-11) return true;  // also where there is no equation
    const MatrixXd j = system.Jacobian(q);
    VectorXd step = j.completeOrthogonalDecomposition().solve(f);
    if (step.norm() > max_step) step *= max_step / step.norm();
    q -= step;
  }
  return system.Residual(q).norm() < 1e-9;
}

struct Motion {
  int dof = 0;
  int t = 0;
  int r = 0;
  bool decided = true;
  std::string why;  ///< what left it undecided
};

// `scale` shrinks both radii (a sample too far out for the projection to
// come back to the motion).
Motion CheckMotion(const Mechanism& mechanism, const Realisation& geometry, std::uint64_t seed,
                   double scale = 1.0) {
  const DeclaredSystem system(mechanism, geometry);
  const int n = system.joints();
  const VectorXd zero = VectorXd::Zero(n);
  const MatrixXd kernel = Kernel(system.Jacobian(zero), 1e-7);
  Motion out;
  if (kernel.cols() == 0) return out;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const int samples = static_cast<int>(kernel.cols()) + 6;
  std::vector<VectorXd> directions;
  for (int i = 0; i < samples; ++i) {
    VectorXd g(kernel.cols());
    for (Eigen::Index k = 0; k < g.size(); ++k) g(k) = normal(rng);
    directions.push_back((kernel * g).normalized());
  }
  const double radii[2] = {0.02 * scale, 0.005 * scale};
  MatrixXd displaced[2];
  VectorXd farthest;
  for (int r = 0; r < 2; ++r) {
    displaced[r] = MatrixXd(n, samples);
    for (int i = 0; i < samples; ++i) {
      VectorXd q = radii[r] * directions[i];
      if (!Project(system, q, 0.5 * radii[r])) {
        out.decided = false;
        out.why = "a sample does not project";
        return out;
      }
      displaced[r].col(i) = q / radii[r];
      if (r == 0 && (farthest.size() == 0 || q.norm() > farthest.norm())) farthest = q;
    }
  }
  const VectorXd large = Eigen::JacobiSVD<MatrixXd>(displaced[0]).singularValues();
  const VectorXd small = Eigen::JacobiSVD<MatrixXd>(displaced[1]).singularValues();
  int tangent = 0;
  for (Eigen::Index i = 0; i < small.size(); ++i) {
    if (small(i) < 0.05) continue;
    ++tangent;
    if (large(i) > 2 * small(i) || small(i) > 2 * large(i)) {
      out.decided = false;
      out.why = fmt::format("singular value {} at radius {}, {} at {}", small(i), radii[1],
                            large(i), radii[0]);
    }
  }
  if (farthest.norm() < 1e-2 * radii[0]) tangent = 0;  // every sample came back
  // At the farthest sample, a generic point of the largest motion reached.
  const MatrixXd there = Kernel(system.Jacobian(farthest), 1e-7);
  out.dof = std::min<int>(tangent, static_cast<int>(there.cols()));
  if (out.dof == 0) return out;
  const MatrixXd twists = system.PlatformTwists(farthest) * there;
  out.r = Rank(twists.topRows(3), 1e-6);
  out.t = Rank(twists, 1e-6) - out.r;
  return out;
}

// Expected values by hand (tests/engine/screw_check_test.cc derives them):
// the check itself, before it judges the engine.
TEST(DeclaredMotionCheck, GivesTheHandValues) {
  struct Expected {
    int dof;
    int t;
    int r;
  };
  struct Case {
    const char* notation;
    Expected expected;
  };
  for (const Case& c : {Case{"R-R-R; 1||3", {2, 1, 1}}, Case{"R_|_R_|_P", {3, 1, 2}},
                        Case{"3-R||R||R, base parallel, platform parallel", {3, 2, 1}},
                        Case{"3-R_|_P-S, base coplanar", {3, 1, 2}}}) {
    const Mechanism m(ParseMechanismNotation(c.notation));
    const Motion got = CheckMotion(m, RealiseGeometry(m, 11), 5);
    EXPECT_TRUE(got.decided) << c.notation;
    EXPECT_EQ(got.dof, c.expected.dof) << c.notation;
    EXPECT_EQ(got.t, c.expected.t) << c.notation;
    EXPECT_EQ(got.r, c.expected.r) << c.notation;
  }
}

// The stored figures of sampled 4-joint rows: 100 listed, and 100 whose
// closure alone moves otherwise (a motion that breaks a declared relation).
TEST(DeclaredMotionCheck, AgreesWithTheCatalogueRowsOfTheDeclaredTopology) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pocsynth_declared_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // POCSYNTH_DECLARED_CHECK_DB names another catalogue to sample (the
  // 5-joint one, opt-in: it is not built here).
  const char* given = std::getenv("POCSYNTH_DECLARED_CHECK_DB");
  const std::string db = given != nullptr ? std::string(given) : (dir / "c4.db").string();
  if (given == nullptr) {
    ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) + " --legs 3 --max-joints 4").status,
              0);
  }
  // Deterministic samples (a multiplicative hash of the id orders them).
  struct Row {
    std::string notation;
    int dof;
    int t;
    int r;
  };
  const auto sample = [&db](const std::string& where) {
    catalog::Database database(db, catalog::Database::Mode::kReadOnly);
    catalog::Statement select(
        database, "SELECT notation, dof, t, r FROM mechanisms_readable WHERE " + where +
                      " ORDER BY (id * 2654435761) % 4294967291 LIMIT 100");
    std::vector<Row> rows;
    while (select.Step()) {
      rows.push_back({select.ColumnText(0), select.ColumnInt(1), select.ColumnInt(2),
                      select.ColumnInt(3)});
    }
    return rows;
  };
  const std::vector<Row> listed = sample("listed");
  const std::vector<Row> moved_otherwise =
      sample("dof_without_relations IS NOT NULL AND finite_decided");
  ASSERT_EQ(listed.size(), 100u);
  ASSERT_EQ(moved_otherwise.size(), 100u);
  int undecided = 0;
  int checked = 0;
  for (const auto* rows : {&listed, &moved_otherwise}) {
    for (const Row& row : *rows) {
      const std::string& notation = row.notation;
      // The mechanism as the engine analyses it: with the relations its legs
      // and arrangements force (the mechanism-level closure), which are
      // part of the declared topology's statement, not of the check.
      // A sample that does not project, or a singular value between the
      // scales, is the check's own doubt: other sampled directions decide,
      // then other realisations (a generic property holds on almost all).
      Motion got;
      for (std::uint64_t realisation : {7, 13, 19}) {
        Mechanism m(ParseMechanismNotation(notation));
        Realisation geometry = RealiseGeometry(m, realisation);
        AddForcedRelations(m, geometry, realisation);
        for (double scale : {1.0, 0.2, 0.04}) {
          for (std::uint64_t seed : {3, 5, 9, 17}) {
            got = CheckMotion(m, geometry, seed, scale);
            if (got.decided) break;
          }
          if (got.decided) break;
        }
        if (got.decided) break;
      }
      if (!got.decided) {
        ++undecided;
        std::printf("  the check could not decide: %s (%s)\n", notation.c_str(), got.why.c_str());
        continue;
      }
      ++checked;
      EXPECT_EQ(got.dof, row.dof) << notation;
      EXPECT_EQ(got.t, row.t) << notation;
      EXPECT_EQ(got.r, row.r) << notation;
    }
  }
  std::printf("declared motion check: %d rows decided by the check, %d not\n", checked,
              undecided);
  // The check decides every sampled row itself (200 of 200 on the 4- and
  // the 5-joint catalogue, 2026-12-22, with the smaller radii and the other
  // realisations above; 194 and 170 before them).
  EXPECT_EQ(undecided, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pocsynth::engine
