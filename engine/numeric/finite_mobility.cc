// The second-order shortcut, and the numerical local
// dimension test (Bates, Hauenstein, Peterson, Sommese, SIAM J. Numer. Anal.
// 2009; Wampler, Hauenstein, Sommese, Mech. Mach. Theory 46, 2011): random
// points near q0 projected onto V by minimum-norm Newton steps, at two
// radii, tell tangent directions (displacement ~ radius) from normal ones
// (~ radius^2).
#include "engine/numeric/finite_mobility.h"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/numeric/first_order.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/numeric/relation_residuals.h"
#include "engine/numeric/second_order.h"
#include "engine/numeric/twist_space.h"
#include "engine/random.h"

namespace pocsynth::engine {

namespace {

using first_order::BasisMatrix;
using first_order::FirstOrder;
using first_order::FirstOrderAt;
using first_order::FirstOrderKeeping;
using first_order::FirstOrderKnown;
using first_order::IsSubalgebra;
using first_order::kReferenceRule;
using first_order::kSampleRule;
using first_order::PlatformTwistsAt;
using first_order::SameSpace;
using first_order::WideMatrix;

// Sampled directions beyond the kernel dimension: with m0 + 6 samples the
// smallest tangent singular value of the displacements stays above ~0.3.
constexpr int kExtraSamples = 6;
// The curvature of V near q0 grows like the inverse of the closure
// Jacobian's smallest nonzero singular value (a near-degenerate geometry
// has one of ~1e-3): the test radius shrinks with it, so that the normal
// displacements stay second order; not below kSmallestRadius, where
// Newton's accuracy at a shaky point (~1e-6) is 2e-3 of the smaller radius.
constexpr double kRadiusPerSingularValue = 1.0;
constexpr double kSmallestRadius = 2e-3;
// Projections tried per sample before the test gives up (a new direction
// each time).
constexpr int kProjectionTries = 3;

Eigen::VectorXd SingularValuesOf(const Eigen::MatrixXd& m) {
  if (m.rows() == 0 || m.cols() == 0) return Eigen::VectorXd();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
}

// Tangent directions among sampled displacements over their radius: the
// singular values at the smaller radius above kTangentSingularValue. Each
// must be within kTangentScaling of its value at the larger radius, or the
// count is unclear (a normal direction curved enough to look tangent).
// Values below the cut are normal ones or round-off, whose ratio between
// the radii means nothing.
int CountTangent(const Eigen::VectorXd& large,
                 const Eigen::VectorXd& small,
                 bool& clear) {
  int count = 0;
  for (Eigen::Index i = 0; i < small.size(); ++i) {
    if (!(small(i) > kTangentSingularValue)) continue;  // normal, or round-off
    ++count;
    const bool stable = large(i) < kTangentScaling * small(i) &&
                        small(i) < kTangentScaling * large(i);
    if (!stable) clear = false;
  }
  return count;
}

struct Sample {
  JointVector q;   // the projected point
  Twist platform;  // log of the platform pose (leg 1) at q
  double distance = 0.0;
};

class LocalDimensionTest {
 public:
  /// With `relations`, the test samples the motion that keeps them: the
  /// projections keep them, and a nearby configuration's first order is that
  /// of the closure and the relations together.
  LocalDimensionTest(const LoopKinematics& kinematics,
                     const FirstOrder& reference,
                     const FiniteOptions& options,
                     const RelationResiduals* relations = nullptr)
      : kinematics_(kinematics),
        reference_(reference),
        relations_(relations),
        radius_(std::clamp(reference.smallest_kept * kRadiusPerSingularValue,
                           kSmallestRadius,
                           options.radius)),
        random_(options.seed) {}

