#include "arcid/fitters/circle2/taubin.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "algebraic_moments.hpp"
#include "algebraic_svd.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_taubin(Points2 points, const Circle2TaubinOptions& options) {
  return detail::run_algebraic_fit(
      points, options, detail::kTaubinConstraint, [](Points2 p, const Normalization2& norm) {
        // R factor of Z' = [z − 1, u, v, 1] (streamed, no n-sized storage; algebraic_svd.hpp). M_z
        // is 1 up to rounding by construction of the normalization, so z − 1 is already nearly
        // centred; the exact centring by M_z = 1 + δ is the column operation T below, which then
        // only moves by δ = O(rounding) and cancels nothing.
        const detail::AlgebraicRFactor factor = detail::algebraic_r_factor(p, norm, 1.0);
        const double delta = factor.z_mean;
        const double Mz = 1.0 + delta;
        const double root = 2.0 * std::sqrt(Mz);
        // [(z − M_z)/(2√M_z), u, v] = Z'·T, so its SVD is that of R·T (same singular values and
        // right singular vectors, as Z' = Q·R).
        Eigen::Matrix<double, 4, 3> T = Eigen::Matrix<double, 4, 3>::Zero();
        T(0, 0) = 1.0 / root;
        T(3, 0) = -delta / root;
        T(1, 1) = 1.0;
        T(2, 2) = 1.0;
        const Eigen::JacobiSVD<Eigen::Matrix<double, 4, 3>> svd(factor.R * T, Eigen::ComputeFullV);
        Circle2Fit fit;
        if (svd.info() != Eigen::Success) {  // a non-finite R (overflow): Eigen leaves no output
          fit.summary = fit_failure(FitStatus::numerical_failure, "SVD failed");
          return fit;
        }
        const Eigen::Vector3d w = svd.matrixV().col(2);
        const double A = w[0] / root;
        const Eigen::Vector4d coeffs(A, w[1], w[2], -Mz * A);
        // η = 𝐀ᵀM𝐀 with 𝐀ᵀN_T𝐀 = ‖w‖² = 1: the smallest squared singular value per point.
        const double s3 = svd.singularValues()[2];
        const double eta = s3 * s3 / static_cast<double>(factor.n);
        fit.circle = detail::circle_from_algebraic(coeffs);
        fit.summary = fit_success("closed form (SVD)", 0, eta);
        return fit;
      });
}

}  // namespace arcid
