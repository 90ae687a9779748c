#include "arcid/fitters/circle3/constrained.hpp"

#include <Eigen/LU>
#include <cmath>

#include "../iteration.hpp"
#include "run_circle3_fit.hpp"

namespace arcid {
namespace {

// A Gauss–Newton step is accepted unless it raises Σe_i² above rounding; 20 halvings shorten it by
// 1e-6, after which the direction is rounding noise and the iterate is kept.
constexpr int kMaxHalvings = 20;
// In normalized coordinates (centre and radius O(1) for arcs of moderate span), a step below
// 1e-12 moves the circle by ~1e-12 of the data's spread: converged to rounding.
constexpr double kStepTolerance = 1e-12;
// Σe_i² below this: the residuals are at rounding level (|e_i| ≲ 1e-14 in units of spread²).
constexpr double kExactCost = 1e-28;

// e_i = ‖q_i − c‖² − R² of the normalized points q_i = (p_i − m)/s, without a copy of them.
template <typename PerPoint>
void for_each_residual(Points3 points, const Normalization3& norm, const Eigen::Vector3d& c,
                       double r, PerPoint&& per_point) {
  const double inv_scale = 1.0 / norm.scale;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d w = (points.col(i) - norm.centroid) * inv_scale - c;
    per_point(w, w.squaredNorm() - r * r);
  }
}

double sphere_cost(Points3 points, const Normalization3& norm, const Eigen::Vector3d& c, double r) {
  double cost = 0;
  for_each_residual(points, norm, c, r, [&](const Eigen::Vector3d&, double e) { cost += e * e; });
  return cost;
}

}  // namespace

Circle3Fit fit_circle3_constrained(Points3 points, const Circle3ConstrainedOptions& options) {
  return detail::run_circle3_fit(points, options, [&options](const detail::Circle3KernelInput& in) {
    const Normalization3& norm = in.normalization;
    const Plane3 plane = detail::normalize_plane(in.plane, norm);
    const Eigen::Vector3d& n = plane.normal;
    // Start: centroid (the origin here) moved onto the plane; R = rms distance to it.
    Eigen::Vector3d c = n * plane.offset;
    double sum_sq = 0;  // with R = 0, e_i = ‖q_i − c‖²
    for_each_residual(in.points, norm, c, 0.0,
                      [&](const Eigen::Vector3d&, double e) { sum_sq += e; });
    double r = std::sqrt(sum_sq / static_cast<double>(in.points.cols()));
    double cost = sphere_cost(in.points, norm, c, r);
    int iterations = 0;
    bool converged = cost <= kExactCost;
    Circle3Fit fit;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      // J_sᵀJ_s and J_sᵀe in one pass (rows [−2wᵀ, −2R]): no n×4 Jacobian.
      Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
      Eigen::Vector4d jte = Eigen::Vector4d::Zero();
      for_each_residual(in.points, norm, c, r, [&](const Eigen::Vector3d& w, double e) {
        const Eigen::Vector4d row(-2.0 * w.x(), -2.0 * w.y(), -2.0 * w.z(), -2.0 * r);
        jtj.selfadjointView<Eigen::Lower>().rankUpdate(row);
        jte += e * row;
      });
      Eigen::Matrix<double, 5, 5> kkt = Eigen::Matrix<double, 5, 5>::Zero();
      kkt.topLeftCorner<4, 4>() = jtj.selfadjointView<Eigen::Lower>();
      kkt.block<1, 3>(4, 0) = n.transpose();
      kkt.block<3, 1>(0, 4) = n;
      Eigen::Matrix<double, 5, 1> rhs;
      rhs << -jte, -(n.dot(c) - plane.offset);
      const Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(kkt);
      if (!lu.isInvertible()) {
        fit.summary =
            fit_failure(FitStatus::numerical_failure, "singular KKT system (eq. 11)", iterations);
        return fit;
      }
      const Eigen::Vector4d step = lu.solve(rhs).head<4>();
      double t = 1.0;
      bool descended = false;
      for (int halving = 0; halving <= kMaxHalvings; ++halving, t *= 0.5) {
        const Eigen::Vector3d c_trial = c + t * step.head<3>();
        const double r_trial = std::abs(r + t * step[3]);  // e_i depends on R² only
        const double cost_trial = sphere_cost(in.points, norm, c_trial, r_trial);
        if (std::isfinite(cost_trial) && detail::acceptable_cost(cost_trial, cost)) {
          descended = true;
          c = c_trial;
          r = r_trial;
          cost = cost_trial;
          break;
        }
      }
      converged = !descended || t * step.norm() <= kStepTolerance * (1.0 + c.norm() + r) ||
                  cost <= kExactCost;
    }
    fit.circle.center = norm.unapply(c);
    fit.circle.normal = in.plane.normal;
    fit.circle.radius = r * norm.scale;
    fit.plane = in.plane;
    fit.summary = converged ? fit_success("converged (KKT Gauss-Newton, eq. 11)", iterations, cost)
                            : fit_success("iteration limit reached", iterations, cost,
                                          FitStatus::max_iterations);
    return fit;
  });
}

}  // namespace arcid
