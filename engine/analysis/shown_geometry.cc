// The choice between the textbook layout and the generic realisation.
#include "engine/analysis/shown_geometry.h"

#include <fmt/format.h>

#include "engine/numeric/finite_mobility.h"
#include "engine/realisation/presentation_realisation.h"

namespace pocsynth::engine {

namespace {

std::string Figures(const NumericResult& r) {
  return fmt::format("DOF {}, {}, {}", r.dof, r.label, MobilityClassName(r.finite.mobility_class));
}

}  // namespace

ShownGeometry ChooseGeometry(const Mechanism& mechanism, GeometryChoice choice,
                             const NumericOptions& options) {
  // The seed after resampling depends only on the reference-pose ranks, so
  // the check without its walk picks the realisation the full check uses.
  NumericOptions reference_only = options;
  reference_only.full_cycle = false;
  const NumericResult generic = CheckNumerically(mechanism, reference_only);
  ShownGeometry shown;
  shown.realisation = RealiseGeometry(mechanism, generic.seed);
  if (options.random_base_frame) {
    shown.realisation =
        Transformed(shown.realisation, RandomRigidMotion(DeriveSeed(generic.seed, 0xf7a3e)));
  }
  if (choice == GeometryChoice::kGeneric) return shown;
  std::string why;
  std::optional<Realisation> layout = TryRealisePresentation(mechanism, &why);
  if (!layout) {
    shown.fallback = fmt::format("no textbook layout keeps the relations ({})", why);
    return shown;
  }
  layout->seed = generic.seed;
  const NumericResult laid = CheckRealisation(mechanism, *layout, reference_only);
  if (laid.status != NumericStatus::kOk || laid.dof != generic.dof || laid.t != generic.t ||
      laid.r != generic.r ||
      laid.finite.mobility_class != generic.finite.mobility_class) {
    shown.fallback = fmt::format("the textbook layout moves otherwise ({} against {})",
                                 laid.status == NumericStatus::kOk ? Figures(laid)
                                                                   : NumericStatusName(laid.status),
                                 Figures(generic));
    return shown;
  }
  shown.realisation = std::move(*layout);
  shown.presentation = true;
  return shown;
}

}  // namespace pocsynth::engine
