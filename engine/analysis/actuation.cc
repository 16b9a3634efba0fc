// Actuation by ranks over the closure kernel at the reference configuration.
//
// Why the first order decides the finite answer here: where the reference
// configuration q0 is regular, the configuration space V is a manifold of
// dimension m near q0 with the closure kernel K as its tangent space. Locking
// the driven joints S keeps V ∩ {q_S = q0_S}. The realisation's geometry is
// random within the declared relations, so q0 is a generic point of V, where
// the map q -> (q_S, platform pose) has locally constant rank; by the
// constant rank theorem the locked set is then a manifold through q0 with
// tangent K null(K_S), and the platform moves on it exactly when its twists
// over that tangent are not all zero. Their dimension is
//   rank [K_S; W^T] - rank K_S,
// where K_S are the rows of K for S and W spans the kernel coordinates that
// move the platform (the row space of the platform twists over K): the
// motions with q_S = 0 are null(K_S), of which null(K_S) ∩ null(W^T) leave
// the platform still.
#include "engine/analysis/actuation.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "engine/error.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/relation_residuals.h"
#include "engine/numeric/screw_check.h"
#include "engine/numeric/twist_space.h"

namespace pocsynth::engine {

namespace {

// Ranks of matrices with unit-scale entries (orthonormal kernel rows and
// bases): the numeric check's rule (kRankTolerance, kMinRankGap).
int RankOf(const SmallMatrix& m, bool& clear) {
  if (m.rows() == 0 || m.cols() == 0) return 0;
  // A dynamic SVD (the one the rest of the engine instantiates): the square
  // case rarely gets here, and a bounded-size SVD takes this file from 31 s
  // to 53 s to compile (g++ -O2 -g), more under the sanitizers.
  const Eigen::MatrixXd dynamic = m;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(dynamic);
  const RankDecision decision = DecideRank(svd.singularValues(), 1.0);
  clear = clear && decision.clear;
  return decision.rank;
}

// A square K_S (as many driven joints as kernel directions, no internal
// motion: the usual scheme) with |det| above this has full rank without an
// SVD: |det| = product of its singular values <= s_min s_max^(d-1), and
// s_max <= 1 (K_S is a row selection of a matrix with orthonormal columns),
// so s_min >= |det| > 1e-4, far above kRankTolerance, and the rank decision
// is clear. Below it the SVD decides.
constexpr double kFullRankDeterminant = 1e-4;

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> Split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t at = 0;;) {
    const std::size_t next = s.find(separator, at);
    parts.push_back(Trim(s.substr(at, next == std::string_view::npos ? s.npos : next - at)));
    if (next == std::string_view::npos) return parts;
    at = next + 1;
  }
}

// A positive number of at most two digits, or 0.
int Number(std::string_view s) {
  int value = 0;
  if (s.empty() || s.size() > 2) return 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  return error == std::errc() && end == s.data() + s.size() ? value : 0;
}

void AddJoint(DrivenJoints& joints, const Mechanism& mechanism, int leg, int joint,
              std::string_view where, std::string_view item) {
  if (leg < 1 || leg > mechanism.leg_count()) {
    throw InvalidMechanism(fmt::format("{}: '{}': the mechanism has {} leg{}", where, item,
                                       mechanism.leg_count(),
                                       mechanism.leg_count() == 1 ? "" : "s"));
  }
  const int joints_in_leg = mechanism.joint_count(leg - 1);
  if (joint < 1 || joint > joints_in_leg) {
    throw InvalidMechanism(fmt::format("{}: '{}': leg {} has {} joint{} (J1..J{})", where, item,
                                       leg, joints_in_leg, joints_in_leg == 1 ? "" : "s",
                                       joints_in_leg));
  }
  const JointRef ref{leg - 1, joint - 1};
  if (std::find(joints.begin(), joints.end(), ref) != joints.end()) {
    throw InvalidMechanism(
        fmt::format("{}: {} is given twice (a joint is driven by one motor)", where, ref.ToString()));
  }
  joints.push_back(ref);
}

bool Before(const JointRef& a, const JointRef& b) {
  return a.leg != b.leg ? a.leg < b.leg : a.joint < b.joint;
}

}  // namespace

