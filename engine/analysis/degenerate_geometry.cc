// Degenerate geometry: class lookups in the closure, and the kernel of the
// closure Jacobian at one generic realisation for the idle joints.
#include "engine/analysis/degenerate_geometry.h"

#include <functional>
#include <map>
#include <optional>
#include <set>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/error.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/relation_residuals.h"
#include "engine/numeric/screw_check.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

namespace {

/// Realisations tried before the idle-joint check gives up on an unclear
/// rank (each from a seed derived from the previous one).
constexpr int kIdleAttempts = 4;

std::string RefsText(const std::vector<JointRef>& joints) {
  std::vector<std::string> refs;
  for (const JointRef& ref : joints) refs.push_back(ref.ToString());
  return fmt::format("{}", fmt::join(refs, ", "));
}

// Whether an arrangement states `relation` (or a stronger one that implies
// it: coaxial implies a common point) between the end joints of legs a and
// b: a designed coincidence, topology rather than degeneracy (Exechon's two
// base U axes, coaxial by its base matrix).
bool States(const Arrangement& arrangement, int a, int b, Relation relation) {
  const auto implies = [relation](Relation stated) {
    return stated == relation ||
           (relation == Relation::kCommonPoint && stated == Relation::kCoaxial);
  };
  switch (arrangement.preset) {
    case ArrangementPreset::kConcurrent: return implies(Relation::kCommonPoint);
    case ArrangementPreset::kMatrix:
      return implies(static_cast<Relation>(arrangement.matrix[a][b]));
    default: return false;
  }
}

// Legs whose coincidence in one class the arrangements state, joined: two
// legs are joined where `stated(a, b)`. True when the legs in `legs` are not
// all joined (some coincidence among them is stated by nothing).
bool UnstatedAmong(const std::set<int>& legs, const std::function<bool(int, int)>& stated) {
  std::map<int, int> parent;
  for (int l : legs) parent[l] = l;
  const std::function<int(int)> find = [&](int l) {
    return parent[l] == l ? l : parent[l] = find(parent[l]);
  };
  for (int a : legs) {
    for (int b : legs) {
      if (a < b && stated(a, b)) parent[find(a)] = find(b);
    }
  }
  std::set<int> roots;
  for (int l : legs) roots.insert(find(l));
  return roots.size() > 1;
}

void FindCoaxialJoints(const Mechanism& mechanism, std::vector<Degeneracy>& found) {
  const Closure& closure = mechanism.closure();
  std::map<int, std::vector<int>> by_line;  // line class -> revolute joints, in order
  for (int g = 0; g < closure.size(); ++g) {
    if (closure.type(g) == JointType::kRevolute) by_line[closure.LineClass(g)].push_back(g);
  }
  for (const auto& [line, joints] : by_line) {
    std::set<int> legs;
    // Per leg, whether its first / last joint is on the line.
    std::map<int, bool> first;
    std::map<int, bool> last;
    for (int g : joints) {
      const JointRef ref = mechanism.RefOf(g);
      legs.insert(ref.leg);
      first[ref.leg] = first[ref.leg] || ref.joint == 0;
      last[ref.leg] = last[ref.leg] || ref.joint == mechanism.joint_count(ref.leg) - 1;
    }
    if (legs.size() < 2) continue;
    const auto stated = [&](int a, int b) {
      return (first[a] && first[b] && States(mechanism.base(), a, b, Relation::kCoaxial)) ||
             (last[a] && last[b] && States(mechanism.platform(), a, b, Relation::kCoaxial));
    };
    if (!UnstatedAmong(legs, stated)) continue;
    Degeneracy degeneracy{DegeneracyKind::kCoaxialJoints, {}, {}};
    for (int g : joints) degeneracy.joints.push_back(mechanism.RefOf(g));
    degeneracy.text = fmt::format("{} coaxial (joints of different legs on one line)",
                                  RefsText(degeneracy.joints));
    found.push_back(std::move(degeneracy));
  }
}

void FindCoincidentCentres(const Mechanism& mechanism, std::vector<Degeneracy>& found) {
  const Closure& closure = mechanism.closure();
  // point class -> first joint of each leg's centre in it, one per leg.
  std::map<int, std::vector<JointRef>> centres;
  // point class -> leg -> whether its centre there holds its first / last joint.
  std::map<int, std::map<int, bool>> at_base;
  std::map<int, std::map<int, bool>> at_platform;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    const int f = mechanism.joint_count(l);
    std::set<int> classes_of_leg;
    for (int j = 0; j < f;) {
      const int g = mechanism.Global(l, j);
      const int point = closure.type(g) == JointType::kRevolute ? closure.PointClass(g) : -1;
      int end = j + 1;
      while (point >= 0 && end < f && closure.type(mechanism.Global(l, end)) == JointType::kRevolute &&
             closure.PointClass(mechanism.Global(l, end)) == point) {
        ++end;
      }
      // Two or three neighbouring axes through one point are a U or an S; a
      // leg through one point all along is a spherical leg (the legs of a
      // spherical PM), not a centre joining a link.
      const bool whole_leg = j == 0 && end == f;
      if (point >= 0 && end - j >= 2 && !whole_leg && classes_of_leg.insert(point).second) {
        centres[point].push_back(JointRef{l, j});
        at_base[point][l] = j == 0;
        at_platform[point][l] = end == f;
      }
      j = end;
    }
  }
  for (auto& [point, joints] : centres) {
    if (joints.size() < 2) continue;
    std::set<int> legs;
    for (const JointRef& ref : joints) legs.insert(ref.leg);
    auto& base = at_base[point];
    auto& platform = at_platform[point];
    const auto stated = [&](int a, int b) {
      return (base[a] && base[b] && States(mechanism.base(), a, b, Relation::kCommonPoint)) ||
             (platform[a] && platform[b] &&
              States(mechanism.platform(), a, b, Relation::kCommonPoint));
    };
    if (!UnstatedAmong(legs, stated)) continue;
    Degeneracy degeneracy{DegeneracyKind::kCoincidentCentres, joints, {}};
    degeneracy.text = fmt::format("the S/U centres at {} are one point", RefsText(joints));
    found.push_back(std::move(degeneracy));
  }
}