  FiniteMobility Run() {
    FiniteMobility out;
    out.method = FiniteMethod::kLocalDimension;
    const int m0 = reference_.dof;
    const int samples = m0 + kExtraSamples;
    std::vector<JointVector> directions;
    for (int j = 0; j < samples; ++j)
      directions.push_back(RandomKernelDirection());
    std::vector<Sample> large;
    std::vector<Sample> small;
    if (!Project(directions, radius_, large)) return Undecided(out);
    const double farthest =
        std::max_element(large.begin(), large.end(), [](auto& a, auto& b) {
          return a.distance < b.distance;
        })->distance;
    if (farthest < kReturnedFraction * radius_) {
      // Every nearby point came back to q0: an isolated configuration.
      out.mobility_class = MobilityClass::kShaky;
      return out;
    }
    if (!Project(directions, radius_ / kRadiusRatio, small))
      return Undecided(out);
    bool clear = true;
    const int displaced = CountTangent(
        SingularValuesOf(Displacements(large, radius_)),
        SingularValuesOf(Displacements(small, radius_ / kRadiusRatio)),
        clear);
    if (!clear) {
      detail_ =
          "a sampled displacement is neither tangent nor normal to the motion";
      return Undecided(out);
    }
    std::vector<FirstOrder> landing;
    if (!Land(large, landing, out)) return Undecided(out);
    if (!Classify(displaced, landing, large, small, out)) return Undecided(out);
    if (!detail_.empty()) out.detail = detail_;
    return out;
  }

  /// The nearby configuration whose first order decided the result (after a
  /// decided Run that reached the landing step).
  const JointVector* ChosenLanding() const {
    return chosen_ >= 0 ? &landing_q_[chosen_] : nullptr;
  }

 private:
  // The two farthest samples are generic points of the components they
  // reached; their closure kernels bound the dimension there, which the
  // displacements at q0 overstate when q0 is a singular point (a cone of
  // motions spans more than its dimension). Fills `landing` with their first
  // orders; false when one is unclear (detail_ says so).
  bool Land(const std::vector<Sample>& large, std::vector<FirstOrder>& landing,
            FiniteMobility& out) {
    std::vector<int> order(large.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return large[a].distance > large[b].distance;
    });
    for (int i = 0; i < std::min<int>(2, static_cast<int>(order.size())); ++i) {
      LoopState state;
      JointVector q = large[order[i]].q;
      kinematics_.Evaluate(q, state);
      landing.push_back(relations_ != nullptr
                            ? FirstOrderKeeping(kinematics_, state, *relations_, kSampleRule)
                            : FirstOrderAt(state.twists, kinematics_.total(), kSampleRule));
      landing_q_.push_back(q);
      if (!landing.back().clear) {
        detail_ = "the rank at a nearby configuration is unclear";
        return false;
      }
      if (relations_ != nullptr) continue;  // kept by construction
      const std::string broken =
          FindViolatedRelation(kinematics_.mechanism().closure(),
                               kinematics_.MovedAxes(state),
                               kWalkRelationTolerance);
      if (!broken.empty() && out.keeps_relations) {
        out.keeps_relations = false;
        out.detail = fmt::format("{} at a nearby configuration", broken);
      }
    }
    return true;
  }

  // The class from the tangent count `displaced` and the landings' first
  // orders; false when it stays undecided (detail_ says why).
  bool Classify(int displaced, const std::vector<FirstOrder>& landing,
                const std::vector<Sample>& large, const std::vector<Sample>& small,
                FiniteMobility& out) {
    const int m0 = reference_.dof;
    // The largest component reached: the closure's own motion. Which motion
    // keeps the declared relations is FollowOperationMode's question (a
    // landing that happens to keep them may sit on a thinner part of a
    // larger motion).
    int chosen = -1;
    for (int i = 0; i < static_cast<int>(landing.size()); ++i) {
      if (chosen < 0 || landing[i].dof > landing[chosen].dof) chosen = i;
    }
    const FirstOrder& at = landing[chosen];
    chosen_ = chosen;
    out.dof = std::min(displaced, at.dof);
    if (out.dof == m0) {
      out.mobility_class = MobilityClass::kRegular;
      out.t = reference_.t;
      out.r = reference_.r;
      out.internal_dof = m0 - (reference_.t + reference_.r);
      out.pure = at.platform_clear && IsSubalgebra(reference_.platform) &&
                 SameSpace(reference_.platform, at.platform);
    } else if (at.dof == out.dof) {
      // Nearby, the motion is regular: q0 is a singular point of it.
      if (!at.platform_clear) {
        detail_ =
            "the platform's motion at a nearby regular configuration is "
            "unclear";
        return false;
      }
      out.mobility_class = MobilityClass::kSingular;
      out.t = at.t;
      out.r = at.r;
      out.internal_dof = at.dof - (at.t + at.r);
      const int other = 1 - chosen;
      out.pure = other < static_cast<int>(landing.size()) &&
                 landing[other].dof == at.dof && IsSubalgebra(at.platform) &&
                 SameSpace(at.platform, landing[other].platform);
    } else {
      // Rank-deficient all along the motion: its platform motion from the
      // sampled platform displacements, at the same two radii.
      out.mobility_class = MobilityClass::kShaky;
      if (out.dof > 0 && !PlatformFromDisplacements(large, small, out))
        return false;
    }
    return true;
  }