DrivenJoints ParseDrivenJoints(std::string_view text, const Mechanism& mechanism,
                               std::string_view where) {
  DrivenJoints joints;
  const std::string_view trimmed = Trim(text);
  if (trimmed.empty()) throw InvalidMechanism(fmt::format("{}: no joint given", where));
  const bool by_reference = trimmed.find_first_of("LlJj") != std::string_view::npos;
  if (by_reference) {
    for (const std::string_view item : Split(trimmed, ',')) {
      // L<leg>.J<joint>
      const std::size_t dot = item.find('.');
      const bool shaped = item.size() >= 5 && (item[0] == 'L' || item[0] == 'l') &&
                          dot != std::string_view::npos && dot + 1 < item.size() &&
                          (item[dot + 1] == 'J' || item[dot + 1] == 'j');
      const int leg = shaped ? Number(item.substr(1, dot - 1)) : 0;
      const int joint = shaped ? Number(item.substr(dot + 2)) : 0;
      if (leg == 0 || joint == 0) {
        throw InvalidMechanism(fmt::format(
            "{}: '{}' is not a joint reference (expected L<leg>.J<joint>, e.g. L1.J3)", where,
            item));
      }
      AddJoint(joints, mechanism, leg, joint, where, item);
    }
  } else {
    const std::vector<std::string_view> legs = Split(trimmed, '/');
    if (static_cast<int>(legs.size()) != mechanism.leg_count()) {
      throw InvalidMechanism(fmt::format(
          "{}: '{}' gives {} leg{}, the mechanism has {} (compact form: per leg the driven joint "
          "positions joined by '+', '-' for none, legs joined by '/')",
          where, trimmed, legs.size(), legs.size() == 1 ? "" : "s", mechanism.leg_count()));
    }
    for (std::size_t l = 0; l < legs.size(); ++l) {
      if (legs[l] == "-") continue;
      for (const std::string_view position : Split(legs[l], '+')) {
        const int joint = Number(position);
        if (joint == 0) {
          throw InvalidMechanism(fmt::format(
              "{}: leg {} '{}': expected joint positions 1..6 joined by '+', or '-'", where, l + 1,
              legs[l]));
        }
        AddJoint(joints, mechanism, static_cast<int>(l) + 1, joint, where,
                 fmt::format("L{}.J{}", l + 1, joint));
      }
    }
    if (joints.empty()) throw InvalidMechanism(fmt::format("{}: no joint given", where));
  }
  std::sort(joints.begin(), joints.end(), Before);
  return joints;
}

std::string DrivenJointsText(const DrivenJoints& joints) {
  std::string out;
  for (const JointRef& ref : joints) out += (out.empty() ? "" : ",") + ref.ToString();
  return out;
}

std::string CompactScheme(const DrivenJoints& joints, int legs) {
  std::string out;
  for (int l = 0; l < legs; ++l) {
    std::string leg;
    for (const JointRef& ref : joints) {
      if (ref.leg == l) leg += (leg.empty() ? "" : "+") + std::to_string(ref.joint + 1);
    }
    out += (l ? "/" : "") + (leg.empty() ? std::string("-") : leg);
  }
  return out;
}

std::uint64_t PackScheme(const DrivenJoints& joints) {
  std::uint64_t packed = 0;
  for (const JointRef& ref : joints) packed |= std::uint64_t{1} << (6 * ref.leg + ref.joint);
  return packed;
}

DrivenJoints UnpackScheme(std::uint64_t packed, int legs) {
  DrivenJoints joints;
  for (int l = 0; l < legs; ++l) {
    for (int j = 0; j < 6; ++j) {
      if ((packed >> (6 * l + j)) & 1U) joints.push_back({l, j});
    }
  }
  return joints;
}

ActuationAnalysis::ActuationAnalysis(const Mechanism& mechanism, const Realisation& realisation,
                                     const FiniteMobility& mobility)
    : mechanism_(mechanism), realisation_(realisation) {
  Prepare(mobility);
}

