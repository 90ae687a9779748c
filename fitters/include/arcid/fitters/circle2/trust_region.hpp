#pragma once
#include "arcid/fitters/circle2/iteration_options.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2TrustRegionOptions {
  enum class Strategy { levenberg_marquardt, dogleg };  // Ceres' TrustRegionStrategyType
  static constexpr std::array<EnumName<Strategy>, 2> kStrategyNames{{
      {"levenberg_marquardt", Strategy::levenberg_marquardt},
      {"dogleg", Strategy::dogleg},
  }};

  Circle2Start start = Circle2Start::hyper;
  Strategy strategy = Strategy::levenberg_marquardt;
  int max_iterations = 100;  // Ceres iterations (successful + unsuccessful steps)
  // The same gradient rule as Circle2LmOptions::gradient_tolerance (max_j |∂(F/2n)/∂θ_j| ≤
  // tolerance · max(1, R) in normalized coordinates, R of the start); Ceres' function and
  // parameter tolerances, which are step-size rules, are switched off (but Ceres still stops when
  // a step leaves the cost exactly unchanged, which bounds the accuracy at ~σ·√(ε/λ_min) in
  // normalized units, σ the rms residual and λ_min the flattest curvature of F/2n).
  double gradient_tolerance = 1e-12;
  [[nodiscard]] OptionsError validate() const {
    return validate_iteration_options(max_iterations, gradient_tolerance);
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    start_and_stopping_fields(*this, visit);
    visit("strategy", strategy, kStrategyNames);
  }
};

// Trust-region geometric fit with Ceres Solver: minimise F = Σ(r_i − R)², r_i = ‖p_i − (a, b)‖,
// over (a, b, R) with R ≥ 0 (J. J. Moré, "The Levenberg–Marquardt algorithm: implementation and
// theory", Lecture Notes in Math. 630 (1978) 105–116; docs/methods.md §2.7). The residual is the
// geometric r_i − R with its analytic Jacobian (−(p_i − c)/r_i, −1), NOT the Kåsa residual
// R² − ‖p_i − c‖² of Ceres' examples/circle_fit.cc, which would reproduce Kåsa's fit. Ceres'
// termination maps to FitStatus: CONVERGENCE → ok, NO_CONVERGENCE → max_iterations, FAILURE →
// numerical_failure; a circle running away beyond detail::kMaxNormalizedRadius is
// degenerate_input. Needs 3 points.
Circle2Fit fit_circle_trust_region(Points2 points, const Circle2TrustRegionOptions& options = {});

}  // namespace arcid
