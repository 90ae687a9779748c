#include "arcid/fitters/circle2/lm.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "arcid/fitters/circle2/run_fit.hpp"
#include "geometric.hpp"
#include "start.hpp"

namespace arcid {

Circle2Fit fit_circle_lm(Points2 points, const Circle2LmOptions& options) {
  return detail::run_circle2_fit(points, options, 3, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit = detail::start_circle(p, norm, options.start);
    if (!fit.summary.output_written) return fit;
    Eigen::Vector3d theta(fit.circle.center.x(), fit.circle.center.y(), fit.circle.radius);
    detail::GeometricPass pass = detail::geometric_pass(p, norm, theta);
    // λ beyond which (JᵀJ/n + λI)⁻¹ ≈ I/λ and the step is a gradient step too short to change F
    // in floating point: the iterate is a minimum to rounding.
    constexpr double kMaxLambda = 1e16;
    // λ below ε² of JᵀJ/n's O(1) entries is no damping at all in floating point. The floor keeps
    // a long run of accepted steps (×0.004 each: 0.01·0.004^134 underflows) from reaching λ = 0,
    // where the ×10 retries after a rejected step would never end.
    constexpr double kMinLambda = 1e-20;
    // A user's λ ≤ 0 (or NaN) would stay 0 under the ×10 retries: start at the floor instead.
    double lambda = options.initial_lambda > kMinLambda ? options.initial_lambda : kMinLambda;
    int iterations = 0;
    const auto result = [&](std::string_view message, FitStatus status) {
      if (detail::no_better_than_line(p, norm, pass.cost)) {
        fit.summary = fit_failure(
            FitStatus::degenerate_input,
            "no finite circle: the geometric fit runs away to, or fits worse than, a line",
            iterations);
        return fit;
      }
      fit.circle = {theta.head<2>(), theta[2]};
      fit.summary = fit_success(message, iterations, pass.cost, status);
      return fit;
    };
    while (!detail::gradient_converged(pass.jtg, theta[2], options.gradient_tolerance)) {
      if (iterations == options.max_iterations) {
        return result("iteration cap reached", FitStatus::max_iterations);
      }
      ++iterations;
      bool accepted = false;
      for (; lambda <= kMaxLambda && !accepted; lambda *= 10.0) {
        Eigen::Matrix3d A = pass.jtj;
        A.diagonal().array() += lambda;
        const Eigen::Vector3d trial = theta + A.llt().solve(-pass.jtg);
        if (!(trial[2] > 0.0)) continue;
        const detail::GeometricPass trial_pass = detail::geometric_pass(p, norm, trial);
        if (trial_pass.cost < pass.cost) {
          theta = trial;
          pass = trial_pass;
          accepted = true;
        }
      }
      if (!accepted)
        return result("converged (no step decreases F in floating point)", FitStatus::ok);
      lambda = std::max(lambda * 0.004, kMinLambda);  // undo the loop's last ×10, then ×0.04
      if (detail::runaway_circle(theta)) {
        fit.summary = fit_failure(
            FitStatus::degenerate_input,
            "no finite circle: the geometric fit runs away to, or fits worse than, a line",
            iterations);
        return fit;
      }
    }
    return result("converged (gradient)", FitStatus::ok);
  });
}

}  // namespace arcid
