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
#include "registry_entry.hpp"

namespace arcid {
namespace {

// Karimäki and Riemann are not invariant as published (the estimate depends on the reference
// point, resp. on the sphere's scale and origin), but here both run on data centred at the
// centroid and scaled to unit rms spread, with Karimäki's origin a data point chosen by index:
// that pins the frame to the data, so both are fully equivariant (the registry suite checks it).
constexpr Invariance kFullyInvariant{};
constexpr bool kGeometricMinimum = true;
constexpr bool kNotGeometricMinimum = false;

using detail::OptionsOf;
using detail::with_bound_options;

// A built-in 2D fitter (3 points, fully equivariant) with `options`: its defaults, or a named
// variant's.
template <auto Fit>
Circle2Method circle2_entry(std::string_view name, MethodFamily family, std::string_view reference,
                            bool geometric_minimum, const OptionsOf<Fit>& options = {}) {
  return with_bound_options<Fit>(Circle2Method{.name = name,
                                               .family = family,
                                               .min_points = kCircle2MinPoints,
                                               .reference = reference,
                                               .fit = {},  // with_bound_options sets it
                                               .invariance = kFullyInvariant,
                                               .geometric_minimum = geometric_minimum},
                                 options);
}

template <auto Fit>
PlaneMethod plane_entry(std::string_view name, MethodFamily family, std::string_view reference) {
  return with_bound_options<Fit>(PlaneMethod{.name = name,
                                             .family = family,
                                             .min_points = kPlaneMinPoints,
                                             .reference = reference,
                                             .fit = {},  // with_bound_options sets it
                                             .invariance = kFullyInvariant,
                                             .geometric_minimum = kGeometricMinimum});
}

// A 3D circle fitter whose options carry the plane fit it runs (`plane_fit`), set per call.
template <auto Fit>
Circle3Method circle3_entry(std::string name, MethodFamily family, std::string reference,
                            bool geometric_minimum) {
  return with_bound_options(Circle3Method{.name = std::move(name),
                                          .family = family,
                                          .min_points = kCircle3MinPoints,
                                          .reference = std::move(reference),
                                          .fit = {},  // with_bound_options sets it
                                          .invariance = kFullyInvariant,
                                          .geometric_minimum = geometric_minimum},
                            OptionsOf<Fit>{}, [](const OptionsOf<Fit>& o) -> Circle3FitFn {
                              return [o](Points3 points, const PlaneFitFn& plane_fit) {
                                OptionsOf<Fit> with_plane = o;
                                with_plane.plane_fit = plane_fit;
                                return Fit(points, with_plane);
                              };
                            });
}

// projected:<m>: the 2D fit `fit2` in the plane of `plane_fit`.
Circle3FitFn projected(Circle2FitFn fit2) {
  return [fit2 = std::move(fit2)](Points3 points, const PlaneFitFn& plane_fit) {
    return fit_circle3_projected(points, fit2, {.plane_fit = plane_fit});
  };
}

// The built-in 2D circle fitters. Add a method here (one line) and it is listed by the CLI,
// tested by tests/fitters, benchmarked and available to every experiment.
const std::array kCircle2Methods{
    circle2_entry<fit_circle_hyper>("hyper", MethodFamily::algebraic,
                                    "Al-Sharadqah & Chernov 2009, EJS 3:886, sec. 7 (HyperSVD)",
                                    kNotGeometricMinimum),
    circle2_entry<fit_circle_kasa>("kasa", MethodFamily::algebraic,
                                   "Kasa 1976, IEEE TIM 25:8, eq. 4", kNotGeometricMinimum),
    circle2_entry<fit_circle_karimaki>(
        "karimaki", MethodFamily::algebraic,
        "Karimaki 1991, NIM A305:187 (closed form, error matrix, correction)",
        kNotGeometricMinimum),
    circle2_entry<fit_circle_landau>("landau", MethodFamily::iterative,
                                     "Landau 1987, CVGIP 38:317 (fixed-point iteration)",
                                     kGeometricMinimum),
    circle2_entry<fit_circle_pratt>("pratt", MethodFamily::algebraic,
                                    "Pratt 1987, SIGGRAPH 21(4):145 (B^2+C^2-4AD=1, PrattSVD)",
                                    kNotGeometricMinimum),
    circle2_entry<fit_circle_riemann>("riemann", MethodFamily::algebraic,
                                      "Lillekjendlie 1997, CVIU 67:311 (Riemann sphere plane fit)",
                                      kNotGeometricMinimum),
    circle2_entry<fit_circle_lm>(
        "lm", MethodFamily::geometric,
        "Chernov & Lesort 2005, JMIV 23:239 (Levenberg-Marquardt, full a,b,R)", kGeometricMinimum),
    circle2_entry<fit_circle_trust_region>(
        "trust-region", MethodFamily::geometric,
        "More 1978, LNM 630:105 (trust region via Ceres, residual r_i - R)", kGeometricMinimum),
    circle2_entry<fit_circle_chernov_lesort>(
        "chernov-lesort", MethodFamily::geometric,
        "Chernov & Lesort 2005, JMIV 23:239, sec. 3 (LM in A, D, theta; exact distance)",
        kGeometricMinimum),
    circle2_entry<fit_circle_thomas>("thomas", MethodFamily::algebraic,
                                     "Thomas & Chan 1989, CVGIP 45:362 (power sums, centred)",
                                     kNotGeometricMinimum),
    circle2_entry<fit_circle_taubin>("taubin", MethodFamily::algebraic,
                                     "Taubin 1991, IEEE PAMI 13:1115 (TaubinSVD)",
                                     kNotGeometricMinimum),
    // Named variants (options other than the defaults), tested and compared like the others.
    circle2_entry<fit_circle_landau>(
        "landau:accelerated", MethodFamily::iterative,
        "Landau 1987 with SQUAREM (Varadhan & Roland 2008, Scand. J. Stat. 35:335, S3)",
        kGeometricMinimum, {.accelerated = true}),
    circle2_entry<fit_circle_lm>("lm:kasa-start", MethodFamily::geometric,
                                 "Chernov & Lesort 2005, JMIV 23:239, started from Kasa instead "
                                 "of Hyper",
                                 kGeometricMinimum, {.start = Circle2Start::kasa}),
    circle2_entry<fit_circle_trust_region>(
        "trust-region:dogleg", MethodFamily::geometric,
        "Powell 1970 dogleg trust region (Ceres DOGLEG), residual r_i - R", kGeometricMinimum,
        {.strategy = Circle2TrustRegionOptions::Strategy::dogleg}),
};

// The built-in plane fitters (one line each, like kCircle2Methods).
const std::array kPlaneMethods{
    plane_entry<fit_plane_svd>(
        "svd", MethodFamily::algebraic,
        "Shakarji 1998, J. Res. NIST 103:633, sec. 3.1; dissertation sec. 4.3 Step 1"),
    plane_entry<fit_plane_lm>("lm", MethodFamily::geometric,
                              "Marquardt 1963; dissertation sec. 4.2 eqs. 7, 8, 10"),
    plane_entry<fit_plane_tsvd_gn>(
        "tsvd-gn", MethodFamily::geometric,
        "dissertation sec. 4.2 eq. 9 (truncated SVD); Hollerbach & Wampler 1996"),
};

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
  methods.push_back(circle3_entry<fit_circle3_constrained>(
      "constrained", MethodFamily::iterative,
      "dissertation sec. 4.2 Step 2, eq. 11 (sphere residuals, KKT)", kNotGeometricMinimum));
  for (const auto& m : circle2) {
    const Circle2Method* fit2 = &m;
    methods.push_back(
        {"projected:" + std::string(m.name), m.family, std::max(kCircle3MinPoints, m.min_points),
         "dissertation sec. 4.3 Step 2, eq. 12 + " + std::string(m.reference),
         projected([fit2](Points2 p) { return fit2->fit(p); }), m.invariance, m.geometric_minimum,
         fit2, [fit2](std::span<const NamedOption> given) {
           ConfiguredFit<Circle2FitFn> in = detail::configured(*fit2, given);
           return ConfiguredFit<Circle3FitFn>{in.error ? nullptr : projected(std::move(in.fit)),
                                              std::move(in.fields), std::move(in.error)};
         }});
  }
  methods.push_back(circle3_entry<fit_circle3_geometric3d>(
      "geometric3d", MethodFamily::geometric,
      "orthogonal-distance ML circle in space (damped Newton), from projected:hyper",
      kGeometricMinimum));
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

ConfiguredFit<Circle2FitFn> fit_with_options(const Circle2Method& method,
                                             std::span<const NamedOption> given) {
  return detail::configured_named(method, given);
}
ConfiguredFit<PlaneFitFn> fit_with_options(const PlaneMethod& method,
                                           std::span<const NamedOption> given) {
  return detail::configured_named(method, given);
}
ConfiguredFit<Circle3FitFn> fit_with_options(const Circle3Method& method,
                                             std::span<const NamedOption> given) {
  return detail::configured_named(method, given);
}

std::vector<Circle3Method> MethodSet::circle3() const {
  std::vector<Circle3Method> methods = make_circle3_methods(circle2);
  methods.insert(methods.end(), extra_circle3.begin(), extra_circle3.end());
  return methods;
}

}  // namespace arcid
