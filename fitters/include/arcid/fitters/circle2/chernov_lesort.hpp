#pragma once
#include "arcid/fitters/circle2/iteration_options.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2ChernovLesortOptions {
  Circle2Start start = Circle2Start::hyper;
  // Outer iterations (accepted or finally rejected steps); hitting it gives max_iterations with
  // the last iterate. Slower than plain LM (Chernov & Lesort 2005, §6): on an arc it takes about
  // as many steps, but crossing from one side of a flat sample to the other (the W example) takes
  // a few dozen.
  int max_iterations = 500;
  // The shared geometric stopping rule (Circle2LmOptions::gradient_tolerance): converged when
  // max_j |∂(F/2n)/∂θ_j| ≤ gradient_tolerance · max(1, R) with θ = (a, b, R) in normalized
  // coordinates, evaluated at the circle the current (A, D, ϑ) describes. The same rule as lm,
  // trust-region and landau, so all four agree to the same accuracy.
  double gradient_tolerance = 1e-12;
  // Damping λ of (JᵀJ/n + λI)Δ = −Jᵀd/n; ×10 after a rejected step, ×0.04 after an accepted one
  // (as in lm), never below 1e-20. In normalized coordinates A, D and ϑ are all O(1) near the
  // data, so λI is balanced.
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

// Chernov–Lesort geometric fit: minimise F = Σd_i² over the algebraic circle
// A·z + B·x + C·y + D = 0, z = x² + y², parametrised by (A, D, ϑ) with
//   B = √(1 + 4AD)·cos ϑ,  C = √(1 + 4AD)·sin ϑ   (so B² + C² − 4AD = 1, Pratt's normalisation),
// and the exact signed distance
//   d_i = 2P_i / (1 + √(1 + 4A·P_i)),  P_i = A·z_i + B·x_i + C·y_i + D
// (N. Chernov, C. Lesort, "Least squares fitting of circles", J. Math. Imaging Vision 23 (2005)
// 239–252, §3 (arXiv cs/0301001); docs/methods.md §2.11). |d_i| is the distance to the circle with
// centre −(B, C)/2A and radius 1/(2|A|); at A = 0 it is the distance to the line Bx + Cy + D = 0,
// so lines are interior points of the parameter space and a step can cross from a circle on one
// side of a flat sample to the other (Chernov's W example) instead of running away to infinity.
// Levenberg–Marquardt on (A, D, ϑ) in normalized coordinates, from the chosen algebraic start;
// steps with 1 + 4AD ≤ 0 or no decrease of F are rejected. When the descent ends at a stationary
// point no better than the total-least-squares line (a poor local minimum, or a saddle that
// symmetric data hold the iterates on: docs/methods.md §2.12), it is restarted once from that line
// (A = 0). A result at or beyond a line (|A| → 0, or F not below the line's) is degenerate_input,
// never ok. Needs 3 points.
Circle2Fit fit_circle_chernov_lesort(Points2 points,
                                     const Circle2ChernovLesortOptions& options = {});

}  // namespace arcid
