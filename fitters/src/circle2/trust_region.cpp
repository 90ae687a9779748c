#include "arcid/fitters/circle2/trust_region.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "../iteration.hpp"
#include "algebraic_svd.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"
#include "geometric.hpp"
#include "start.hpp"

namespace arcid {
namespace {

// The n residuals r_i − R (on normalized points, θ = (a, b, R)) handed to Ceres compressed to
// four: with [J r] = Q·T (Householder QR, T upper triangular 4×4, streamed in stack blocks as
// for the algebraic SVD fits), the residuals ρ = T(:, 3) and Jacobian T(:, 0:2) give Ceres the
// same cost ‖ρ‖² = ‖r‖², gradient Jᵀr and Gauss–Newton matrix JᵀJ at every θ — everything its
// trust-region step, its model and its Jacobi scaling use — so the iteration is the n-residual
// one, while Ceres' per-residual work (validity checks, column scaling, its dense QR of an n×3
// Jacobian) shrinks to 4 rows. QR rather than normal equations keeps the cost exact to rounding
// (ρ₄ is the norm of r's part outside J's range, not a difference of sums).
class CompressedGeometricResiduals final : public ceres::CostFunction {
 public:
  explicit CompressedGeometricResiduals(const Eigen::Matrix2Xd& points) : points_(points) {
    set_num_residuals(4);
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double a = parameters[0][0], b = parameters[0][1], R = parameters[0][2];
    const Eigen::Index n = points_.cols();
    Eigen::Matrix4d T = Eigen::Matrix4d::Zero();
    detail::RowBlock4 B;
    for (Eigen::Index start = 0; start < n; start += detail::kAlgebraicBlockRows) {
      const Eigen::Index m = std::min<Eigen::Index>(detail::kAlgebraicBlockRows, n - start);
      for (Eigen::Index k = 0; k < m; ++k) {
        const double du = points_(0, start + k) - a, dv = points_(1, start + k) - b;
        const double r = std::sqrt(du * du + dv * dv);
        // A point at the centre has no direction: the subgradient 0 (as in geometric_pass).
        B(k, 0) = r > 0.0 ? -du / r : 0.0;
        B(k, 1) = r > 0.0 ? -dv / r : 0.0;
        B(k, 2) = -1.0;
        B(k, 3) = r - R;
      }
      detail::absorb_block(T, B, m);
    }
    for (int i = 0; i < 4; ++i) residuals[i] = T(i, 3);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 3; ++j) jacobians[0][3 * i + j] = T(i, j);  // row-major 4×3
      }
    }
    return true;
  }

 private:
  const Eigen::Matrix2Xd& points_;
};

}  // namespace

Circle2Fit fit_circle_trust_region(Points2 points, const Circle2TrustRegionOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit = detail::start_circle(p, norm, options.start);
    if (!fit.summary.output_written) return fit;
    const Eigen::Matrix2Xd q = norm.apply(p);
    double theta[3] = {fit.circle.center.x(), fit.circle.center.y(), fit.circle.radius};

    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    problem.AddResidualBlock(new CompressedGeometricResiduals(q), nullptr, theta);
    problem.SetParameterLowerBound(theta, 2, 0.0);  // R ≤ 0 is never a circle

    ceres::Solver::Options solver;
    solver.trust_region_strategy_type =
        options.strategy == Circle2TrustRegionOptions::Strategy::dogleg
            ? ceres::DOGLEG
            : ceres::LEVENBERG_MARQUARDT;
    solver.linear_solver_type = ceres::DENSE_QR;
    // Ceres tests max_j |g_j| with g = Jᵀr of ½Σr², i.e. n times our per-point gradient.
    const double n = static_cast<double>(q.cols());
    solver.gradient_tolerance = options.gradient_tolerance * std::max(1.0, theta[2]) * n;
    solver.function_tolerance = 0.0;
    solver.parameter_tolerance = 0.0;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;
    solver.num_threads = 1;
    solver.max_num_iterations = options.max_iterations;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    const int iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;

    const Eigen::Vector3d abR(theta[0], theta[1], theta[2]);
    if (!abR.allFinite() || summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "Ceres failed", iterations);
      return fit;
    }
    const double cost = 2.0 * summary.final_cost;  // Ceres' cost is ½Σr²
    if (detail::runaway_circle(abR) || detail::no_better_than_line(p, norm, cost)) {
      fit.summary = detail::runaway_to_line(iterations);
      return fit;
    }
    fit.circle = {abR.head<2>(), abR[2]};
    if (summary.termination_type == ceres::NO_CONVERGENCE) {
      fit.summary = fit_success("Ceres: iteration limit reached", iterations, cost,
                                FitStatus::max_iterations);
    } else {
      // Even with the function tolerance at its minimum, 0, Ceres stops when a trial step leaves
      // the cost exactly unchanged. F = Σ(r_i − R)² cannot resolve parameter changes below
      // ~σ·√(ε/λ_min) (σ the rms residual, λ_min the flattest curvature of F/2n), so near the
      // minimum this can happen before the gradient test is met; the result is then that close
      // to the minimum instead. The message says which rule stopped it.
      const detail::GeometricPass pass = detail::geometric_pass(p, norm, abR);
      fit.summary =
          detail::gradient_converged(pass.jtg, abR[2], options.gradient_tolerance)
              ? fit_success("converged (gradient)", iterations, cost)
              : fit_success("converged (cost unchanged in floating point)", iterations, cost);
    }
    return fit;
  });
}

}  // namespace arcid
