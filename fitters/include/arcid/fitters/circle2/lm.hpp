#pragma once
#include "arcid/fitters/circle2/iteration_options.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2LmOptions {
  Circle2Start start = Circle2Start::hyper;
  // Outer iterations (accepted or finally rejected steps); hitting it gives max_iterations with
  // the last iterate. From an algebraic start 5–20 are typical (docs/methods.md §2.6).
  int max_iterations = 100;
  // Converged when max_j |∂(F/2n)/∂θ_j| ≤ gradient_tolerance · max(1, R) in normalized
  // coordinates (centroid 0, rms spread 1), θ = (a, b, R). 1e-12 is ~4500 ulps above the
  // rounding floor of the gradient, so it is reachable, and tight enough that fits stopped by it
  // agree to ~1e-9 even on a 60° arc (error ≈ tolerance / smallest eigenvalue of JᵀJ/n).
  double gradient_tolerance = 1e-12;
  // Damping λ of (JᵀJ/n + λI)Δ = −Jᵀg/n; ×10 after a rejected step, ×0.04 after an accepted one
  // (Chernov's CircleFitByLevenbergMarquardtFull), never below 1e-20 (a value ≤ 0 starts there).
  // JᵀJ/n has O(1) entries on normalized data.
  double initial_lambda = 0.01;
  // validate_iteration_options; initial_lambda not +∞ (≤ 0 or NaN start at the floor).
  [[nodiscard]] OptionsError validate() const {
    if (initial_lambda > std::numeric_limits<double>::max()) return "initial_lambda is infinite";
    return validate_iteration_options(max_iterations, gradient_tolerance);
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    start_and_stopping_fields(*this, visit);
    visit("initial_lambda", initial_lambda);
  }
};

// Levenberg–Marquardt geometric fit in the full parameters (a, b, R): minimise
// F = Σ(r_i − R)², r_i = ‖p_i − (a, b)‖ (N. Chernov, C. Lesort, "Least squares fitting of
// circles", J. Math. Imaging Vision 23 (2005) 239–252, §3; docs/methods.md §2.6), with the moment
// form of JᵀJ, so each iteration is one pass over the points. Steps with R ≤ 0 or no decrease of F
// are rejected. Stops on the gradient (Circle2LmOptions::gradient_tolerance), never on the step
// size. A circle that runs away beyond detail::kMaxNormalizedRadius (a nearly straight sample, or a
// start on the wrong side of one) is degenerate_input, never ok. Needs 3 points.
Circle2Fit fit_circle_lm(Points2 points, const Circle2LmOptions& options = {});

}  // namespace arcid