  JointVector RandomKernelDirection() {
    Eigen::VectorXd g(reference_.dof);
    for (Eigen::Index i = 0; i < g.size(); ++i) g(i) = random_.Normal();
    JointVector d = reference_.kernel * g;
    return d / d.norm();
  }

  bool Project(std::vector<JointVector>& directions,
               double radius,
               std::vector<Sample>& out) {
    out.clear();
    for (JointVector& d : directions) {
      bool projected = false;
      for (int attempt = 0; attempt < kProjectionTries && !projected;
           ++attempt) {
        if (attempt > 0) d = RandomKernelDirection();
        JointVector q = radius * d;
        LoopState state;
        const bool converged = relations_ != nullptr
                                   ? ProjectKeeping(kinematics_, q, state, *relations_)
                                   : kinematics_.Project(q, state);
        if (!converged) continue;
        out.push_back({q, Log(state.platform[0]), q.norm()});
        projected = true;
      }
      if (!projected) {
        detail_ =
            "Newton projection onto the loop closure did not converge for a "
            "sample";
        return false;
      }
    }
    return true;
  }

  static Eigen::MatrixXd Displacements(const std::vector<Sample>& samples,
                                       double radius) {
    Eigen::MatrixXd d(samples[0].q.size(), samples.size());
    for (std::size_t j = 0; j < samples.size(); ++j)
      d.col(j) = samples[j].q / radius;
    return d;
  }

  bool PlatformFromDisplacements(const std::vector<Sample>& large,
                                 const std::vector<Sample>& small,
                                 FiniteMobility& out) {
    auto platform =
        [](const std::vector<Sample>& samples, double radius, int rows) {
          Eigen::MatrixXd p(rows, samples.size());
          for (std::size_t j = 0; j < samples.size(); ++j) {
            p.col(j) = samples[j].platform.head(rows) / radius;
          }
          return p;
        };
    const double r1 = radius_;
    const double r2 = radius_ / kRadiusRatio;
    bool clear = true;
    const int dim = CountTangent(SingularValuesOf(platform(large, r1, 6)),
                                 SingularValuesOf(platform(small, r2, 6)),
                                 clear);
    out.r = CountTangent(SingularValuesOf(platform(large, r1, 3)),
                         SingularValuesOf(platform(small, r2, 3)),
                         clear);
    out.t = dim - out.r;
    out.internal_dof = out.dof - dim;
    if (!clear || out.t < 0 || out.internal_dof < 0) {
      detail_ =
          "the platform displacements of the motion are neither tangent nor "
          "normal";
      return false;
    }
    return true;
  }

  FiniteMobility Undecided(FiniteMobility out) const {
    out.decided = false;
    out.detail = detail_;
    return out;
  }

