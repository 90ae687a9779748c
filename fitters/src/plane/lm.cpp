#include "arcid/fitters/plane/lm.hpp"

#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "../iteration.hpp"
#include "arcid/fitters/observability.hpp"
#include "run_plane_fit.hpp"

namespace arcid {
namespace {

// Marquardt's start; the schedule is detail::kPlaneLmSchedule.
constexpr double kInitialLambda = 1e-3;
// ‖Jᵀd‖ ≤ 1e-13·‖J‖·‖d‖: the residual's component in the range of J is at the rounding level of
// forming Jᵀd (≈ 1e-16·√m relative) times a margin; the plane is then located to ~κ·1e-13.
constexpr double kGradientCosine = 1e-13;
// Each d_i is computed with an error of a few ulps of max|q| (‖(A,B,C,D)‖ = 1): 16ε.
constexpr double kResidualRounding = 16.0 * std::numeric_limits<double>::epsilon();

}  // namespace

PlaneFit fit_plane_lm(Points3 points, const PlaneLmOptions& options) {
  return detail::run_plane_fit(points, options, [&options](const detail::NormalizedCloud& cloud) {
    const Eigen::Matrix3Xd& q = cloud.points;
    const double q_max = q.cwiseAbs().maxCoeff();
    auto [p, d, cost, converged] = detail::start_plane_iteration(q);
    detail::LmDamping damping(kInitialLambda, detail::kPlaneLmSchedule);
    using Trial = detail::LmDamping::Trial;
    int iterations = 0;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      const auto [J, h] = detail::scaled_plane_jacobian(q, p, options.column_scaling);
      const Eigen::MatrixXd Js = J * h.asDiagonal();
      // Optimality: the residual is orthogonal to the Jacobian's range (cosine test, free of
      // units), up to the rounding of d itself (floor). A small *step* is no test here: a large
      // λ makes every step small.
      const double floor = kResidualRounding * std::sqrt(static_cast<double>(q.cols())) * q_max;
      if ((Js.transpose() * d).norm() <= Js.norm() * (kGradientCosine * d.norm() + floor)) {
        converged = true;
        break;
      }
      const auto trial_step = [&](double lambda) {
        // Damped step as the least-squares solution of [Js; √λ I] δ = [−d; 0] (QR, no normal
        // equations): (JsᵀJs + λI) is singular along the gauge without the damping.
        Eigen::MatrixXd A(Js.rows() + 4, 4);
        A << Js, std::sqrt(lambda) * Eigen::Matrix4d::Identity();
        Eigen::VectorXd b = Eigen::VectorXd::Zero(Js.rows() + 4);
        b.head(Js.rows()) = -d;
        const Eigen::Vector4d step = h.asDiagonal() * A.colPivHouseholderQr().solve(b);
        Eigen::Vector4d trial = p + step;
        trial /= trial.norm();  // the gauge: d is unchanged by rescaling (A,B,C,D)
        const Eigen::VectorXd d_trial = detail::plane_distances(q, trial);
        const double cost_trial = d_trial.squaredNorm();
        if (!std::isfinite(cost_trial) || !detail::acceptable_cost(cost_trial, cost)) {
          return Trial::rejected;
        }
        converged = cost_trial <= detail::kPlaneExactCost;
        p = trial;
        d = d_trial;
        cost = cost_trial;
        return Trial::accepted;
      };
      if (!damping.iterate(trial_step)) converged = true;  // λ exhausted: no descent above rounding
    }
    return detail::finish_iterative_plane(q, p, converged, "converged (Levenberg-Marquardt)",
                                          iterations, cost,
                                          {.column_scaling = options.column_scaling});
  });
}

}  // namespace arcid
