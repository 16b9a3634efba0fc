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
    // keeps the declared relations is KeepDeclaredRelations' question (a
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

// The result where a first order's rank is unclear: undecided, with the
// first-order figures.
FiniteMobility UnclearFirstOrder(const FirstOrder& first, const char* detail) {
  FiniteMobility out;
  SetInstantaneous(first, out);
  AsInstantaneous(first, out);
  out.decided = false;
  out.detail = detail;
  return out;
}

// The configurations that keep the declared relations, sampled as the
// closure's are: the local dimension test on the loop closure and the
// relation equations together, from their first order at q0 (rigid where
// that first order is; undecided ones take its figures).
FiniteMobility DeclaredMotion(const LoopKinematics& kinematics, const RelationResiduals& relations,
                              const FiniteOptions& options) {
  LoopState home;
  kinematics.Evaluate(JointVector::Zero(kinematics.total()), home);
  const FirstOrder keeping = FirstOrderKeeping(kinematics, home, relations, kReferenceRule);
  if (!keeping.clear || !keeping.platform_clear) {
    return UnclearFirstOrder(keeping,
                             "the rank of the closure with the declared relations is unclear");
  }
  if (keeping.dof == 0) return FiniteMobility{};  // rigid at first order: rigid
  FiniteOptions mode_options = options;
  mode_options.seed = DeriveSeed(options.seed, 0x30de);
  LocalDimensionTest test(kinematics, keeping, mode_options, &relations);
  FiniteMobility mode = test.Run();
  if (!mode.decided) AsInstantaneous(keeping, mode);
  return mode;
}

// Makes the closure's finite result `closure` the declared topology's
// (design.md section 7); follows_relations says whether the figures are now
// those of the closure with the relation equations. A smooth motion of the closure
// whose sample kept the relations is theirs (V is smooth at a regular q0: the
// relations hold on all of it near q0 or on a thinner part, which a sample at
// the test radius leaves by far more than the check's tolerance). Otherwise
// the relations' own configurations are sampled: where the closure's motion
// broke a relation they are the answer, and the closure's figures a separate
// fact; where it kept them at a shaky or singular q0, the sample may have
// missed a larger motion of theirs (Newton drawn back to q0 along a thin
// cusp), which then stands.
FiniteMobility KeepDeclaredRelations(const LoopKinematics& kinematics,
                                     const FiniteOptions& options, FiniteMobility closure) {
  if (!closure.decided) return closure;
  const bool broke = !closure.keeps_relations;
  if (!broke && closure.mobility_class == MobilityClass::kRegular) return closure;
  const RelationResiduals relations(kinematics.mechanism());
  if (relations.empty()) return closure;
  FiniteMobility mode = DeclaredMotion(kinematics, relations, options);
  // The instantaneous figures stay the closure's first order (the POC
  // equations' figures), whichever motion the result follows.
  mode.instantaneous_dof = closure.instantaneous_dof;
  mode.instantaneous_t = closure.instantaneous_t;
  mode.instantaneous_r = closure.instantaneous_r;
  if (!broke) {
    if (!mode.decided || mode.dof <= closure.dof) return closure;
    mode.follows_relations = true;
    return mode;
  }
  mode.follows_relations = true;
  // The relations' configurations lie in the closure's: where their motion
  // is larger than the closure's sampled one, that sample missed it (Newton
  // drawn back along a thin branch), and its figures say nothing.
  const MotionFigures own{closure.dof, closure.t, closure.r};
  const bool sample_missed = mode.decided && mode.dof > closure.dof;
  if (!sample_missed && own != MotionFigures{mode.dof, mode.t, mode.r}) {
    mode.without_relations = own;
  }
  mode.keeps_relations = !mode.decided || mode.dof > 0;
  mode.leaves_mode = mode.decided && mode.dof > 0;
  mode.detail = mode.decided ? closure.detail : closure.detail + "; " + mode.detail;
  return mode;
}

// The closure's own finite result: the shortcuts where they decide, else the
// local dimension test.
FiniteMobility AnalyseClosure(const LoopKinematics& kinematics, const FirstOrder& first,
                              const FiniteOptions& options) {
  if (!first.clear || !first.platform_clear) {
    return UnclearFirstOrder(first, "the rank at the reference configuration is unclear");
  }
  FiniteMobility out;
  SetInstantaneous(first, out);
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
  SetInstantaneous(first, finite);
  if (!finite.decided) AsInstantaneous(first, finite);
  return finite;
}

// Pure is a property of the motion's figures too (CanBeSubgroup): a
// subalgebra test passed on figures that no subgroup has is a rank decision
// gone wrong, never a subgroup.
FiniteMobility Finished(FiniteMobility out) {
  out.pure = out.pure && CanBeSubgroup(out.t, out.r);
  return out;
}

}  // namespace

bool CanBeSubgroup(int t, int r) {
  return r == 0 || r == 1 || (r == 3 && (t == 0 || t == 3));
}

FiniteMobility AnalyseFiniteMobility(const Mechanism& mechanism,
                                     const Realisation& realisation,
                                     const FiniteOptions& options) {
  const LoopKinematics kinematics(mechanism, realisation);
  const FirstOrder first = FirstOrderAt(kinematics.home(), kinematics.total());
  return Finished(
      KeepDeclaredRelations(kinematics, options, AnalyseClosure(kinematics, first, options)));
}

FiniteMobility FiniteMobilityOfPoc(const Mechanism& mechanism,
                                   const Realisation& realisation,
                                   int dof,
                                   int t,
                                   int r,
                                   int overconstraints,
                                   const BasisMatrix& platform,
                                   const FiniteOptions& options) {
  FiniteMobility out;
  if (dof > 0) {
    const LoopKinematics kinematics(mechanism, realisation);
    if (overconstraints > 0) {
      out = AnalyseClosure(
          kinematics,
          FirstOrderKnown(kinematics.home(), kinematics.total(), dof, platform, t, r), options);
      // The closure's regular figures are the POC engine's.
      if (out.mobility_class == MobilityClass::kRegular && out.decided) {
        out.dof = dof;
        out.t = t;
        out.r = r;
        out.internal_dof = dof - (t + r);
      }
    } else {
      out.dof = dof;
      out.t = t;
      out.r = r;
      out.internal_dof = dof - (t + r);
      CheckRegularMotion(kinematics, platform, nullptr, options, out);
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
    out = KeepDeclaredRelations(kinematics, options, std::move(out));
  }
  return Finished(std::move(out));
}

}  // namespace pocsynth::engine
