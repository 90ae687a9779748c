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
  return detail::run_plane_fit(points, options, [&options](const detail::NormalizedPoints& q) {
    const detail::PlaneIterate start = detail::start_plane_iteration(q);
    Eigen::Vector4d p = start.abcd;
    double cost = start.cost;
    bool converged = start.converged;
    int iterations = 0;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      // One pass: J = Q R and Qᵀd. J diag(h) = Q (R diag(h)) = (Q U_R) Σ Vᵀ, so σ_j and v_j are
      // those of R diag(h), u_jᵀd = (U_R)_jᵀ Qᵀd, and h (1/column norms) is read off R.
      const auto [r, qtd] = detail::plane_qr(q, p);
      const Eigen::Vector4d h = detail::plane_column_scales(r.colwise().squaredNorm().transpose(),
                                                            options.column_scaling);
      const Eigen::JacobiSVD<Eigen::Matrix4d> svd(r * h.asDiagonal(),
                                                  Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Eigen::Vector4d& s = svd.singularValues();
      // Eq. 9 with 1/σ_j := 0 below the threshold; Δf = −d.
      Eigen::Vector4d scaled_step = Eigen::Vector4d::Zero();
      for (Eigen::Index j = 0; j < s.size(); ++j) {
        if (!(s[j] > options.relative_threshold * s[0])) continue;
        scaled_step -= (svd.matrixU().col(j).dot(qtd) / s[j]) * svd.matrixV().col(j);
      }
      const Eigen::Vector4d step = h.asDiagonal() * scaled_step;
      double t = 1.0;
      bool descended = false;
      for (int halving = 0; halving <= kMaxHalvings; ++halving, t *= 0.5) {
        const Eigen::Vector4d trial = p + t * step;
        const double cost_trial = detail::plane_cost(q, trial);
        if (std::isfinite(cost_trial) && detail::acceptable_cost(cost_trial, cost)) {
          descended = true;
          p = trial;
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