ActuationAnalysis::ActuationAnalysis(const Mechanism& mechanism, const Realisation& realisation,
                                     const PocResult& poc)
    : mechanism_(mechanism), realisation_(realisation) {
  // A degenerate leg (fewer independent outputs than joints: two parallel P)
  // only adds internal motions, which the kernel holds; undecided geometry
  // means the realisation is not a generic one.
  if (poc.status == PocStatus::kUndecidedGeometry) {
    reason_ = fmt::format("the POC result is {}", PocStatusName(poc.status));
    return;
  }
  Prepare(poc.mobility);
}

void ActuationAnalysis::Prepare(const FiniteMobility& mobility) {
  const Mechanism& mechanism = mechanism_;
  const Realisation& realisation = realisation_;
  if (!mobility.decided) {
    reason_ = "the finite mobility is undecided";
    return;
  }
  if (mobility.dof == 0) {
    // Rigid, however shaky: nothing to drive.
    decided_ = true;
    return;
  }
  if (mobility.mobility_class != MobilityClass::kRegular) {
    reason_ = fmt::format(
        "the reference configuration is {}: its first-order motion is not the mechanism's",
        MobilityClassName(mobility.mobility_class));
    return;
  }
  const LoopKinematics kinematics(mechanism, realisation);
  const int total = kinematics.total();
  // The declared topology's motion (FiniteMobility): the closure with the
  // declared relations' equations. Where the closure's motion keeps them
  // their rows vanish on its kernel and change nothing.
  const RelationResiduals relations(mechanism);
  if (kinematics.legs() == 1 && relations.empty()) {
    kernel_ = Eigen::MatrixXd::Identity(total, total);
  } else {
    Eigen::MatrixXd jacobian;
    if (relations.empty()) {
      jacobian = ClosureJacobian(kinematics.home(), total);
    } else {
      LoopState home;
      kinematics.Evaluate(JointVector::Zero(total), home);
      jacobian = KeepingJacobian(kinematics, home, kinematics.MovedAxes(home), relations);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
    const RankDecision rank = DecideRank(svd.singularValues(), 1.0);
    if (!rank.clear) {
      reason_ = "the closure rank at the reference configuration is unclear";
      return;
    }
    kernel_ = svd.matrixV().rightCols(total - rank.rank);
  }
  const int f1 = mechanism.joint_count(0);
  platform_ = kinematics.home()[0] * kernel_.topRows(f1);
  if (platform_.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(platform_, Eigen::ComputeFullV);
    const RankDecision rank = DecideRank(svd.singularValues(), 1.0);
    if (!rank.clear) {
      reason_ = "the platform's motion at the reference configuration is unclear";
      return;
    }
    dof_ = rank.rank;
    internal_ = svd.matrixV().rightCols(platform_.cols() - rank.rank);
  } else {
    dof_ = 0;
    internal_ = SmallMatrix(0, 0);
  }
  if (static_cast<int>(kernel_.cols()) != mobility.dof || dof_ != mobility.t + mobility.r) {
    reason_ = fmt::format(
        "the kernel at the reference configuration ({} DOF, platform {}) differs from the "
        "finite mobility ({} DOF, "
        "platform {})",
        kernel_.cols(), dof_, mobility.dof, mobility.t + mobility.r);
    return;
  }
  decided_ = true;
}

SmallMatrix ActuationAnalysis::LockedRows(const DrivenJoints& joints) const {
  SmallMatrix rows(static_cast<Eigen::Index>(joints.size()), kernel_.cols());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    rows.row(static_cast<Eigen::Index>(i)) =
        kernel_.row(mechanism_.Global(joints[i].leg, joints[i].joint));
  }
  return rows;
}

