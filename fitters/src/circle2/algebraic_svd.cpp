#include "algebraic_svd.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid::detail {

void absorb_block(Eigen::Matrix4d& R, RowBlock4& B, Eigen::Index m) {
  for (int j = 0; j < 4; ++j) {
    auto x = B.col(j).head(m);
    const double alpha = R(j, j);
    const double norm = std::sqrt(alpha * alpha + x.squaredNorm());
    if (norm == 0.0) continue;  // the column is already reduced
    // β takes the sign opposite to α so that α − β does not cancel.
    const double beta = std::copysign(norm, -alpha);
    const double tau = (beta - alpha) / beta;
    x /= alpha - beta;  // the reflector v = [1; x]
    for (int k = j + 1; k < 4; ++k) {
      const double w = tau * (R(j, k) + x.dot(B.col(k).head(m)));
      R(j, k) -= w;
      B.col(k).head(m) -= w * x;
    }
    R(j, j) = beta;
  }
}

AlgebraicRFactor algebraic_r_factor(Points2 points, const Normalization2& normalization,
                                    double z_shift) {
  AlgebraicRFactor f;
  f.R.setZero();
  f.n = points.cols();
  const double inv_scale = 1.0 / normalization.scale;
  double z_sum = 0.0;
  RowBlock4 B;
  for (Eigen::Index start = 0; start < f.n; start += kAlgebraicBlockRows) {
    const Eigen::Index m = std::min<Eigen::Index>(kAlgebraicBlockRows, f.n - start);
    for (Eigen::Index r = 0; r < m; ++r) {
      const double u = (points(0, start + r) - normalization.centroid.x()) * inv_scale;
      const double v = (points(1, start + r) - normalization.centroid.y()) * inv_scale;
      const double z = u * u + v * v - z_shift;
      z_sum += z;
      B(r, 0) = z;
      B(r, 1) = u;
      B(r, 2) = v;
      B(r, 3) = 1.0;
    }
    absorb_block(f.R, B, m);
  }
  f.z_mean = z_sum / static_cast<double>(f.n);
  return f;
}

Circle2Fit fit_constrained_algebraic(const AlgebraicRFactor& factor, const Eigen::Matrix4d& N) {
  Circle2Fit fit;
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(factor.R, Eigen::ComputeFullV);
  if (svd.info() != Eigen::Success) {  // a non-finite R (overflow): Eigen leaves no output
    fit.summary = fit_failure(FitStatus::numerical_failure, "SVD failed");
    return fit;
  }
  const Eigen::Vector4d& s = svd.singularValues();
  const Eigen::Matrix4d& V = svd.matrixV();
  // Chernov's threshold: below it the smallest singular value is rounding noise of an exact fit
  // and the Y N⁻¹ Y route would divide by it. (With 3 points R's last row is rounding noise.)
  constexpr double kExactFit = 1e-12;
  Eigen::Vector4d coeffs;
  const bool exact = s[3] < kExactFit * s[0];
  if (exact) {
    coeffs = V.col(3);
  } else {
    const Eigen::Matrix4d Y = V * s.asDiagonal() * V.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(Y * N.inverse() * Y);
    // N has exactly one negative eigenvalue, hence so has Y N⁻¹ Y (Sylvester's law of inertia):
    // the wanted smallest non-negative eigenvalue is the second of the sorted spectrum. Near an
    // exact fit it is rounding noise around 0 and may come out slightly negative; only a clearly
    // negative one (beyond 1e-10 of the spectrum's scale) means the inertia argument broke down.
    const auto& ev = eig.eigenvalues();
    if (eig.info() != Eigen::Success || !(ev[1] > -1e-10 * ev.cwiseAbs().maxCoeff())) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "no positive generalized eigenvalue");
      return fit;
    }
    coeffs = V * s.cwiseInverse().asDiagonal() * V.transpose() * eig.eigenvectors().col(1);
  }
  const double c = coeffs.dot(N * coeffs);
  if (c > 0.0) coeffs /= std::sqrt(c);
  // ‖Z𝐀‖² = ‖R𝐀‖² since Z = QR.
  const double eta = (factor.R * coeffs).squaredNorm() / static_cast<double>(factor.n);
  fit.circle = circle_from_algebraic(coeffs);
  fit.summary = fit_success(exact ? "exact fit (SVD)" : "closed form (SVD)", 0, eta);
  return fit;
}

}  // namespace arcid::detail