  const LoopKinematics& kinematics_;
  const FirstOrder& reference_;
  const RelationResiduals* relations_;
  const double radius_;
  Random random_;
  std::string detail_;
  std::vector<JointVector> landing_q_;
  int chosen_ = -1;
};

void SetInstantaneous(const FirstOrder& first, FiniteMobility& out) {
  out.instantaneous_dof = first.dof;
  out.instantaneous_t = first.t;
  out.instantaneous_r = first.r;
}

// The instantaneous figures as the finite ones (regular, or undecided).
void AsInstantaneous(const FirstOrder& first, FiniteMobility& out) {
  out.dof = first.dof;
  out.t = first.t;
  out.r = first.r;
  out.internal_dof = first.dof - (first.t + first.r);
}

// A regular motion is a displacement subgroup when its twist space is a
// subalgebra that one nearby configuration of the motion shares. The nearby
// configuration is a random point at the test radius projected onto V;
// `kernel` (if given) keeps the point on the motion's tangent. The same
// point tells whether the motion keeps the declared relations: V is smooth
// at a regular q0, so the configurations that keep them are either all of V
// near q0 or a thinner part of it, no motion of their own; a relation lost
// at the sample (by O(radius) or O(radius^2), far above the check's 1e-7)
// is lost by the mechanism's motion.
//
// With `kernel`, the point also tests the regularity that the second order
// only suggested: a step along the tangent of a regular motion lands on it
// at about the step's length (see kRegularStepFraction). False where the
// step did not project or came back towards q0: then there is no regular
// motion through q0 and `out` is left to the local dimension test.
bool CheckRegularMotion(const LoopKinematics& kinematics,
                        const BasisMatrix& platform,
                        const JointMatrix* kernel,
                        const FiniteOptions& options,
                        FiniteMobility& out) {
  const bool subalgebra = IsSubalgebra(platform);
  const bool relations = !RelationResiduals(kinematics.mechanism()).empty();
  out.pure = false;
  if (kernel == nullptr && !subalgebra && !relations) return true;
  Random random(options.seed);
  JointVector q(kinematics.total());
  if (kernel != nullptr) {
    Eigen::VectorXd g(kernel->cols());
    for (Eigen::Index i = 0; i < g.size(); ++i) g(i) = random.Normal();
    q = *kernel * g;
  } else {
    for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = random.Normal();
  }
  q *= options.radius / q.norm();
  LoopState state;
  if (!kinematics.Project(q, state)) return kernel == nullptr;
  if (kernel != nullptr && q.norm() < kRegularStepFraction * options.radius) return false;
  out.pure = subalgebra && SameSpace(platform, PlatformTwistsAt(state.twists));
  if (!relations) return true;
  const std::string broken = FindViolatedRelation(
      kinematics.mechanism().closure(), kinematics.MovedAxes(state), kWalkRelationTolerance);
  if (!broken.empty()) {
    out.keeps_relations = false;
    out.detail = fmt::format("{} at a nearby configuration", broken);
  }
  return true;
}

}  // namespace

const char* MobilityClassName(MobilityClass mobility_class) {
  switch (mobility_class) {
    case MobilityClass::kRegular:
      return "regular";
    case MobilityClass::kShaky:
      return "shaky";
    case MobilityClass::kSingular:
      return "singular";
  }
  return "?";
}

const char* FiniteMethodName(FiniteMethod method) {
  switch (method) {
    case FiniteMethod::kFullRank:
      return "full-rank";
    case FiniteMethod::kSecondOrder:
      return "second-order";
    case FiniteMethod::kSecondOrderRigid:
      return "second-order-rigid";
    case FiniteMethod::kLocalDimension:
      return "local-dimension";
  }
  return "?";
}

namespace {

FiniteMobility Analyse(const LoopKinematics& kinematics, const FirstOrder& first,
                       const FiniteOptions& options);

// At a shaky or singular q0 the configurations that keep the declared
// relations (the closure and the relation equations together) are sampled
// the same way. Where a sampled motion of the closure alone broke a relation
// and they form a piece of the configuration space of their own, an
// operation mode, the result is that mode's motion and says the mechanism
// can leave it at q0; where they are larger than that sampled motion, the
// sample missed them and the result is theirs. Otherwise `finite` stays the
// closure's sampled motion.
void FollowOperationMode(const LoopKinematics& kinematics, const FirstOrder& first,
                         const FiniteOptions& options, FiniteMobility& finite) {
  const RelationResiduals relations(kinematics.mechanism());
  if (relations.empty()) return;
  LoopState home;
  kinematics.Evaluate(JointVector::Zero(kinematics.total()), home);
  const FirstOrder mode_first = FirstOrderKeeping(kinematics, home, relations, kReferenceRule);
  if (!mode_first.clear || !mode_first.platform_clear || mode_first.dof == 0) return;
  FiniteOptions mode_options = options;
  mode_options.seed = DeriveSeed(options.seed, 0x30de);
  LocalDimensionTest test(kinematics, mode_first, mode_options, &relations);
  FiniteMobility mode = test.Run();
  const JointVector* landing = test.ChosenLanding();
  if (!mode.decided || mode.dof == 0 || landing == nullptr) return;
  // The relations' configurations are a component of their own when they
  // have the largest dimension of the configuration space at q0 (a piece of
  // that dimension inside it is one), or when at a generic one of them the
  // closure alone allows no other motion.
  LoopState there;
  kinematics.Evaluate(*landing, there);
  const FirstOrder unrestricted = FirstOrderAt(there.twists, kinematics.total(), kSampleRule);
  const bool smooth_there = unrestricted.clear && unrestricted.dof == mode.dof;
  // The mode's configurations lie in the configuration space: a mode larger
  // than the sampled motion of the closure alone shows that sample missed it
  // (Newton drawn back to q0 along a thin cusp of a singular configuration).
  const bool larger = mode.dof > finite.dof;
  if (finite.keeps_relations && !larger) return;
  if (mode.dof != finite.dof && !smooth_there && !larger) return;
  const bool left = !finite.keeps_relations;
  const std::string broken = left ? finite.detail : std::string();
  finite = mode;
  // Against the closure's first order: regular where it is the mode's,
  // singular where it drops to the mode's at the nearby configuration,
  // shaky where it stays above it.
  finite.mobility_class = mode.dof == first.dof ? MobilityClass::kRegular
                          : smooth_there        ? MobilityClass::kSingular
                                                : MobilityClass::kShaky;
  finite.leaves_mode = left;
  finite.keeps_relations = true;
  finite.detail = broken;
}

}  // namespace

