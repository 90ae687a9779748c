#include "arcid/fitters/registry.hpp"

#include <array>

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

namespace arcid {
namespace {

// Adapts fit_circle_<name>(points, options = {}) to the registry's plain function pointer.
template <auto Fit>
Circle2Fit with_defaults(Points2 points) {
  return Fit(points, {});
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
    Circle2Method{"hyper", MethodFamily::algebraic, 3,
                  "Al-Sharadqah & Chernov 2009, EJS 3:886, sec. 7 (HyperSVD)",
                  &with_defaults<fit_circle_hyper>, kFullyInvariant},
    Circle2Method{"kasa", MethodFamily::algebraic, 3, "Kasa 1976, IEEE TIM 25:8, eq. 4",
                  &with_defaults<fit_circle_kasa>, kFullyInvariant},
    Circle2Method{"karimaki", MethodFamily::algebraic, 3,
                  "Karimaki 1991, NIM A305:187 (closed form, error matrix, correction)",
                  &with_defaults<fit_circle_karimaki>, kFullyInvariant},
    Circle2Method{"landau", MethodFamily::iterative, 3,
                  "Landau 1987, CVGIP 38:317 (fixed-point iteration)",
                  &with_defaults<fit_circle_landau>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"pratt", MethodFamily::algebraic, 3,
                  "Pratt 1987, SIGGRAPH 21(4):145 (B^2+C^2-4AD=1, PrattSVD)",
                  &with_defaults<fit_circle_pratt>, kFullyInvariant},
    Circle2Method{"riemann", MethodFamily::algebraic, 3,
                  "Lillekjendlie 1997, CVIU 67:311 (Riemann sphere plane fit)",
                  &with_defaults<fit_circle_riemann>, kFullyInvariant},
    Circle2Method{"lm", MethodFamily::geometric, 3,
                  "Chernov & Lesort 2005, JMIV 23:239 (Levenberg-Marquardt, full a,b,R)",
                  &with_defaults<fit_circle_lm>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"trust-region", MethodFamily::geometric, 3,
                  "More 1978, LNM 630:105 (trust region via Ceres, residual r_i - R)",
                  &with_defaults<fit_circle_trust_region>, kFullyInvariant, kGeometricMinimum},
    Circle2Method{"thomas", MethodFamily::algebraic, 3,
                  "Thomas & Chan 1989, CVGIP 45:362 (power sums, centred)",
                  &with_defaults<fit_circle_thomas>, kFullyInvariant},
    Circle2Method{"taubin", MethodFamily::algebraic, 3,
                  "Taubin 1991, IEEE PAMI 13:1115 (TaubinSVD)", &with_defaults<fit_circle_taubin>,
                  kFullyInvariant},
};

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
  for (const auto& m : methods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace arcid
