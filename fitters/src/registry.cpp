#include "arcid/fitters/registry.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/taubin.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/circle3/constrained.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/circle3/projected.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/svd.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"

namespace arcid {
namespace {

// Adapts fit_circle_<name>(points, options = {}) to the registry's Circle2FitFn.
template <auto Fit>
Circle2Fit with_defaults(Points2 points) {
  return Fit(points, {});
}

// The named variants: a method with other options than its defaults.
Circle2Fit landau_accelerated(Points2 points) {
  return fit_circle_landau(points, {.accelerated = true});
}
Circle2Fit lm_kasa_start(Points2 points) {
  return fit_circle_lm(points, {.start = Circle2Start::kasa});
}
Circle2Fit trust_region_dogleg(Points2 points) {
  return fit_circle_trust_region(points, {.strategy = Circle2TrustRegionOptions::Strategy::dogleg});
}

constexpr Invariance kFullyInvariant{};
// Karimäki and Riemann are not invariant as published (the estimate depends on the reference
// point, resp. on the sphere's scale and origin), but here both run on data centred at the
// centroid and scaled to unit rms spread, with Karimäki's origin a data point chosen by index:
// that pins the frame to the data, so both are fully equivariant (the registry suite checks it).
constexpr bool kGeometricMinimum = true;

// The built-in 2D circle fitters. Add a method here (one line) and it is listed by the CLI,
// tested by tests/fitters, benchmarked and available to every experiment.
const std::array kCircle2Methods{
    Circle2Method{"hyper", MethodFamily::algebraic, kCircle2MinPoints,
                  "Al-Sharadqah & Chernov 2009, EJS 3:886, sec. 7 (HyperSVD)",
                  &with_defaults<fit_circle_hyper>, kFullyInvariant},
    Circle2Method{"kasa", MethodFamily::algebraic, kCircle2MinPoints,
                  "Kasa 1976, IEEE TIM 25:8, eq. 4", &with_defaults<fit_circle_kasa>,
                  kFullyInvariant},
    Circle2Method{"karimaki", MethodFamily::algebraic, kCircle2MinPoints,
                  "Karimaki 1991, NIM A305:187 (closed form, error matrix, correction)",
                  &with_defaults<fit_circle_karimaki>, kFullyInvariant},
    Circle2Method{"landau", MethodFamily::iterative, kCircle2MinPoints,
                  "Landau 1987, CVGIP 38:317 (fixed-point iteration)",
                  &with_defaults<fit_circle_landau>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"pratt", MethodFamily::algebraic, kCircle2MinPoints,
                  "Pratt 1987, SIGGRAPH 21(4):145 (B^2+C^2-4AD=1, PrattSVD)",
                  &with_defaults<fit_circle_pratt>, kFullyInvariant},
    Circle2Method{"riemann", MethodFamily::algebraic, kCircle2MinPoints,
                  "Lillekjendlie 1997, CVIU 67:311 (Riemann sphere plane fit)",
                  &with_defaults<fit_circle_riemann>, kFullyInvariant},
    Circle2Method{"lm", MethodFamily::geometric, kCircle2MinPoints,
                  "Chernov & Lesort 2005, JMIV 23:239 (Levenberg-Marquardt, full a,b,R)",
                  &with_defaults<fit_circle_lm>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"trust-region", MethodFamily::geometric, kCircle2MinPoints,
                  "More 1978, LNM 630:105 (trust region via Ceres, residual r_i - R)",
                  &with_defaults<fit_circle_trust_region>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"chernov-lesort", MethodFamily::geometric, kCircle2MinPoints,
                  "Chernov & Lesort 2005, JMIV 23:239, sec. 3 (LM in A, D, theta; exact distance)",
                  &with_defaults<fit_circle_chernov_lesort>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"thomas", MethodFamily::algebraic, kCircle2MinPoints,
                  "Thomas & Chan 1989, CVGIP 45:362 (power sums, centred)",
                  &with_defaults<fit_circle_thomas>, kFullyInvariant},
    Circle2Method{"taubin", MethodFamily::algebraic, kCircle2MinPoints,
                  "Taubin 1991, IEEE PAMI 13:1115 (TaubinSVD)", &with_defaults<fit_circle_taubin>,
                  kFullyInvariant},
    // Named variants (options other than the defaults), tested and compared like the others.
    Circle2Method{"landau:accelerated", MethodFamily::iterative, kCircle2MinPoints,
                  "Landau 1987 with SQUAREM (Varadhan & Roland 2008, Scand. J. Stat. 35:335, S3)",
                  &landau_accelerated, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"lm:kasa-start", MethodFamily::geometric, kCircle2MinPoints,
                  "Chernov & Lesort 2005, JMIV 23:239, started from Kasa instead of Hyper",
                  &lm_kasa_start, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"trust-region:dogleg", MethodFamily::geometric, kCircle2MinPoints,
                  "Powell 1970 dogleg trust region (Ceres DOGLEG), residual r_i - R",
                  &trust_region_dogleg, kFullyInvariant, kGeometricMinimum},
};

template <auto Fit>
PlaneFit plane_with_defaults(Points3 points) {
  return Fit(points, {});
}

// The built-in plane fitters (one line each, like kCircle2Methods).
const std::array kPlaneMethods{
    PlaneMethod{"svd", MethodFamily::algebraic, kPlaneMinPoints,
                "Shakarji 1998, J. Res. NIST 103:633, sec. 3.1; dissertation sec. 4.3 Step 1",
                &plane_with_defaults<fit_plane_svd>, kFullyInvariant, kGeometricMinimum},
    PlaneMethod{"lm", MethodFamily::geometric, kPlaneMinPoints,
                "Marquardt 1963; dissertation sec. 4.2 eqs. 7, 8, 10",
                &plane_with_defaults<fit_plane_lm>, kFullyInvariant, kGeometricMinimum},
    PlaneMethod{"tsvd-gn", MethodFamily::geometric, kPlaneMinPoints,
                "dissertation sec. 4.2 eq. 9 (truncated SVD); Hollerbach & Wampler 1996",
                &plane_with_defaults<fit_plane_tsvd_gn>, kFullyInvariant, kGeometricMinimum},
};

Circle3Fit constrained_circle3(Points3 points, const PlaneFitFn& plane_fit) {
  return fit_circle3_constrained(points, {.plane_fit = plane_fit});
}
Circle3Fit geometric3d_circle3(Points3 points, const PlaneFitFn& plane_fit) {
  return fit_circle3_geometric3d(points, {.plane_fit = plane_fit});
}

// The first method of `methods` with that name, or nullptr.
template <typename Method>
const Method* find_by_name(std::string_view name, std::span<const Method> methods) {
  const auto it =
      std::find_if(methods.begin(), methods.end(), [&](const Method& m) { return m.name == name; });
  return it == methods.end() ? nullptr : &*it;
}

}  // namespace

std::string_view to_string(MethodFamily family) {
  switch (family) {
    case MethodFamily::algebraic:
      return "algebraic";
    case MethodFamily::geometric:
      return "geometric";
    case MethodFamily::iterative:
      return "iterative";
  }
  return "unknown";
}

std::span<const Circle2Method> circle2_methods() { return kCircle2Methods; }

const Circle2Method* find_circle2_method(std::string_view name,
                                         std::span<const Circle2Method> methods) {
  return find_by_name(name, methods);
}

std::span<const PlaneMethod> plane_methods() { return kPlaneMethods; }

const PlaneMethod* find_plane_method(std::string_view name, std::span<const PlaneMethod> methods) {
  return find_by_name(name, methods);
}

std::vector<Circle3Method> make_circle3_methods(std::span<const Circle2Method> circle2) {
  std::vector<Circle3Method> methods;
  methods.push_back({"constrained", MethodFamily::iterative, kCircle3MinPoints,
                     "dissertation sec. 4.2 Step 2, eq. 11 (sphere residuals, KKT)",
                     &constrained_circle3});
  for (const auto& m : circle2) {
    const Circle2Method* fit2 = &m;
    methods.push_back({"projected:" + std::string(m.name), m.family,
                       std::max(kCircle3MinPoints, m.min_points),
                       "dissertation sec. 4.3 Step 2, eq. 12 + " + std::string(m.reference),
                       [fit2](Points3 points, const PlaneFitFn& plane_fit) {
                         return fit_circle3_projected(points, fit2->fit, {.plane_fit = plane_fit});
                       },
                       m.invariance, m.geometric_minimum, fit2});
  }
  methods.push_back({"geometric3d", MethodFamily::geometric, kCircle3MinPoints,
                     "orthogonal-distance ML circle in space (Ceres), from projected:hyper",
                     &geometric3d_circle3, kFullyInvariant, kGeometricMinimum});
  return methods;
}

std::span<const Circle3Method> circle3_methods() {
  static const std::vector<Circle3Method> methods = make_circle3_methods(circle2_methods());
  return methods;
}

const Circle3Method* find_circle3_method(std::string_view name,
                                         std::span<const Circle3Method> methods) {
  return find_by_name(name, methods);
}

std::vector<Circle3Method> MethodSet::circle3() const {
  std::vector<Circle3Method> methods = make_circle3_methods(circle2);
  methods.insert(methods.end(), extra_circle3.begin(), extra_circle3.end());
  return methods;
}

}  // namespace arcid
