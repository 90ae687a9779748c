#include "arcid/fitters/circle2/riemann.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {
namespace {

// The one-pass scatter about x_o has a rounding error ~ε·(spread + ‖shift‖²)·Σw against the
// two-pass scatter's ~ε·spread·Σw: accepting ‖shift‖² ≤ 4·spread keeps it within 5× the accurate
// path's rounding. An ordered arc's middle point is within one rms spread of the mean
// (‖shift‖²/spread ≤ 1 up to noise; docs/benchmarks.md).
constexpr double kMaxShiftToSpread = 4.0;
constexpr const char* kOnePassMessage = "closed form (sphere plane, one pass)";

}  // namespace

Circle2Fit fit_circle_riemann(Points2 points, const Circle2RiemannOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit;
    // Normalized points have ⟨z⟩ = 1; shrink them to the requested ⟨z⟩.
    const double k = std::sqrt(options.mean_square_radius);
    const double inv_scale = k / norm.scale;
    const Eigen::Index n = p.cols();
    const auto sphere_point = [&](Eigen::Index i, double& weight) {
      const double u = (p(0, i) - norm.centroid.x()) * inv_scale;
      const double v = (p(1, i) - norm.centroid.y()) * inv_scale;
      const double z = u * u + v * v;
      weight = options.weighted ? (1.0 + z) * (1.0 + z) : 1.0;
      return Eigen::Vector3d(Eigen::Vector3d(u, v, z) / (1.0 + z));
    };
    // One pass accumulating the weighted sums about the middle point's sphere image x_o: the
    // sphere points sit ~½ from the origin and the plane's normal is set by their small spread,
    // so raw second moments would cancel; about x_o they cancel only by the shift of the mean
    // from x_o. When that shift is more than kMaxShiftToSpread times the rms spread (a point
    // order that puts x_o far from the others), the scatter is computed again in two passes
    // (centroid, then scatter about it). The sphere points are recomputed, not stored, so the
    // fit allocates nothing that grows with n.
    double w_o = 0.0;
    const Eigen::Vector3d x_o = sphere_point(n / 2, w_o);
    // Six scalar sums for the lower triangle: Eigen's rankUpdate on a 3×3 costs ~7× the rest of
    // the pass.
    const auto accumulate = [&](const Eigen::Vector3d& about, Eigen::Matrix3d& scatter,
                                Eigen::Vector3d& sum, double& wsum) {
      double s0 = 0, s1 = 0, s2 = 0, s00 = 0, s10 = 0, s11 = 0, s20 = 0, s21 = 0, s22 = 0, ws = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        double w = 0.0;
        const Eigen::Vector3d d = sphere_point(i, w) - about;
        const double w0 = w * d[0], w1 = w * d[1], w2 = w * d[2];
        ws += w;
        s0 += w0;
        s1 += w1;
        s2 += w2;
        s00 += w0 * d[0];
        s10 += w1 * d[0];
        s11 += w1 * d[1];
        s20 += w2 * d[0];
        s21 += w2 * d[1];
        s22 += w2 * d[2];
      }
      scatter << s00, s10, s20, s10, s11, s21, s20, s21, s22;
      sum = Eigen::Vector3d(s0, s1, s2);
      wsum = ws;
    };
    double wsum = 0.0;
    Eigen::Vector3d shifted_sum;
    Eigen::Matrix3d scatter;
    accumulate(x_o, scatter, shifted_sum, wsum);
    const Eigen::Vector3d shift = shifted_sum / wsum;
    scatter -= wsum * shift * shift.transpose();
    Eigen::Vector3d mean = x_o + shift;
    const double spread = scatter.trace() / wsum;  // mean squared distance from the mean
    const bool one_pass = shift.squaredNorm() <= kMaxShiftToSpread * spread;
    if (!one_pass) {
      // The two-pass scatter: the centroid, then the sums about it (whose first moments vanish
      // to rounding).
      Eigen::Vector3d weighted_sum;
      Eigen::Matrix3d unused;
      accumulate(Eigen::Vector3d::Zero(), unused, weighted_sum, wsum);
      mean = weighted_sum / wsum;
      Eigen::Vector3d residual_sum;
      accumulate(mean, scatter, residual_sum, wsum);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    if (eig.info() != Eigen::Success) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "eigensolver failed");
      return fit;
    }
    // Sorted ascending: column 0 is the plane normal (never an unsorted solver: docs/methods.md
    // §2.5).
    const Eigen::Vector3d normal = eig.eigenvectors().col(0);
    const double c = -normal.dot(mean);
    const Eigen::Vector4d coeffs(normal[2] + c, normal[0], normal[1], c);
    const Circle2 scaled = detail::circle_from_algebraic(coeffs);
    fit.circle = {scaled.center / k, scaled.radius / k};
    // Weighted mean squared distance of the sphere points from the plane.
    fit.summary = fit_success(one_pass ? kOnePassMessage : "closed form (sphere plane)", 0,
                              std::max(0.0, eig.eigenvalues()[0]) / wsum);
    return fit;
  });
}

}  // namespace arcid
