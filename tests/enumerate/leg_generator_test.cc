// Leg generator: completeness against a brute force over every matrix, each
// leg once and in order, known members and non-members, and the invariance
// rules checked against finite motions of realised legs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/model/leg_closure.h"
#include "engine/model/mechanism.h"
#include "engine/notation/chain_notation.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"
#include "enumerate/leg_generator.h"

namespace pocsynth::enumerate {
namespace {

using engine::Axis;
using engine::Closure;
using engine::JointType;
using engine::TopologyMatrix;

// The 5-joint runs (generation ~20 s, plus their checks) are opt-in.
bool LongTests() {
  const char* value = std::getenv("POCSYNTH_LONG_TESTS");
  return value != nullptr && std::string(value) == "1";
}

TopologyMatrix MatrixOf(const std::string& chain) {
  return engine::ClosedMatrix(engine::CloseLeg(engine::ParseChain(chain, "leg 1")));
}

engine::Mechanism OneLeg(const TopologyMatrix& matrix) {
  engine::MechanismSpec spec;
  spec.legs.push_back(engine::LegFromMatrix(matrix, "leg 1"));
  return engine::Mechanism(std::move(spec));
}

std::string Text(const TopologyMatrix& matrix) {
  try {
    return engine::PrintChain(engine::CloseLeg(engine::LegFromMatrix(matrix, "leg 1")));
  } catch (const Error&) {
    std::string text;
    for (const auto& row : matrix) {
      for (int code : row) text += std::to_string(code);
      text += ' ';
    }
    return text;
  }
}

// ---------------------------------------------------------------- brute force

// Every symmetric matrix with f joints: each diagonal 8 or 9, each
// off-diagonal code 0..5.
template <typename Visit>
void ForEachMatrix(int f, Visit visit) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < f; ++i) {
    for (int j = i + 1; j < f; ++j) pairs.push_back({i, j});
  }
  long codes = 1;
  for (std::size_t p = 0; p < pairs.size(); ++p) codes *= 6;
  TopologyMatrix matrix(f, std::vector<int>(f, 0));
  for (int diagonal = 0; diagonal < (1 << f); ++diagonal) {
    for (int i = 0; i < f; ++i) {
      matrix[i][i] = (diagonal >> i & 1) ? engine::kPrismaticCode : engine::kRevoluteCode;
    }
    for (long code = 0; code < codes; ++code) {
      long rest = code;
      for (const auto& [i, j] : pairs) {
        matrix[i][j] = matrix[j][i] = static_cast<int>(rest % 6);
        rest /= 6;
      }
      visit(matrix);
    }
  }
}

struct BruteForce {
  std::map<TopologyMatrix, bool> legs;   // closed matrix -> leg_invariant
  std::vector<TopologyMatrix> closed;    // every distinct closure met
  double seconds = 0.0;
};

