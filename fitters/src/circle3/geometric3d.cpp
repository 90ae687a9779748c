#include "arcid/fitters/circle3/geometric3d.hpp"

#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../iteration.hpp"
#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle3/projected.hpp"
#include "run_circle3_fit.hpp"

namespace arcid {
namespace {

// Residuals (h, ρ − R) of one normalized point; parameters c (3), n (3, unit), R (1).
class CircleDistance final : public ceres::SizedCostFunction<2, 3, 3, 1> {
 public:
  explicit CircleDistance(const Eigen::Vector3d& point) : point_(point) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> c(parameters[0]);
    const Eigen::Map<const Eigen::Vector3d> n(parameters[1]);
    const double r = parameters[2][0];
    const Eigen::Vector3d w = point_ - c;
    const double h = n.dot(w);
    const Eigen::Vector3d radial = w - h * n;
    const double rho = radial.norm();
    residuals[0] = h;
    residuals[1] = rho - r;
    if (jacobians == nullptr) return true;
    // A point on the axis (ρ = 0) has no radial direction: the ρ derivatives are taken as 0
    // there (a measure-zero event for measured data; the h row still constrains the fit).
    const Eigen::Vector3d u = rho > 0.0 ? Eigen::Vector3d(radial / rho) : Eigen::Vector3d::Zero();
    if (jacobians[0] != nullptr) {  // ∂/∂c (row-major 2×3)
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> J(jacobians[0]);
      J.row(0) = -n.transpose();
      J.row(1) = -u.transpose();  // ∂ρ/∂c = −(I − n nᵀ)ᵀu = −u, as u ⊥ n
    }
    if (jacobians[1] != nullptr) {  // ∂/∂n in the ambient space; the manifold projects it
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> J(jacobians[1]);
      J.row(0) = w.transpose();
      J.row(1) = -h * u.transpose();  // ∂ρ/∂n = −(h I + n wᵀ)ᵀu = −h u, as u ⊥ n
    }
    if (jacobians[2] != nullptr) {
      jacobians[2][0] = 0.0;
      jacobians[2][1] = -1.0;
    }
    return true;
  }

 private:
  Eigen::Vector3d point_;
};

// Stopping tolerances on normalized data (all quantities O(1)): relative cost change 1e-15 and a
// max-norm gradient 1e-14 are at the rounding level of a sum of O(n) unit-size squares, so the
// minimum is located as well as doubles allow; the parameter tolerance likewise.
constexpr double kFunctionTolerance = 1e-15;
constexpr double kGradientTolerance = 1e-14;
constexpr double kParameterTolerance = 1e-14;

// Σ dist² of the normalized points (centroid 0) to their best straight line in space: the scatter
// Σ q qᵀ minus its largest eigenvalue.
double best_line_cost(const Eigen::Matrix3Xd& q) {
  const Eigen::Matrix3d scatter = q * q.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[0] + eig.eigenvalues()[1];
}

Circle2Fit chernov_lesort_start(Points2 points) { return fit_circle_chernov_lesort(points); }

struct Solution {
  Eigen::Vector3d c, n;
  double r = 0;
  ceres::Solver::Summary summary;
  [[nodiscard]] double cost() const { return 2.0 * summary.final_cost; }  // Ceres: ½Σr²
  [[nodiscard]] bool usable() const {
    return summary.IsSolutionUsable() && summary.termination_type != ceres::FAILURE;
  }
};

}  // namespace

Circle3Fit fit_circle3_geometric3d(Points3 points, const Circle3Geometric3dOptions& options) {
  return detail::run_circle3_fit(points, options, [&options](const detail::Circle3KernelInput& in) {
    Circle3Fit fit;
    const Normalization3& norm = in.normalization;
    const Eigen::Matrix3Xd q = norm.apply(in.points);
    // The start is projected:<start> with the same plane method (which refits the plane:
    // deterministic, and cheap next to the iteration).
    const auto solve = [&](const Circle2FitFn& start_fit, Solution& s) -> FitSummary {
      const Circle3Fit start =
          fit_circle3_projected(in.points, start_fit, {.plane_fit = options.plane_fit});
      if (!start.summary.output_written) return start.summary;
      s.c = (start.circle.center - norm.centroid) / norm.scale;
      s.n = start.circle.normal.normalized();
      s.r = start.circle.radius / norm.scale;
      ceres::Problem problem;
      for (Eigen::Index i = 0; i < q.cols(); ++i) {
        problem.AddResidualBlock(new CircleDistance(q.col(i)), nullptr, s.c.data(), s.n.data(),
                                 &s.r);
      }
      problem.SetManifold(s.n.data(), new ceres::SphereManifold<3>());
      ceres::Solver::Options solver;
      solver.linear_solver_type = ceres::DENSE_QR;
      solver.max_num_iterations = options.max_iterations;
      solver.function_tolerance = kFunctionTolerance;
      solver.gradient_tolerance = kGradientTolerance;
      solver.parameter_tolerance = kParameterTolerance;
      solver.logging_type = ceres::SILENT;
      solver.minimizer_progress_to_stdout = false;
      solver.num_threads = 1;
      ceres::Solve(solver, &problem, &s.summary);
      return start.summary;
    };
    Solution best;
    const FitSummary start = solve(options.start, best);
    if (!start.output_written) {
      fit.summary = start;
      return fit;
    }
    // As in 2D (circle2/geometric.hpp, no_better_than_line): from a start on the wrong side
    // of a flat sample (Chernov's W example) the iteration runs away towards the best line,
    // with F decreasing to the line's cost; Ceres then stops on its function tolerance at a
    // huge circle. A result no better than the line is retried once from the Chernov–Lesort
    // fit in the plane, which reaches the other side; if that is no better either, the
    // points are line-like and no finite circle is reported.
    const double line_cost = best_line_cost(q);
    const auto line_like = [&](const Solution& s) { return !(s.cost() < line_cost); };
    int iterations = std::max(0, static_cast<int>(best.summary.iterations.size()) - 1);
    if (best.usable() && line_like(best)) {
      Solution retry;
      if (solve(&chernov_lesort_start, retry).output_written && retry.usable()) {
        iterations += std::max(0, static_cast<int>(retry.summary.iterations.size()) - 1);
        if (retry.cost() < best.cost()) best = retry;
      }
    }
    if (!best.usable()) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "Ceres failed", iterations);
      return fit;
    }
    if (line_like(best)) {
      fit.summary = detail::runaway_to_line(iterations);
      return fit;
    }
    const Eigen::Vector3d n = best.n.normalized();
    const Eigen::Vector3d center = norm.unapply(best.c);
    fit.plane = canonical_plane(n, n.dot(center));
    fit.circle.center = center;
    fit.circle.normal = fit.plane.normal;
    fit.circle.radius = std::abs(best.r) * norm.scale;
    fit.summary =
        best.summary.termination_type == ceres::CONVERGENCE
            ? fit_success("converged (Ceres LM, orthogonal distances)", iterations, best.cost())
            : fit_success("iteration limit reached", iterations, best.cost(),
                          FitStatus::max_iterations);
    return fit;
  });
}

}  // namespace arcid