void FindPrismaticLegs(const Mechanism& mechanism, std::vector<Degeneracy>& found) {
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    Degeneracy degeneracy{DegeneracyKind::kPrismaticLeg, {}, {}};
    bool all_prismatic = true;
    for (int j = 0; j < mechanism.joint_count(l); ++j) {
      all_prismatic &= mechanism.closure().type(mechanism.Global(l, j)) == JointType::kPrismatic;
      degeneracy.joints.push_back(JointRef{l, j});
    }
    if (!all_prismatic) continue;
    degeneracy.text = fmt::format("leg {} has only prismatic joints", l + 1);
    found.push_back(std::move(degeneracy));
  }
}

// The closure Jacobian: rows 6(l-1).. say that leg l's platform twist equals
// leg 1's (J_1 q_1 - J_l q_l = 0), columns are the joints in closure order.
Eigen::MatrixXd ClosureJacobian(const Mechanism& mechanism, const Realisation& realisation) {
  const int k = mechanism.leg_count();
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6 * (k - 1), mechanism.total_joints());
  for (int l = 1; l < k; ++l) {
    for (int j = 0; j < mechanism.joint_count(0); ++j) {
      const int g = mechanism.Global(0, j);
      jacobian.block<6, 1>(6 * (l - 1), g) =
          JointTwist(mechanism.closure().type(g), realisation.axes[g]);
    }
    for (int j = 0; j < mechanism.joint_count(l); ++j) {
      const int g = mechanism.Global(l, j);
      jacobian.block<6, 1>(6 * (l - 1), g) =
          -JointTwist(mechanism.closure().type(g), realisation.axes[g]);
    }
  }
  return jacobian;
}

