#pragma once
#include "arcid/fitters/circle2/iteration_options.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2LandauOptions {
  Circle2Start start = Circle2Start::hyper;
  // Passes over the points (fixed-point evaluations). The plain iteration converges linearly
  // with a rate → 1 as the arc shrinks: a 60° arc needs thousands to reach the gradient
  // tolerance below (docs/methods.md §2.3); the accelerated variant needs tens. Checked before each
  // step, and an accelerated step takes up to 5 passes, so it may overshoot by up to 4.
  int max_iterations = 200000;
  // The same gradient rule as the other geometric fits (Circle2LmOptions::gradient_tolerance): stop
  // when max_j |∂(F/2n)/∂c_j| ≤ tolerance · max(1, R) at R = ⟨r_i⟩, in normalized coordinates.
  double gradient_tolerance = 1e-12;
  // SQUAREM extrapolation (R. Varadhan, C. Roland, "Simple and globally convergent methods for
  // accelerating the convergence of any EM algorithm", Scand. J. Statist. 35 (2008) 335–353,
  // scheme S3) of Landau's map T, with a fall back to plain T steps whenever an extrapolated
  // point does not decrease F. It has the same fixed points as T, so the same answer.
  bool accelerated = false;
  [[nodiscard]] OptionsError validate() const {
    return validate_iteration_options(max_iterations, gradient_tolerance);
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    start_and_stopping_fields(*this, visit);
    visit("accelerated", accelerated);
  }
};

// Landau's fixed-point iteration: U. M. Landau, "Estimation of a circular arc center and its
// radius", CVGIP 38 (1987) 317–326: with r_i = ‖p_i − c_k‖,
//   R_k = ⟨r_i⟩,   c_{k+1} = T(c_k) = p̄ − R_k·⟨(p_i − c_k)/r_i⟩
// (docs/methods.md §2.3), the stationarity conditions of F = Σ(r_i − R)² solved for c with the
// current unit vectors. T(c) = c − ∇_c(F/2n) at R = ⟨r⟩: a unit gradient step, so F decreases
// monotonically (Späth 1996) and the gradient that decides convergence is the step itself, tested
// against an absolute tolerance rather than a relative step. A point at the centre (r_i = 0) has
// no direction and contributes 0 to ⟨(p_i − c)/r_i⟩. Needs 3 points.
Circle2Fit fit_circle_landau(Points2 points, const Circle2LandauOptions& options = {});

}  // namespace arcid
