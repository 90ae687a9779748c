#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

struct AxisBclsOptions {
  // The iteration contracts linearly, by a factor that nears 1 on very short noisy arcs
  // (hundreds of iterations at 30° and σ = 1% of the radius); 1000 covers those.
  int max_iterations = 1000;
  // Stop when ‖c_{i+1} − c_i‖ ≤ tolerance (normalized units, i.e. relative to the motion's rms
  // size): a norm, so a step of either sign counts, unlike signed per-component tests.
  double tolerance = 1e-12;
  // max_iterations ≥ 1; tolerance ≥ 0 and not NaN (0: stop only on a zero step; +∞: one
  // compensation step).
  [[nodiscard]] OptionsError validate() const {
    if (const OptionsError bad = check_iteration_cap(max_iterations)) return bad;
    if (!(tolerance >= 0.0)) return "tolerance must be non-negative, not NaN";
    return std::nullopt;
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
    visit("tolerance", tolerance);
  }
};

// Halvorsen 2003, J Biomech 36:999, eqs. 30, 37, 38, 40: bias-compensated gl. From the gl
// centre ĉ iterate: w = v − ĉ, ū_m² = mean ‖w‖², σ̂_m² = Σ_k (‖w‖² − ū_m²)² / (4 N_m ū_m²),
// σ̂² = mean_m σ̂_m², Δb = 2 σ̂² Σ_m (v̄_m − ĉ), ĉ ← A⁺(b − Δb) with gl's hinge pseudo-inverse.
// E[A] and E[b] carry 2Mσ²I and 2σ²Σ v̄_m under i.i.d. isotropic noise; this removes the
// first-order bias of the centre. A's eigenvectors do not change by a multiple of I, so the
// direction is gl's. Diagnostics: hinge_index, noise_sigma (σ̂, input unit), iterations.
// max_iterations status if the tolerance is not met; invalid_options (input unread) when
// options.validate() fails.
AxisFit fit_axis_bcls(const AxisInput& input, const AxisBclsOptions& options = {});

}  // namespace arcid
