#include "arcid/fitters/circle2/taubin.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_taubin(Points2 points, const TaubinOptions& /*options*/) {
  return detail::run_circle2_fit(points, 3, [](Points2 p, const Normalization2& norm) {
    const Eigen::Index n = p.cols();
    const double inv_scale = 1.0 / norm.scale;
    Eigen::MatrixX3d Z(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double u = (p(0, i) - norm.centroid.x()) * inv_scale;
      const double v = (p(1, i) - norm.centroid.y()) * inv_scale;
      Z.row(i) << u * u + v * v, u, v;
    }
    // M_z is 1 up to rounding by construction of the normalization; compute it anyway so the
    // column is centred exactly (D = −M_z·A relies on it).
    const double Mz = Z.col(0).mean();
    const double root = 2.0 * std::sqrt(Mz);
    Z.col(0) = (Z.col(0).array() - Mz) / root;
    const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(Z, Eigen::ComputeFullV);
    const Eigen::Vector3d w = svd.matrixV().col(2);
    const double A = w[0] / root;
    const Eigen::Vector4d coeffs(A, w[1], w[2], -Mz * A);
    // η = 𝐀ᵀM𝐀 with 𝐀ᵀN_T𝐀 = ‖w‖² = 1: the smallest squared singular value per point.
    const double s3 = svd.singularValues()[2];
    const double eta = s3 * s3 / static_cast<double>(n);
    Circle2Fit fit;
    fit.circle = detail::circle_from_algebraic(coeffs);
    fit.summary = fit_success("closed form (SVD)", 0, eta);
    return fit;
  });
}

}  // namespace arcid
