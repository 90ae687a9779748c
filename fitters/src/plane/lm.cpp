#include "arcid/fitters/plane/lm.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "../iteration.hpp"
#include "run_plane_fit.hpp"

namespace arcid {
namespace {

// Marquardt's λ schedule (kPlaneLmSchedule) from this λ.
constexpr double kInitialLambda = 1e-3;
// ‖Jᵀd‖ ≤ 1e-13·‖J‖·‖d‖: the residual's component in the range of J is at the rounding level of
// forming Jᵀd (≈ 1e-16·√m relative) times a margin; the plane is then located to ~κ·1e-13.
constexpr double kGradientCosine = 1e-13;
// Each d_i is computed with an error of a few ulps of max|q| (the coefficients are O(1)): 16ε.
constexpr double kResidualRounding = 16.0 * std::numeric_limits<double>::epsilon();

}  // namespace

PlaneFit fit_plane_lm(Points3 points, const PlaneLmOptions& options) {
  return detail::run_plane_fit(points, options, [&options](const detail::NormalizedPoints& q) {
    // Named copies, not a structured binding: the trial step below captures them (clang 14).
    const detail::PlaneIterate start = detail::start_plane_iteration(q);
    Eigen::Vector4d p = start.abcd;
    double cost = start.cost;
    bool converged = start.converged;
    const double q_max = start.max_abs_coordinate;
    detail::LmDamping damping(kInitialLambda, detail::kPlaneLmSchedule);
    int iterations = 0;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      // One pass: JᵀJ and Jᵀd; the n×4 J is never formed. The column norms of J are √(JᵀJ)_jj.
      const auto [jtj, jtd] = detail::plane_normal_sums(q, p);
      const Eigen::Vector4d h = detail::plane_column_scales(jtj.diagonal(), options.column_scaling);
      // ‖J diag(h)‖_F² = Σ_j h_j²(JᵀJ)_jj.
      const double js_norm = std::sqrt((h.array().square() * jtj.diagonal().array()).sum());
      // Optimality: the residual is orthogonal to the Jacobian's range (cosine test, free of
      // units), up to the rounding of d itself (floor). A small *step* is no test here: a large
      // λ makes every step small.
      const double floor = kResidualRounding * std::sqrt(static_cast<double>(q.size())) * q_max;
      if (h.cwiseProduct(jtd).norm() <= js_norm * (kGradientCosine * std::sqrt(cost) + floor)) {
        converged = true;
        break;
      }
      // Newton's Hessian of ½Σd_i², not Gauss–Newton's JᵀJ alone (docs/methods.md §7.3): with
      // g = ‖(A,B,C)‖, v = (A,B,C,0)/g, F = Σd_i² and m = Σd_i z_i = g·Jᵀd + F v, the second-order
      // part is [−(m vᵀ + v mᵀ) + 3F vvᵀ − F EᵀE]/g². Without it the iteration converges only
      // linearly, at the rate λ₁/λ₂ of the scatter (≈ 0.7 on a noisy 60° arc). The scale gauge
      // (d is unchanged along p) is fixed by a penalty ‖JᵀJ‖·p̂p̂ᵀ, which changes no residual.
      // Normal equations suffice: the step's accuracy sets only the speed of convergence, and the
      // minimum is decided by the cosine test on Jᵀd above.
      const double g = p.head<3>().norm();
      Eigen::Vector4d v;
      v << p.head<3>() / g, 0.0;
      const Eigen::Vector4d m = g * jtd + cost * v;
      Eigen::Matrix4d hessian = jtj;
      const Eigen::Vector4d p_hat = p / p.norm();
      hessian += hessian.norm() * p_hat * p_hat.transpose();
      hessian +=
          (-(m * v.transpose() + v * m.transpose()) + 3.0 * cost * v * v.transpose()) / (g * g);
      hessian.topLeftCorner<3, 3>().diagonal().array() -= cost / (g * g);
      const Eigen::Matrix4d scaled = h.asDiagonal() * hessian * h.asDiagonal();
      const Eigen::Vector4d scaled_gradient = h.asDiagonal() * jtd;
      const bool accepted = damping.iterate([&](double lambda) {
        Eigen::Matrix4d damped = scaled;
        damped.diagonal().array() += lambda;
        const Eigen::LLT<Eigen::Matrix4d> llt(damped);
        if (llt.info() != Eigen::Success) {  // not positive definite far from the minimum
          return detail::LmDamping::Trial::rejected;
        }
        const Eigen::Vector4d step = h.asDiagonal() * llt.solve(-scaled_gradient);
        Eigen::Vector4d trial = p + step;
        trial /= trial.norm();  // the gauge: d is unchanged by rescaling (A,B,C,D)
        const double cost_trial = detail::plane_cost(q, trial);
        if (!std::isfinite(cost_trial) || !detail::acceptable_cost(cost_trial, cost)) {
          return detail::LmDamping::Trial::rejected;
        }
        converged = cost_trial <= detail::kPlaneExactCost;
        p = trial;
        cost = cost_trial;
        return detail::LmDamping::Trial::accepted;
      });
      if (!accepted) converged = true;  // λ exhausted: no descent above rounding
    }
    return detail::finish_iterative_plane(q, p, converged, "converged (Levenberg-Marquardt)",
                                          iterations, cost,
                                          {.column_scaling = options.column_scaling});
  });
}

}  // namespace arcid
