#include "arcid/fitters/circle2/lm.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "../iteration.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"
#include "geometric.hpp"
#include "start.hpp"

namespace arcid {

Circle2Fit fit_circle_lm(Points2 points, const Circle2LmOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit = detail::start_circle(p, norm, options.start);
    if (!fit.summary.output_written) return fit;
    Eigen::Vector3d theta(fit.circle.center.x(), fit.circle.center.y(), fit.circle.radius);
    detail::GeometricPass pass = detail::geometric_pass(p, norm, theta);
    const double n = static_cast<double>(p.cols());
    detail::LmDamping damping(options.initial_lambda);
    int iterations = 0;
    const auto result = [&](detail::IterationStop stop) {
      if (detail::no_better_than_line(p, norm, pass.cost)) {
        fit.summary = detail::runaway_to_line(iterations);
        return fit;
      }
      fit.circle = {theta.head<2>(), theta[2]};
      fit.summary = detail::stop_summary(stop, iterations, pass.cost);
      return fit;
    };
    using Trial = detail::LmDamping::Trial;
    const auto trial_step = [&](double lambda) {
      Eigen::Matrix3d A = pass.jtj;
      A.diagonal().array() += lambda;
      const Eigen::Vector3d step = A.llt().solve(-pass.jtg);
      const Eigen::Vector3d trial = theta + step;
      if (!(trial[2] > 0.0)) return Trial::rejected;
      const detail::GeometricPass trial_pass = detail::geometric_pass(p, norm, trial);
      const double predicted = -n * (2.0 * pass.jtg.dot(step) + step.dot(pass.jtj * step));
      const Trial verdict = detail::judge_lm_trial(
          trial_pass.cost, pass.cost, predicted, trial_pass.jtg.cwiseAbs().maxCoeff(),
          pass.jtg.cwiseAbs().maxCoeff(), n, std::max(1.0, theta[2]));
      if (verdict == Trial::accepted) {
        theta = trial;
        pass = trial_pass;
      }
      return verdict;
    };
    while (!detail::gradient_converged(pass.jtg, theta[2], options.gradient_tolerance)) {
      if (iterations == options.max_iterations) {
        return result(detail::IterationStop::cap);
      }
      ++iterations;
      if (!damping.iterate(trial_step)) {
        return result(detail::IterationStop::no_descent);
      }
      if (detail::runaway_circle(theta)) {
        fit.summary = detail::runaway_to_line(iterations);
        return fit;
      }
    }
    return result(detail::IterationStop::gradient);
  });
}

}  // namespace arcid
