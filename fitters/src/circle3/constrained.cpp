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

// One pass at (c, R): with w_i = q_i − c (q_i = (p_i − m)/s, no copy of the points) and
// e_i = ‖w_i‖² − R², the cost Σe_i², J_sᵀJ_s and J_sᵀe from sums (J_s rows −2[w_iᵀ, R]): no n×4
// Jacobian. A trial's pass is the next iteration's when the trial is accepted.
struct SpherePass {
  double cost = 0;
  Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
  Eigen::Vector4d jte = Eigen::Vector4d::Zero();
};

SpherePass sphere_pass(Points3 points, const Normalization3& norm, const Eigen::Vector3d& c,
                       double r) {
  const double inv_scale = 1.0 / norm.scale;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0, sx = 0, sy = 0, sz = 0;
  double sxe = 0, sye = 0, sze = 0, se = 0, see = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d w = (points.col(i) - norm.centroid) * inv_scale - c;
    const double e = w.squaredNorm() - r * r;
    sxx += w.x() * w.x();
    sxy += w.x() * w.y();
    sxz += w.x() * w.z();
    syy += w.y() * w.y();
    syz += w.y() * w.z();
    szz += w.z() * w.z();
    sx += w.x();
    sy += w.y();
    sz += w.z();
    sxe += w.x() * e;
    sye += w.y() * e;
    sze += w.z() * e;
    se += e;
    see += e * e;
  }
  SpherePass pass;
  pass.cost = see;
  const auto count = static_cast<double>(points.cols());
  pass.jtj << sxx, sxy, sxz, r * sx,  //
      sxy, syy, syz, r * sy,          //
      sxz, syz, szz, r * sz,          //
      r * sx, r * sy, r * sz, r * r * count;
  pass.jtj *= 4.0;
  pass.jte = -2.0 * Eigen::Vector4d(sxe, sye, sze, r * se);
  return pass;
}

}  // namespace

Circle3Fit fit_circle3_constrained(Points3 points, const Circle3ConstrainedOptions& options) {
  return detail::run_circle3_fit(points, options, [&options](const detail::Circle3KernelInput& in) {
    const Normalization3& norm = in.normalization;
    const Plane3 plane = detail::normalize_plane(in.plane, norm);
    const Eigen::Vector3d& n = plane.normal;
    // Start: centroid (the origin here) moved onto the plane; R = rms distance to it (Σ‖w_i‖² is
    // a quarter of the trace of J_sᵀJ_s's centre block).
    Eigen::Vector3d c = n * plane.offset;
    const double sum_sq = sphere_pass(in.points, norm, c, 0.0).jtj.topLeftCorner<3, 3>().trace();
    double r = std::sqrt(sum_sq / (4.0 * static_cast<double>(in.points.cols())));
    SpherePass pass = sphere_pass(in.points, norm, c, r);
    int iterations = 0;
    bool converged = pass.cost <= kExactCost;
    Circle3Fit fit;
    while (!converged && iterations < options.max_iterations) {
      ++iterations;
      Eigen::Matrix<double, 5, 5> kkt = Eigen::Matrix<double, 5, 5>::Zero();
      kkt.topLeftCorner<4, 4>() = pass.jtj;
      kkt.block<1, 3>(4, 0) = n.transpose();
      kkt.block<3, 1>(0, 4) = n;
      Eigen::Matrix<double, 5, 1> rhs;
      rhs << -pass.jte, -(n.dot(c) - plane.offset);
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
        SpherePass trial = sphere_pass(in.points, norm, c_trial, r_trial);
        if (std::isfinite(trial.cost) && detail::acceptable_cost(trial.cost, pass.cost)) {
          descended = true;
          c = c_trial;
          r = r_trial;
          pass = trial;
          break;
        }
      }
      converged = !descended || t * step.norm() <= kStepTolerance * (1.0 + c.norm() + r) ||
                  pass.cost <= kExactCost;
    }
    fit.circle.center = norm.unapply(c);
    fit.circle.normal = in.plane.normal;
    fit.circle.radius = r * norm.scale;
    fit.plane = in.plane;
    fit.summary = converged
                      ? fit_success("converged (KKT Gauss-Newton, eq. 11)", iterations, pass.cost)
                      : fit_success("iteration limit reached", iterations, pass.cost,
                                    FitStatus::max_iterations);
    return fit;
  });
}

}  // namespace arcid