FiniteMobility AnalyseFiniteMobility(const Mechanism& mechanism,
                                     const Realisation& realisation,
                                     const FiniteOptions& options) {
  const LoopKinematics kinematics(mechanism, realisation);
  return Analyse(kinematics, FirstOrderAt(kinematics.home(), kinematics.total()), options);
}

namespace {

FiniteMobility Analyse(const LoopKinematics& kinematics, const FirstOrder& first,
                       const FiniteOptions& options) {
  FiniteMobility out;
  SetInstantaneous(first, out);
  if (!first.clear || !first.platform_clear) {
    AsInstantaneous(first, out);
    out.decided = false;
    out.detail = "the rank at the reference configuration is unclear";
    return out;
  }
  if (first.dof == 0) return out;  // rigid at first order: rigid
  if (options.second_order_shortcut) {
    bool regular = first.left_null.cols() == 0;
    if (!regular) {
      const std::vector<Eigen::MatrixXd> forms =
          SecondOrderForms(kinematics.home(), first.kernel, first.left_null);
      if (SecondOrderVanishes(forms)) {
        regular = true;
        out.method = FiniteMethod::kSecondOrder;
      } else if (SecondOrderRigid(forms)) {
        out.method = FiniteMethod::kSecondOrderRigid;
        out.mobility_class = MobilityClass::kShaky;
        return out;
      }
    }
    if (regular) {
      AsInstantaneous(first, out);
      // A full-row-rank closure is regular (implicit function theorem); a
      // vanishing second order only suggests it, and the tangent step tests
      // it (a higher order may still block every direction).
      const bool moved =
          CheckRegularMotion(kinematics, first.platform, &first.kernel, options, out);
      if (moved || out.method != FiniteMethod::kSecondOrder) return out;
    }
  }
  LocalDimensionTest test(kinematics, first, options);
  FiniteMobility finite = test.Run();
  // At a regular q0 the configuration space is smooth: one motion, no mode
  // to follow.
  if (finite.decided && finite.mobility_class != MobilityClass::kRegular) {
    FollowOperationMode(kinematics, first, options, finite);
  }
  SetInstantaneous(first, finite);
  if (!finite.decided) AsInstantaneous(first, finite);
  return finite;
}

}  // namespace

FiniteMobility FiniteMobilityOfPoc(const Mechanism& mechanism,
                                   const Realisation& realisation,
                                   int dof,
                                   int t,
                                   int r,
                                   int overconstraints,
                                   const BasisMatrix& platform,
                                   const FiniteOptions& options) {
  FiniteMobility out;
  if (dof > 0 && overconstraints > 0) {
    const LoopKinematics kinematics(mechanism, realisation);
    out = Analyse(kinematics,
                  FirstOrderKnown(kinematics.home(), kinematics.total(), dof, platform, t, r),
                  options);
    if (out.mobility_class == MobilityClass::kRegular && out.decided) {
      out.dof = dof;
      out.t = t;
      out.r = r;
      out.internal_dof = dof - (t + r);
    }
  } else if (dof > 0) {
    out.dof = dof;
    out.t = t;
    out.r = r;
    out.internal_dof = dof - (t + r);
    CheckRegularMotion(LoopKinematics(mechanism, realisation), platform, nullptr, options, out);
  }
  if (!out.decided) {
    out.dof = dof;
    out.t = t;
    out.r = r;
    out.internal_dof = dof - (t + r);
  }
  out.instantaneous_dof = dof;
  out.instantaneous_t = t;
  out.instantaneous_r = r;
  return out;
}

}  // namespace pocsynth::engine