void FindIdleJoints(const Mechanism& mechanism, std::uint64_t seed, DegenerateGeometry& out) {
  if (mechanism.leg_count() < 2) {
    out.idle_checked = true;  // a serial chain: every joint moves the platform
    return;
  }
  const int n = mechanism.total_joints();
  for (int attempt = 0; attempt < kIdleAttempts; ++attempt, seed = DeriveSeed(seed, attempt)) {
    std::optional<Realisation> realised = TryRealiseGeometry(mechanism, seed, &out.idle_detail);
    if (!realised) return;
    const Realisation& realisation = *realised;
    if (!realisation.generic) {
      out.idle_detail = "no generic geometry: " + realisation.non_generic;
      return;
    }
    // The declared topology's velocities: the loops closed and the declared
    // relations kept (a joint that only a motion breaking them turns is
    // idle in the topology).
    const RelationResiduals relations(mechanism);
    Eigen::MatrixXd jacobian;
    if (relations.empty()) {
      jacobian = ClosureJacobian(mechanism, realisation);
    } else {
      const LoopKinematics kinematics(mechanism, realisation);
      LoopState home;
      kinematics.Evaluate(JointVector::Zero(n), home);
      jacobian = KeepingJacobian(kinematics, home, kinematics.MovedAxes(home), relations);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
    Eigen::VectorXd singular = Eigen::VectorXd::Zero(n);
    singular.head(svd.singularValues().size()) = svd.singularValues();
    const RankDecision rank = DecideRank(singular, 1.0);
    if (!rank.clear) {
      out.idle_detail = fmt::format("unclear rank of the closure Jacobian (gap {:.3g})", rank.gap);
      continue;
    }
    out.idle_checked = true;
    out.idle_detail.clear();
    if (rank.rank == n) return;  // rigid
    const Eigen::MatrixXd kernel = svd.matrixV().rightCols(n - rank.rank);
    Degeneracy degeneracy{DegeneracyKind::kIdleJoints, {}, {}};
    for (int g = 0; g < n; ++g) {
      if (kernel.row(g).lpNorm<Eigen::Infinity>() < kIdleRateTolerance) {
        degeneracy.joints.push_back(mechanism.RefOf(g));
      }
    }
    if (degeneracy.joints.empty()) return;
    degeneracy.text = fmt::format("{} never move{} (zero rate in every motion, first order)",
                                  RefsText(degeneracy.joints),
                                  degeneracy.joints.size() == 1 ? "s" : "");
    out.found.push_back(std::move(degeneracy));
    return;
  }
}

}  // namespace

const char* DegeneracyKindName(DegeneracyKind kind) {
  switch (kind) {
    case DegeneracyKind::kCoaxialJoints: return "coaxial-joints";
    case DegeneracyKind::kCoincidentCentres: return "coincident-centres";
    case DegeneracyKind::kPrismaticLeg: return "prismatic-leg";
    case DegeneracyKind::kIdleJoints: return "idle-joints";
  }
  return "?";
}

std::vector<std::string> DegeneracyKindNames(std::uint8_t kinds) {
  std::vector<std::string> names;
  for (int k = 0; k < kDegeneracyKinds; ++k) {
    if ((kinds >> k) & 1) names.emplace_back(DegeneracyKindName(static_cast<DegeneracyKind>(k)));
  }
  return names;
}

DegenerateGeometry FindDegenerateGeometry(const Mechanism& mechanism, std::uint64_t seed) {
  DegenerateGeometry out;
  FindCoaxialJoints(mechanism, out.found);
  FindCoincidentCentres(mechanism, out.found);
  FindPrismaticLegs(mechanism, out.found);
  FindIdleJoints(mechanism, seed, out);
  return out;
}

}  // namespace pocsynth::engine
