// Stopping and acceptance rules shared by the iterative fits (internal). The plane iterates live
// in normalized coordinates with ‖(A,B,C,D)‖ = O(1), so absolute thresholds are relative to the
// data's spread.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "arcid/core/status.hpp"

namespace arcid::detail {

// A step shorter than this (relative to ‖p‖) changes the plane by ~1e-12 of the spread, a
// thousand ulps: the iterate is converged to the accuracy the data's rounding allows.
inline constexpr double kPlaneStepTolerance = 1e-12;
// Σ d_i² below this (normalized units) means an rms distance under ~1e-15 of the spread per
// point: the points are coplanar to rounding and the current plane interpolates them.
inline constexpr double kPlaneExactCost = 1e-28;

// Relative rounding of Σ d_i² itself (a sum of m squares: ~m·ε, with a margin). Near the minimum a
// step of δ changes the cost by only ~σ²δ², below this noise once δ ≲ √ε: comparing costs can
// then not tell a better iterate from a worse one, so a step is accepted unless it raises the cost
// by more than this, and termination is decided by the gradient or the step, which are accurate.
inline constexpr double kCostRounding = 1e-13;

inline bool acceptable_cost(double trial, double current) {
  return trial <= current * (1.0 + kCostRounding);
}

}  // namespace arcid::detail

namespace arcid::detail {

// The summary of a geometric circle fit (2D or 3D) whose iterate ran away towards, or ended no
// better than, the best straight line: there is no finite circle to report.
inline FitSummary runaway_to_line(int iterations) {
  return fit_failure(FitStatus::degenerate_input,
                     "no finite circle: the geometric fit runs away to, or fits worse than, a line",
                     iterations);
}

// Why a damped geometric iteration stopped (lm, chernov-lesort, geometric3d).
enum class IterationStop {
  gradient,    // the shared gradient rule holds
  no_descent,  // no step decreases F in floating point: a minimum to working precision
  cap,         // max_iterations reached: the last iterate, status max_iterations
};

// The summary of a fit that stopped so, in the same words for every fit.
inline FitSummary stop_summary(IterationStop stop, int iterations, double cost) {
  switch (stop) {
    case IterationStop::gradient:
      return fit_success("converged (gradient)", iterations, cost);
    case IterationStop::no_descent:
      return fit_success("converged (no step decreases F in floating point)", iterations, cost);
    case IterationStop::cap:
      break;
  }
  return fit_success("iteration limit reached", iterations, cost, FitStatus::max_iterations);
}

// A Levenberg–Marquardt λ schedule: after a rejected step λ ×10, after an accepted one λ ×`shrink`
// (kept at least `min_lambda`, so a long run of accepted steps cannot underflow λ to 0, where ×10
// would never grow it); no step is tried beyond `max_lambda`.
struct LmSchedule {
  double shrink;
  double min_lambda;
  double max_lambda;
};

// Chernov's, for the geometric circle fits (lm, chernov-lesort), whose normal matrix JᵀJ/n has
// O(1) entries in normalized coordinates: ×0.04 after an accepted step. Beyond λ = 1e16,
// (JᵀJ/n + λI)⁻¹ ≈ I/λ and the step is a gradient step too short to change F; below 1e-20, ε² of
// the O(1) entries, λ is no damping at all.
inline constexpr LmSchedule kCircleLmSchedule{0.04, 1e-20, 1e16};

// Marquardt's, for the plane fit (‖(A,B,C,D)‖ = 1, scaled Jacobian columns): ×0.1 after an
// accepted step. Once λ exceeds 1e12 the step is a gradient step shorter than 1e-12 of the
// gradient's scale: no decrease is possible above rounding, the iterate is the minimum to working
// precision.
inline constexpr LmSchedule kPlaneLmSchedule{0.1, 1e-12, 1e12};

// The damping of one LM run under a schedule (the same loop for every LM fit of the library).
class LmDamping {
 public:
  // A user's λ ≤ 0 (or NaN) would stay 0 under the ×10 retries: it starts at the floor instead.
  explicit LmDamping(double initial_lambda, LmSchedule schedule = kCircleLmSchedule)
      : schedule_(schedule),
        lambda_(initial_lambda > schedule.min_lambda ? initial_lambda : schedule.min_lambda) {}

  // What one trial step at a given λ achieved.
  enum class Trial {
    accepted,      // F decreased: the step was taken
    rejected,      // F did not decrease: try a larger λ
    unresolvable,  // F cannot judge the step, nor the gradient accept it: no larger λ helps
  };

  // One iteration: `trial(λ)` for λ, 10λ, … up to max_lambda until one is accepted. Returns
  // false when none is: no step decreases F in floating point, the iterate is a minimum to
  // rounding. Stopping at the first unresolvable trial instead of climbing to max_lambda saves
  // up to ~20 passes over the points at the end of every fit whose gradient test is out of
  // reach, and changes nothing else: a larger λ only shortens the step further.
  template <typename TrialStep>
  bool iterate(TrialStep&& trial) {
    for (; lambda_ <= schedule_.max_lambda; lambda_ *= 10.0) {
      const Trial t = trial(lambda_);
      if (t == Trial::unresolvable) return false;
      if (t == Trial::accepted) {
        lambda_ = std::max(lambda_ * schedule_.shrink, schedule_.min_lambda);
        return true;
      }
    }
    return false;
  }

 private:
  LmSchedule schedule_;
  double lambda_;
};

// The smallest change of F = Σ g_i² (n terms) that comparing two values of F can resolve: the
// rounding of the two sums, whose partial sums differ and round apart like a random walk
// (~ε·√n·F), plus the independent rounding of each residual g_i (a few ulps of the radius scale
// `scale`; ~ε·scale·√F), with a margin of 2.
inline double cost_difference_rounding(double cost, double n, double scale) {
  return 2.0 * std::numeric_limits<double>::epsilon() *
         (std::sqrt(n) * cost + scale * std::sqrt(cost));
}

// Acceptance of a trial step of the geometric LM fits. F decreased: accepted. Otherwise, when
// the step's predicted decrease (from the model F + n(2∇·δ + δᵀ(JᵀJ/n)δ)) is below
// cost_difference_rounding, F cannot judge the step: it is accepted when F did not rise beyond
// that rounding and the gradient, which has no such cancellation, shrank; if not, no step can
// decrease F at this rounding level (unresolvable). A resolvable rejected step means a larger λ.
inline LmDamping::Trial judge_lm_trial(double trial_cost, double cost, double predicted_decrease,
                                       double trial_gradient, double gradient, double n,
                                       double scale) {
  if (trial_cost < cost) return LmDamping::Trial::accepted;
  const double rounding = cost_difference_rounding(cost, n, scale);
  if (predicted_decrease > rounding) return LmDamping::Trial::rejected;
  return trial_cost <= cost + rounding && trial_gradient < gradient
             ? LmDamping::Trial::accepted
             : LmDamping::Trial::unresolvable;
}

}  // namespace arcid::detail