// Every matrix with f joints, closed; each distinct closure checked once;
// the valid ones kept with their leg_invariant flag (dedup by the closed
// matrix: inputs with the same closure are the same leg).
const BruteForce& BruteForceOf(int f) {
  static std::map<int, BruteForce> cache;
  if (auto it = cache.find(f); it != cache.end()) return it->second;
  BruteForce& out = cache[f];
  const auto start = std::chrono::steady_clock::now();
  std::set<TopologyMatrix> seen;
  ForEachMatrix(f, [&](const TopologyMatrix& matrix) {
    TopologyMatrix closed;
    try {
      closed = engine::ClosedMatrix(engine::CloseLeg(engine::LegFromMatrix(matrix, "leg 1")));
    } catch (const InvalidMechanism&) {
      return;
    }
    if (!seen.insert(closed).second) return;
    out.closed.push_back(closed);
    bool leg_invariant = false;
    if (IsValidLeg(closed, &leg_invariant)) out.legs[closed] = leg_invariant;
  });
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

void ExpectGeneratorMatchesBruteForce(int max_joints) {
  const std::vector<GeneratedLeg> legs = GenerateLegs(max_joints);
  std::map<TopologyMatrix, bool> generated;
  for (const GeneratedLeg& leg : legs) {
    EXPECT_TRUE(generated.emplace(leg.matrix, leg.leg_invariant).second)
        << "generated twice: " << leg.chain;
  }
  std::map<TopologyMatrix, bool> brute;
  for (int f = 1; f <= max_joints; ++f) {
    const BruteForce& b = BruteForceOf(f);
    std::cout << "[ brute    ] " << f << " joints: " << b.closed.size() << " distinct closures, "
              << b.legs.size() << " legs, " << b.seconds << " s\n";
    brute.insert(b.legs.begin(), b.legs.end());
  }
  for (const auto& [matrix, invariant] : brute) {
    const auto it = generated.find(matrix);
    EXPECT_NE(it, generated.end()) << "missed by the generator: " << Text(matrix);
    if (it != generated.end()) {
      EXPECT_EQ(it->second, invariant) << Text(matrix);
    }
  }
  for (const auto& [matrix, invariant] : generated) {
    EXPECT_TRUE(brute.count(matrix)) << "not found by the brute force: " << Text(matrix);
  }
  EXPECT_EQ(generated.size(), brute.size());
}

TEST(LegGenerator, MatchesBruteForceUpToThreeJoints) { ExpectGeneratorMatchesBruteForce(3); }

// 746,496 four-joint matrices: about 5-10 s on the 2-core reference machine,
// under the 20 s budget for the default run.
TEST(LegGenerator, MatchesBruteForceUpToFourJoints) { ExpectGeneratorMatchesBruteForce(4); }

TEST(LegGenerator, EveryMatrixThatPassesIsItsOwnClosure) {
  for (int f = 1; f <= 3; ++f) {
    ForEachMatrix(f, [](const TopologyMatrix& matrix) {
      if (!IsValidLeg(matrix)) return;
      EXPECT_EQ(engine::ClosedMatrix(engine::CloseLeg(engine::LegFromMatrix(matrix, "leg 1"))),
                matrix);
    });
  }
}

// ---------------------------------------------------------------- the list

TEST(LegGenerator, EachLegOnceInDeterministicOrder) {
  const std::vector<GeneratedLeg> legs = GenerateLegs(4);
  ASSERT_FALSE(legs.empty());
  for (std::size_t i = 1; i < legs.size(); ++i) {
    EXPECT_TRUE(LegOrder(legs[i - 1].matrix, legs[i].matrix))
        << legs[i - 1].chain << " before " << legs[i].chain;
  }
  for (const GeneratedLeg& leg : legs) {
    EXPECT_EQ(leg.joint_count, static_cast<int>(leg.matrix.size()));
    EXPECT_EQ(engine::ClosedMatrix(*engine::TryCloseMatrix(leg.matrix)), leg.matrix) << leg.chain;
    // The chain is the canonical notation and reads back as the same leg.
    EXPECT_EQ(MatrixOf(leg.chain), leg.matrix) << leg.chain;
    EXPECT_EQ(leg.chain, engine::PrintChain(*engine::TryCloseMatrix(leg.matrix)));
  }
  const std::vector<GeneratedLeg> again = GenerateLegs(4);
  ASSERT_EQ(again.size(), legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    EXPECT_EQ(again[i].matrix, legs[i].matrix);
    EXPECT_EQ(again[i].chain, legs[i].chain);
    EXPECT_EQ(again[i].leg_invariant, legs[i].leg_invariant);
  }
}

// Regression values, equal to the brute force above with the engine's
// closure of this version: a closure that derives more (or less) changes
// which matrices are closed, hence these counts (and the catalogue's legs).
constexpr long kLegsByJoints[] = {0, 2, 12, 166, 3044};
constexpr long kLegsWithFiveJoints = 49051;

TEST(LegGenerator, CountsByJointCount) {
  GenerationStats stats;
  const std::vector<GeneratedLeg> legs = GenerateLegs(4, &stats);
  EXPECT_EQ(stats.legs_by_joints, std::vector<long>(std::begin(kLegsByJoints), std::end(kLegsByJoints)));
  std::cout << "[ counts   ] legs by joint count:";
  for (std::size_t f = 1; f < stats.legs_by_joints.size(); ++f) std::cout << ' ' << stats.legs_by_joints[f];
  std::cout << " (" << legs.size() << " in all), " << stats.seconds << " s\n";
}

TEST(LegGenerator, SmallestLegs) {
  std::set<std::string> chains;
  for (const GeneratedLeg& leg : GenerateLegs(2)) chains.insert(leg.chain);
  EXPECT_EQ(chains, (std::set<std::string>{"R", "P", "R-R", "R||R", "R_|_R", "R*R", "R-P",
                                           "R||P", "R_|_P", "P-R", "P||R", "P_|_R", "P-P",
                                           "P_|_P"}));
}

const std::vector<GeneratedLeg>& LegsUpToFour() {
  static const std::vector<GeneratedLeg> legs = GenerateLegs(4);
  return legs;
}

const GeneratedLeg* Find(const std::vector<GeneratedLeg>& legs, const std::string& chain) {
  const TopologyMatrix matrix = MatrixOf(chain);
  for (const GeneratedLeg& leg : legs) {
    if (leg.matrix == matrix) return &leg;
  }
  return nullptr;
}

TEST(LegGenerator, KnownMembers) {
  const std::vector<GeneratedLeg>& legs = LegsUpToFour();
  for (const std::string chain : {"R||R||R||P",        // 3-RRC leg
                                  "P||R||R||R",        // Cartesian 3-PRRR leg
                                  "R_|_P_|_R; 1||3",   // planar RPR
                                  "R||R||R",           // planar RRR
                                  "R*R*R",             // spherical
                                  "R_|_R_|_P",         // Tricept's UP leg
                                  "R||R||R-P"}) {
    const GeneratedLeg* leg = Find(legs, chain);
    ASSERT_NE(leg, nullptr) << chain;
    EXPECT_TRUE(leg->leg_invariant) << chain;
  }
  // Five joints, beyond GenerateLegs(4): the same predicate.
  bool leg_invariant = true;
  EXPECT_TRUE(IsValidLeg(MatrixOf("R_|_P-S"), &leg_invariant));  // 3-RPS leg
  EXPECT_TRUE(leg_invariant);
  EXPECT_TRUE(IsValidLeg(MatrixOf("U-P-S")));  // Tricept, Gough-Stewart (6 joints)
  const LegCheck tsai = CheckLeg(MatrixOf("R_|_R-P-R_|_R; 1||5; 2||4"));
  EXPECT_EQ(tsai.status, LegStatus::kValid) << tsai.detail;
  EXPECT_FALSE(tsai.leg_invariant);
}

TEST(LegGenerator, KnownNonMembers) {
  const std::vector<GeneratedLeg>& legs = LegsUpToFour();
  EXPECT_EQ(Find(legs, "R||R||R||R"), nullptr);
  EXPECT_EQ(CheckLeg(MatrixOf("R||R||R||R")).status, LegStatus::kDegenerate);
  // Lost in any motion: a common point across a P at an angle, coaxial
  // across anything that is not along the line.
  EXPECT_EQ(CheckLeg(MatrixOf("R-P-R; 1*3")).status, LegStatus::kNotKeepable);
  EXPECT_EQ(CheckLeg(MatrixOf("R-R-R-R; 2||4")).status, LegStatus::kNotKeepable);
  // Not closed: the closure adds 1||3.
  EXPECT_EQ(CheckLeg({{8, 1, 0}, {1, 8, 1}, {0, 1, 8}}).status, LegStatus::kNotClosed);
  EXPECT_EQ(CheckLeg(MatrixOf("R||R_|_R; 1_|_3")).status, LegStatus::kValid);
}

// Relations that hold while the platform keeps its orientation are kept even
// where that motion locks a joint (leg_generator.cc, "Held platform
// orientation"): R1||R3 across an R2 parallel to neither is lost when R2
// turns, and with the orientation held R2 cannot turn, so 1||3 holds.
TEST(LegGenerator, OrientationKeptLegsWithALockedJoint) {
  const std::vector<GeneratedLeg>& legs = LegsUpToFour();
  for (const char* chain : {"R-R-R; 1||3", "R*R-R; 1_|_3", "R_|_R-R-R; 1||4"}) {
    const GeneratedLeg* leg = Find(legs, chain);
    ASSERT_NE(leg, nullptr) << chain;
    EXPECT_FALSE(leg->leg_invariant) << chain;
    EXPECT_EQ(ClassifyKeeping(engine::CloseLeg(engine::ParseChain(chain, "leg 1"))).keeping,
              Keeping::kOrientation)
        << chain;
  }
  // The issue's two legs of translational 3-leg mechanisms (a peer
  // catalogue's): R4, resp. R2, is idle while the platform translates.
  for (const char* chain : {"P-R||R_|_R_|_R; 2||5", "P_|_R_|_R||R||R; 1||3"}) {
    const LegCheck check = CheckLeg(MatrixOf(chain));
    EXPECT_EQ(check.status, LegStatus::kValid) << chain << ": " << check.detail;
    EXPECT_FALSE(check.leg_invariant) << chain;
  }
}

TEST(LegGenerator, CanonicalForms) {
  // A line and a direction always lie in a plane: R#P is R-P.
  EXPECT_EQ(CheckLeg(MatrixOf("R#P")).status, LegStatus::kNotCanonical);
  EXPECT_EQ(CheckLeg(MatrixOf("P#P")).status, LegStatus::kNotCanonical);
  EXPECT_EQ(CheckLeg(MatrixOf("R-P")).status, LegStatus::kValid);
  // One line and two directions in a plane do constrain: kept.
  EXPECT_EQ(CheckLeg(MatrixOf("R#P#P")).status, LegStatus::kValid);
  // Two lines that meet: R*R, not R#R; a path of two lone intersections
  // starts with *.
  EXPECT_EQ(CheckLeg(MatrixOf("R#R")).status, LegStatus::kNotCanonical);
  EXPECT_EQ(CheckLeg(MatrixOf("R*R")).status, LegStatus::kValid);
  EXPECT_EQ(CheckLeg(MatrixOf("R*R#R")).status, LegStatus::kValid);
  EXPECT_EQ(CheckLeg(MatrixOf("R#R*R")).status, LegStatus::kNotCanonical);
  // A triangle of lines is a plane, not lone intersections.
  EXPECT_NE(CheckLeg(MatrixOf("R#R#R")).status, LegStatus::kNotCanonical);
}

TEST(LegGenerator, RejectsBadInput) {
  EXPECT_THROW(GenerateLegs(0), Error);
  EXPECT_THROW(GenerateLegs(7), Error);
  EXPECT_EQ(CheckLeg({}).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg({{8, 0}, {0}}).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg({{7}}).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg({{8, 1}, {2, 8}}).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg({{8, 6}, {6, 8}}).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg(TopologyMatrix(7, std::vector<int>(7, 0))).status, LegStatus::kMalformed);
  EXPECT_EQ(CheckLeg({{8, 4}, {4, 9}}).status, LegStatus::kInconsistent);
  EXPECT_EQ(CheckLeg(MatrixOf("R||R")).status, LegStatus::kValid);
}

// The rank CheckLeg uses is AnalyzePoc's leg rank, and the numeric screw
// check's twist rank agrees with it.
TEST(LegGenerator, RankIsTheEnginesAndTheScrewChecks) {
  engine::NumericOptions options;
  options.full_cycle = false;
  for (const GeneratedLeg& leg : LegsUpToFour()) {
    const engine::Mechanism mechanism = OneLeg(leg.matrix);
    const engine::PocResult poc = engine::AnalyzePoc(mechanism);
    EXPECT_EQ(poc.legs[0].space.dim(), leg.joint_count) << leg.chain;
    EXPECT_EQ(poc.status, engine::PocStatus::kDecided) << leg.chain;
    const engine::NumericResult numeric = engine::CheckNumerically(mechanism, options);
    ASSERT_EQ(numeric.leg_ranks.size(), 1u);
    EXPECT_EQ(numeric.leg_ranks[0], leg.joint_count) << leg.chain;
  }
}

// ---------------------------------------------------------------- motion

// A relation that holds exactly stays at round-off (~1e-14) after finite
// motions at unit scale; a lost one shows an error of the order of the
// motion (0.1..1). 1e-7 separates them by many orders of magnitude.
constexpr double kMotionTolerance = 1e-7;
// Joint displacements of a random motion: up to about 70 degrees / 1.2 units.
constexpr double kMaxDisplacement = 1.2;
// A joint counts as moving in a held-orientation walk when its value leaves
// zero by this much: a locked joint stays at the projection's round-off
// (~1e-12), a free one moves with the step (0.2), or, where the realisation
// happens to make its rate small (two directions within 1e-2 of parallel),
// at 1e-3 of it.
constexpr double kMovedThreshold = 1e-6;

struct Rigid {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

Rigid Compose(const Rigid& a, const Rigid& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// The finite motion of one joint about/along its home axis.
Rigid JointMotion(JointType type, const Axis& axis, double q) {
  Rigid motion;
  if (type == JointType::kRevolute) {
    motion.rotation = Eigen::AngleAxisd(q, axis.direction).toRotationMatrix();
    motion.translation = axis.point - motion.rotation * axis.point;
  } else {
    motion.translation = q * axis.direction;
  }
  return motion;
}

// Product of exponentials with home axes: axis k is moved by joints 0..k-1.
std::vector<Axis> MovedAxes(const Closure& c, const std::vector<Axis>& home,
                            const std::vector<double>& q, Eigen::Matrix3d* last_rotation = nullptr) {
  std::vector<Axis> moved = home;
  Rigid g;
  for (int k = 0; k < c.size(); ++k) {
    moved[k].direction = g.rotation * home[k].direction;
    moved[k].point = g.rotation * home[k].point + g.translation;
    g = Compose(g, JointMotion(c.type(k), home[k], q[k]));
  }
  if (last_rotation != nullptr) *last_rotation = g.rotation;
  return moved;
}

// The first relation broken by one of `trials` random finite motions of
// every joint; empty when all hold.
std::string BrokenByLegMotion(const engine::Mechanism& mechanism, const engine::Realisation& home,
                              std::uint64_t seed, int trials) {
  const Closure& c = mechanism.closure();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> displacement(-kMaxDisplacement, kMaxDisplacement);
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> q(c.size());
    for (double& value : q) value = displacement(rng);
    const std::string broken =
        engine::FindViolatedRelation(c, MovedAxes(c, home.axes, q), kMotionTolerance);
    if (!broken.empty()) return broken;
  }
  return {};
}

Eigen::MatrixXd AngularJacobian(const Closure& c, const std::vector<Axis>& moved) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3, c.size());
  for (int k = 0; k < c.size(); ++k) {
    if (c.type(k) == JointType::kRevolute) jacobian.col(k) = moved[k].direction;
  }
  return jacobian;
}