ActuationAnalysis::Ranks ActuationAnalysis::Uncontrolled(const DrivenJoints& joints) const {
  // uncontrolled = dim(null K_S) - dim(null K_S ∩ null W^T)
  //              = (m - rank K_S) - (m - d - rank K_S Z) = d - rank K_S + rank K_S Z,
  // with Z an orthonormal basis of null W^T (the internal motions): one small
  // SVD when the mechanism has no internal DOF (Z empty), two otherwise.
  // Bounded sizes keep the matrices on the stack: a scheme costs a few
  // microseconds, an enumeration checks a hundred per mechanism.
  const int m = static_cast<int>(kernel_.cols());
  const int s = static_cast<int>(joints.size());
  const SmallMatrix locked = LockedRows(joints);
  Ranks out;
  if (s == m && internal_.cols() == 0 && std::abs(locked.determinant()) > kFullRankDeterminant) {
    return out;  // K_S is square and regular: nothing uncontrolled
  }
  out.uncontrolled = dof_ - RankOf(locked, out.clear);
  if (internal_.cols() > 0) {
    const SmallMatrix locked_internal = locked * internal_;
    out.uncontrolled += RankOf(locked_internal, out.clear);
  }
  return out;
}

double ActuationAnalysis::Conditioning(const DrivenJoints& joints) const {
  if (!decided_ || dof_ == 0 || static_cast<int>(joints.size()) != dof_) return 0.0;
  const Ranks ranks = Uncontrolled(joints);
  if (!ranks.clear || ranks.uncontrolled != 0) return 0.0;
  // Motor rates rho = K_S c, platform twist W c (c the kernel coordinates):
  // the map is W K_S^+ on the rates a motion can have; internal motions (W c
  // = 0) add nothing to it.
  const Eigen::MatrixXd locked = LockedRows(joints);
  const Eigen::MatrixXd map =
      Eigen::MatrixXd(platform_) * locked.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(map).singularValues();
  if (s.size() < dof_ || s(0) <= 0) return 0.0;
  return s(dof_ - 1) / s(0);
}

ActuationVerdict ActuationAnalysis::Check(const DrivenJoints& joints) const {
  ActuationVerdict verdict;
  verdict.joints = joints;
  if (!decided_) {
    verdict.clear = false;
    return verdict;
  }
  verdict.redundant = static_cast<int>(joints.size()) > dof_;
  if (dof_ == 0) {  // rigid: the platform stays still whatever is driven
    verdict.valid = true;
    return verdict;
  }
  const Ranks ranks = Uncontrolled(joints);
  verdict.clear = ranks.clear;
  verdict.uncontrolled = ranks.uncontrolled;
  verdict.valid = ranks.clear && ranks.uncontrolled == 0;
  if (verdict.uncontrolled <= 0) return verdict;
  // The platform twists left: over null(K_S).
  const int m = static_cast<int>(kernel_.cols());
  Eigen::MatrixXd free_motions = Eigen::MatrixXd::Identity(m, m);
  if (!joints.empty()) {
    const Eigen::MatrixXd locked = LockedRows(joints);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(locked, Eigen::ComputeFullV);
    const int rank = DecideRank(svd.singularValues(), 1.0).rank;
    free_motions = svd.matrixV().rightCols(m - rank);
  }
  const Eigen::MatrixXd twists = platform_ * free_motions;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(twists, Eigen::ComputeFullU);
  const TwistSpace left = TwistSpace::Span(svd.matrixU().leftCols(verdict.uncontrolled));
  verdict.uncontrolled_r = left.xi_r();
  verdict.uncontrolled_t = verdict.uncontrolled - verdict.uncontrolled_r;
  std::vector<Eigen::Vector3d> directions;
  for (const Axis& axis : realisation_.axes) directions.push_back(axis.direction);
  verdict.translations = NameDirections(left.Translations(), mechanism_, directions, realisation_);
  verdict.rotations = NameDirections(left.Rotations(), mechanism_, directions, realisation_);
  return verdict;
}

