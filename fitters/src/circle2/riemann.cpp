#include "arcid/fitters/circle2/riemann.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_riemann(Points2 points, const Circle2RiemannOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit;
    if (!(options.mean_square_radius > 0.0) || !std::isfinite(options.mean_square_radius)) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "mean_square_radius must be > 0");
      return fit;
    }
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
    // Two passes (centroid, then scatter about it) rather than raw second moments: the sphere
    // points sit ~½ from the origin, and the plane's normal is set by their small spread. The
    // sphere points are recomputed in the second pass instead of stored, so the fit allocates
    // nothing that grows with n.
    double wsum = 0.0;
    Eigen::Vector3d weighted_sum = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      double w = 0.0;
      const Eigen::Vector3d x = sphere_point(i, w);
      wsum += w;
      weighted_sum += w * x;
    }
    const Eigen::Vector3d mean = weighted_sum / wsum;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      double w = 0.0;
      const Eigen::Vector3d d = sphere_point(i, w) - mean;
      scatter.selfadjointView<Eigen::Lower>().rankUpdate(d, w);  // the solver reads the lower part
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
    fit.summary =
        fit_success("closed form (sphere plane)", 0, std::max(0.0, eig.eigenvalues()[0]) / wsum);
    return fit;
  });
}

}  // namespace arcid