// Rank of the joint twists at the home pose: R = (u, p x u), P = (0, u).
int TwistRank(const Closure& c, const std::vector<Axis>& axes) {
  Eigen::MatrixXd twists(6, c.size());
  for (int k = 0; k < c.size(); ++k) twists.col(k) = engine::JointTwist(c.type(k), axes[k]);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(twists);
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

struct HeldWalk {
  std::string broken;          // first relation lost, empty if none
  std::vector<double> moved;   // largest |q_k| reached
};

// Walks along motions that keep the last link's orientation: a random step
// in the kernel of the angular Jacobian, then Newton back onto the set where
// the product of the rotations is the identity (cut at 1e-9 relative: the
// Jacobian is rank-deficient by construction, design.md lesson (b)).
HeldWalk WalkWithOrientationHeld(const engine::Mechanism& mechanism,
                                 const engine::Realisation& home, std::uint64_t seed, int steps) {
  const Closure& c = mechanism.closure();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  HeldWalk walk;
  walk.moved.assign(c.size(), 0.0);
  std::vector<double> q(c.size(), 0.0);
  Eigen::Matrix3d rotation;
  for (int step = 0; step < steps; ++step) {
    std::vector<Axis> moved = MovedAxes(c, home.axes, q, &rotation);
    const Eigen::MatrixXd jacobian = AngularJacobian(c, moved);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
    int rank = 0;
    for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()(i) > 1e-9;
    const Eigen::MatrixXd kernel = svd.matrixV().rightCols(c.size() - rank);
    if (kernel.cols() == 0) return walk;
    Eigen::VectorXd coefficients(kernel.cols());
    for (int i = 0; i < coefficients.size(); ++i) coefficients(i) = normal(rng);
    Eigen::VectorXd dq = kernel * coefficients;
    dq *= 0.2 / dq.cwiseAbs().maxCoeff();
    std::vector<double> trial = q;
    for (int k = 0; k < c.size(); ++k) trial[k] += dq(k);
    bool converged = false;
    for (int iteration = 0; iteration < 60 && !converged; ++iteration) {
      moved = MovedAxes(c, home.axes, trial, &rotation);
      const Eigen::AngleAxisd error(rotation);
      const Eigen::Vector3d e = error.angle() * error.axis();
      if (e.norm() < 1e-13) {
        converged = true;
        break;
      }
      Eigen::JacobiSVD<Eigen::MatrixXd> newton(AngularJacobian(c, moved),
                                               Eigen::ComputeThinU | Eigen::ComputeThinV);
      newton.setThreshold(1e-9);
      const Eigen::VectorXd correction = newton.solve(e);
      for (int k = 0; k < c.size(); ++k) trial[k] -= correction(k);
    }
    if (!converged) continue;  // a bad step: try another direction
    q = trial;
    for (int k = 0; k < c.size(); ++k) walk.moved[k] = std::max(walk.moved[k], std::abs(q[k]));
    walk.broken = engine::FindViolatedRelation(c, MovedAxes(c, home.axes, q), kMotionTolerance);
    if (!walk.broken.empty()) return walk;
  }
  return walk;
}

struct Verdicts {
  int implied = 0;
  int kept = 0;
  int lost = 0;
  int orientation = 0;
  int locked = 0;              // orientation-kept, with a joint locked
  int held_lost = 0;           // lost, checked with the orientation held
  int kept_by_a_lock = 0;      // ... where that motion kept every relation
                               // and locked a joint
  int held_kept_but_lost = 0;  // ... kept every relation, moved every joint
  std::vector<std::string> examples;
};

// The rules against the motion, for one closed matrix; counts what it saw.
void CheckAgainstMotion(const TopologyMatrix& matrix, std::uint64_t seed, Verdicts* verdicts) {
  std::optional<engine::Mechanism> mechanism;
  engine::Realisation home;
  try {
    mechanism.emplace(OneLeg(matrix));
    home = engine::RealiseGeometry(*mechanism, seed);
  } catch (const InvalidMechanism&) {
    return;  // no geometry
  }
  if (!home.generic) return;  // the closure misses a relation: nothing to judge
  // A class implied by the other relations is kept with them whatever its
  // own rule says; such a matrix is not canonical (the leg without it is).
  if (!ImpliedClass(matrix).empty()) {
    ++verdicts->implied;
    return;
  }
  const KeepingResult rule = ClassifyKeeping(mechanism->closure());
  const std::string broken = BrokenByLegMotion(*mechanism, home, seed, 6);
  if (rule.keeping == Keeping::kLegInvariant) {
    ++verdicts->kept;
    EXPECT_EQ(broken, "") << Text(matrix) << ": the rules keep every relation";
    return;
  }
  ++verdicts->lost;
  EXPECT_NE(broken, "") << Text(matrix) << ": the rules lose " << rule.relation
                        << ", a random motion keeps everything";
  const LegCheck check = CheckLeg(matrix);
  if (check.status != LegStatus::kValid && check.status != LegStatus::kNotKeepable &&
      check.status != LegStatus::kNotCanonical) {
    return;  // rejected for another reason (degenerate, no generic geometry)
  }
  if (TwistRank(mechanism->closure(), home.axes) < static_cast<int>(matrix.size())) {
    return;  // degenerate (R/R/R-R; 1/4), which the lost relation may mask
  }
  // Held orientation: walks that keep the last link's orientation, and the
  // joints they move (a joint they never move is locked in that motion).
  std::string held_broken;
  std::vector<double> moved(matrix.size(), 0.0);
  for (int w = 0; w < 4 && held_broken.empty(); ++w) {
    const HeldWalk walk = WalkWithOrientationHeld(*mechanism, home, seed + 101 * w, 8);
    held_broken = walk.broken;
    for (std::size_t k = 0; k < moved.size(); ++k) moved[k] = std::max(moved[k], walk.moved[k]);
  }
  bool some_locked = false;
  for (std::size_t k = 0; k < moved.size(); ++k) {
    some_locked |= mechanism->closure().type(static_cast<int>(k)) == JointType::kRevolute &&
                   moved[k] < kMovedThreshold;
  }
  if (rule.keeping == Keeping::kOrientation) {
    // Every relation holds in that motion, and the leg is emitted whether or
    // not the motion locks a joint.
    ++verdicts->orientation;
    verdicts->locked += some_locked;
    EXPECT_EQ(held_broken, "") << Text(matrix) << ": lost with the platform's orientation held";
    EXPECT_NE(check.status, LegStatus::kNotKeepable) << Text(matrix) << ": " << check.detail;
    return;
  }
  // Lost: completeness of the held-orientation rule. Where that motion
  // moves every joint, some relation breaks in it too (else the generator
  // would miss a leg). Where it locks one, a relation across the locked
  // joint can survive (R-R-R-R; 2||4: R1 and R3 locked, R2 and R4
  // counter-rotate); the rules do not see locks, those are only counted.
  ++verdicts->held_lost;
  if (!held_broken.empty()) return;
  if (some_locked) {
    ++verdicts->kept_by_a_lock;
    return;
  }
  ++verdicts->held_kept_but_lost;
  if (verdicts->examples.size() < 8) verdicts->examples.push_back(Text(matrix));
}

std::string Examples(const Verdicts& verdicts) {
  std::string text;
  for (const std::string& example : verdicts.examples) text += "\n  " + example;
  return text;
}

// Every closed, consistent matrix with up to four joints, degenerate or not:
// the rules call a leg leg-invariant exactly when random finite motions keep
// every relation of its closure.
TEST(LegInvariance, RulesMatchFiniteMotionUpToFourJoints) {
  Verdicts verdicts;
  std::uint64_t seed = 1;
  for (int f = 1; f <= 4; ++f) {
    for (const TopologyMatrix& matrix : BruteForceOf(f).closed) {
      CheckAgainstMotion(matrix, engine::DeriveSeed(0x1e9, seed++), &verdicts);
    }
  }
  std::cout << "[ motion   ] kept " << verdicts.kept << ", lost " << verdicts.lost
            << ", orientation-kept " << verdicts.orientation << " (locked " << verdicts.locked
            << "), lost and checked with the orientation held " << verdicts.held_lost
            << " (kept by a lock " << verdicts.kept_by_a_lock << "), implied classes skipped " << verdicts.implied << "\n";
  EXPECT_GT(verdicts.kept, 2000);
  EXPECT_GT(verdicts.lost, 5000);
  EXPECT_GT(verdicts.orientation, 1000);
  EXPECT_GT(verdicts.locked, 500);
  EXPECT_GT(verdicts.held_lost, 1000);
  EXPECT_EQ(verdicts.held_kept_but_lost, 0)
      << "relations the held-orientation motion keeps, the rules lose:" << Examples(verdicts);
}

// Random legs of 5 and 6 joints with many relations (a seeded sample: the
// matrices are too many to try all), built as random chains and closed.
TopologyMatrix RandomClosedLeg(std::mt19937_64& rng, int f) {
  const char* operators[] = {"-", "||", "_|_", "*", "#", "||", "_|_", "-"};
  for (;;) {
    std::string chain;
    for (int j = 0; j < f; ++j) {
      if (j > 0) chain += operators[rng() % 8];
      chain += rng() % 3 == 0 ? 'P' : 'R';
    }
    const int clauses = static_cast<int>(rng() % 4);
    for (int c = 0; c < clauses; ++c) {
      const int a = static_cast<int>(rng() % f);
      const int b = static_cast<int>(rng() % f);
      if (std::abs(a - b) < 2) continue;
      chain += "; " + std::to_string(a + 1) + operators[1 + rng() % 4] + std::to_string(b + 1);
    }
    try {
      const TopologyMatrix matrix = MatrixOf(chain);
      if (engine::ClosedMatrix(engine::CloseLeg(engine::LegFromMatrix(matrix, "leg 1"))) == matrix) {
        return matrix;
      }
    } catch (const Error&) {
    }
  }
}

TEST(LegInvariance, RulesMatchFiniteMotionOnFiveAndSixJoints) {
  std::mt19937_64 rng(20261213);
  Verdicts verdicts;
  for (int sample = 0; sample < 3000; ++sample) {
    const int f = 5 + sample % 2;
    CheckAgainstMotion(RandomClosedLeg(rng, f), engine::DeriveSeed(0x5e7, sample), &verdicts);
  }
  std::cout << "[ motion   ] 5-6 joints: kept " << verdicts.kept << ", lost " << verdicts.lost
            << ", orientation-kept " << verdicts.orientation << " (locked " << verdicts.locked
            << "), lost and checked with the orientation held " << verdicts.held_lost
            << " (kept by a lock " << verdicts.kept_by_a_lock << "), implied classes skipped " << verdicts.implied << "\n";
  EXPECT_GT(verdicts.kept, 100);
  EXPECT_GT(verdicts.lost, 100);
  EXPECT_EQ(verdicts.held_kept_but_lost, 0)
      << "relations the held-orientation motion keeps, the rules lose:" << Examples(verdicts);
}

// Tsai's leg: 2||4 survives every motion (only a P between), 1||5 only with
// the platform's orientation held.
TEST(LegInvariance, TsaisLegKeepsItsParallelsOnlyWithOrientationHeld) {
  const TopologyMatrix matrix = MatrixOf("R_|_R-P-R_|_R; 1||5; 2||4");
  const engine::Mechanism mechanism = OneLeg(matrix);
  const engine::Realisation home = engine::RealiseGeometry(mechanism, 7);
  EXPECT_NE(BrokenByLegMotion(mechanism, home, 7, 4), "");
  const HeldWalk walk = WalkWithOrientationHeld(mechanism, home, 7, 10);
  EXPECT_EQ(walk.broken, "");
  for (double moved : walk.moved) EXPECT_GT(moved, kMovedThreshold);
}

// ---------------------------------------------------------------- long runs

TEST(LegGeneratorLong, FiveJoints) {
  if (!LongTests()) GTEST_SKIP() << "set POCSYNTH_LONG_TESTS=1";
  GenerationStats stats;
  const std::vector<GeneratedLeg> legs = GenerateLegs(5, &stats);
  std::cout << "[ counts   ] legs 1..5 joints:";
  for (std::size_t f = 1; f < stats.legs_by_joints.size(); ++f) std::cout << ' ' << stats.legs_by_joints[f];
  std::cout << ", " << stats.seconds << " s\n";
  EXPECT_EQ(stats.legs_by_joints[5], kLegsWithFiveJoints);
  for (std::size_t i = 1; i < legs.size(); ++i) EXPECT_TRUE(LegOrder(legs[i - 1].matrix, legs[i].matrix));
  const GeneratedLeg* tsai = Find(legs, "R_|_R-P-R_|_R; 1||5; 2||4");
  ASSERT_NE(tsai, nullptr);
  EXPECT_FALSE(tsai->leg_invariant);
  const GeneratedLeg* rps = Find(legs, "R_|_P-S");
  ASSERT_NE(rps, nullptr);
  EXPECT_TRUE(rps->leg_invariant);
  EXPECT_EQ(Find(legs, "R||R||R||R-P"), nullptr);  // four parallel R: degenerate
  // Every chain reads back; every 5-joint leg against the motion.
  Verdicts verdicts;
  std::uint64_t seed = 0;
  std::set<TopologyMatrix> generated;
  for (const GeneratedLeg& leg : legs) {
    generated.insert(leg.matrix);
    EXPECT_EQ(MatrixOf(leg.chain), leg.matrix) << leg.chain;
    if (leg.joint_count == 5) CheckAgainstMotion(leg.matrix, ++seed, &verdicts);
  }
  EXPECT_EQ(verdicts.kept + verdicts.lost, stats.legs_by_joints[5]);
  // Completeness beyond the brute force: sampled closed 5-joint matrices
  // that pass the predicate are all generated.
  std::mt19937_64 rng(5);
  int valid = 0;
  for (int sample = 0; sample < 20000; ++sample) {
    const TopologyMatrix matrix = RandomClosedLeg(rng, 5);
    if (!IsValidLeg(matrix)) continue;
    ++valid;
    EXPECT_TRUE(generated.count(matrix)) << "missed by the generator: " << Text(matrix);
  }
  EXPECT_GT(valid, 100);
}

}  // namespace
}  // namespace pocsynth::enumerate