namespace {

// Best first: one position in every leg, base-adjacent (smallest sum of
// positions), prismatic before revolute, then leg by leg.
struct Score {
  int mixed = 0;
  int position_sum = 0;
  int revolute = 0;
};

struct Candidate {
  DrivenJoints joints;
  Score score;
};

bool Better(const Score& a, const DrivenJoints& a_joints, const Score& b,
            const DrivenJoints& b_joints) {
  if (a.mixed != b.mixed) return a.mixed < b.mixed;
  if (a.position_sum != b.position_sum) return a.position_sum < b.position_sum;
  if (a.revolute != b.revolute) return a.revolute < b.revolute;
  return std::lexicographical_compare(a_joints.begin(), a_joints.end(), b_joints.begin(),
                                      b_joints.end(), Before);
}

bool Better(const Candidate& a, const Candidate& b) {
  return Better(a.score, a.joints, b.score, b.joints);
}

Score ScoreOf(const DrivenJoints& joints, const Mechanism& mechanism, bool per_leg) {
  Score c;
  for (const JointRef& ref : joints) {
    c.position_sum += ref.joint;
    if (mechanism.closure().type(mechanism.Global(ref.leg, ref.joint)) == JointType::kRevolute) {
      ++c.revolute;
    }
    // The "same position" rule is for one joint per leg.
    if (per_leg && ref.joint != joints.front().joint) c.mixed = 1;
  }
  return c;
}

// Calls `visit` with every tuple of one joint per leg.
template <typename Visit>
void ForEachPerLeg(const Mechanism& mechanism, Visit&& visit) {
  const int k = mechanism.leg_count();
  std::vector<int> position(k, 0);
  DrivenJoints joints(k);
  while (true) {
    for (int l = 0; l < k; ++l) joints[l] = {l, position[l]};
    visit(joints);
    int l = k - 1;
    while (l >= 0 && ++position[l] == mechanism.joint_count(l)) position[l--] = 0;
    if (l < 0) return;
  }
}

// Calls `visit` with every set of `size` joints. At most C(36, 6) = 1 947 792
// sets: the platform has at most 6 DOF, the mechanism at most 36 joints.
template <typename Visit>
void ForEachSet(const Mechanism& mechanism, int size, Visit&& visit) {
  std::vector<JointRef> all;
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    for (int j = 0; j < mechanism.joint_count(l); ++j) all.push_back({l, j});
  }
  const int n = static_cast<int>(all.size());
  if (size > n || size == 0) return;
  std::vector<int> pick(size);
  std::iota(pick.begin(), pick.end(), 0);
  DrivenJoints joints(size);
  while (true) {
    for (int i = 0; i < size; ++i) joints[i] = all[pick[i]];
    visit(joints);
    int i = size - 1;
    while (i >= 0 && pick[i] == n - size + i) --i;
    if (i < 0) return;
    ++pick[i];
    for (int j = i + 1; j < size; ++j) pick[j] = pick[j - 1] + 1;
  }
}

}  // namespace

ActuationSchemes ActuationAnalysis::Schemes(int listed) const {
  ActuationSchemes out;
  out.decided = decided_;
  out.reason = reason_;
  out.dof = dof_;
  if (!decided_ || dof_ == 0) return out;
  // The `listed` best valid candidates, kept as a max-heap on Better (the
  // worst kept on top), so that memory stays bounded by `listed`.
  std::vector<Candidate> best;
  const auto worse = [](const Candidate& a, const Candidate& b) { return Better(a, b); };
  bool per_leg = false;
  const auto visit = [&](const DrivenJoints& joints) {
    const Ranks ranks = Uncontrolled(joints);
    if (!ranks.clear || ranks.uncontrolled != 0) return;
    ++out.count;
    if (listed <= 0) return;
    const Score score = ScoreOf(joints, mechanism_, per_leg);
    if (static_cast<int>(best.size()) < listed) {
      best.push_back({joints, score});
      std::push_heap(best.begin(), best.end(), worse);
    } else if (Better(score, joints, best.front().score, best.front().joints)) {
      // Only a better scheme is copied (the usual enumeration keeps one).
      std::pop_heap(best.begin(), best.end(), worse);
      best.back() = {joints, score};
      std::push_heap(best.begin(), best.end(), worse);
    }
  };
  if (dof_ == mechanism_.leg_count()) {
    per_leg = true;
    ForEachPerLeg(mechanism_, visit);
  }
  if (out.count == 0) {
    per_leg = false;
    best.clear();
    ForEachSet(mechanism_, dof_, visit);
  }
  out.per_leg = per_leg;
  std::sort_heap(best.begin(), best.end(), worse);
  for (Candidate& c : best) out.schemes.push_back(std::move(c.joints));
  if (!out.schemes.empty()) out.base_mounted = IsBaseMounted(PackScheme(out.schemes.front()));
  return out;
}

}  // namespace pocsynth::engine
