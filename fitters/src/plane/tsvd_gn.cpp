#include "arcid/fitters/plane/tsvd_gn.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "../iteration.hpp"
#include "arcid/fitters/observability.hpp"
#include "run_plane_fit.hpp"

namespace arcid {
namespace {

// Step-halving safeguard: 20 halvings shorten the step by 1e-6; a Gauss–Newton direction that
// still does not descend then is a rounding-level direction, and the iterate is kept.
constexpr int kMaxHalvings = 20;

}  // namespace

PlaneFit fit_plane_tsvd_gn(Points3 points, const PlaneTsvdGnOptions& options) {
  return detail::run_plane_fit(points, options, [&options](const detail::NormalizedCloud& cloud) {
    const Eigen::Matrix3Xd& q = cloud.points;
    auto [p, d, cost, converged] = detail::start_plane_iteration(q);
    int iterations = 0;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      const auto [J, h] = detail::scaled_plane_jacobian(q, p, options.column_scaling);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J * h.asDiagonal(),
                                                  Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd& s = svd.singularValues();
      // Eq. 9 with 1/σ_j := 0 below the threshold; Δf = −d.
      Eigen::Vector4d scaled_step = Eigen::Vector4d::Zero();
      for (Eigen::Index j = 0; j < s.size(); ++j) {
        if (!(s[j] > options.relative_threshold * s[0])) continue;
        scaled_step -= (svd.matrixU().col(j).dot(d) / s[j]) * svd.matrixV().col(j);
      }
      const Eigen::Vector4d step = h.asDiagonal() * scaled_step;
      double t = 1.0;
      bool descended = false;
      for (int halving = 0; halving <= kMaxHalvings; ++halving, t *= 0.5) {
        const Eigen::Vector4d trial = p + t * step;
        const Eigen::VectorXd d_trial = detail::plane_distances(q, trial);
        const double cost_trial = d_trial.squaredNorm();
        if (std::isfinite(cost_trial) && detail::acceptable_cost(cost_trial, cost)) {
          descended = true;
          p = trial;
          d = d_trial;
          cost = cost_trial;
          break;
        }
      }
      converged = !descended || t * step.norm() <= detail::kPlaneStepTolerance * p.norm() ||
                  cost <= detail::kPlaneExactCost;
    }
    return detail::finish_iterative_plane(
        q, p, converged, "converged (Gauss-Newton, truncated SVD)", iterations, cost,
        {.column_scaling = options.column_scaling,
         .relative_rank_tolerance = options.relative_threshold});
  });
}

}  // namespace arcid
