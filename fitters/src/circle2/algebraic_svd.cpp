#include "algebraic_svd.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace arcid::detail {

Eigen::MatrixX4d algebraic_design_matrix(Points2 points, const Normalization2& normalization) {
  Eigen::MatrixX4d Z(points.cols(), 4);
  const double inv_scale = 1.0 / normalization.scale;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double u = (points(0, i) - normalization.centroid.x()) * inv_scale;
    const double v = (points(1, i) - normalization.centroid.y()) * inv_scale;
    Z.row(i) << u * u + v * v, u, v, 1.0;
  }
  return Z;
}

std::optional<AlgebraicSolution> solve_algebraic_svd(const Eigen::MatrixX4d& Z,
                                                     const Eigen::Matrix4d& N) {
  const double n = static_cast<double>(Z.rows());
  const Eigen::JacobiSVD<Eigen::MatrixX4d> svd(Z, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();  // size 3 when n = 3
  const Eigen::Matrix4d V = svd.matrixV();
  // Chernov's threshold: below it the smallest singular value is rounding noise of an exact fit
  // and the Y N⁻¹ Y route would divide by it.
  constexpr double kExactFit = 1e-12;
  AlgebraicSolution sol;
  if (s.size() < 4 || s[3] < kExactFit * s[0]) {
    sol.coeffs = V.col(3);
    sol.exact = true;
  } else {
    const Eigen::Matrix4d Y = V * s.asDiagonal() * V.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(Y * N.inverse() * Y);
    if (eig.info() != Eigen::Success) return std::nullopt;
    // N has exactly one negative eigenvalue, hence so has Y N⁻¹ Y (Sylvester's law of inertia):
    // the wanted smallest non-negative eigenvalue is the second of the sorted spectrum. Near an
    // exact fit it is rounding noise around 0 and may come out slightly negative; only a clearly
    // negative one (beyond 1e-10 of the spectrum's scale) means the inertia argument broke down.
    const auto& ev = eig.eigenvalues();
    if (!(ev[1] > -1e-10 * ev.cwiseAbs().maxCoeff())) return std::nullopt;
    sol.coeffs = V * s.cwiseInverse().asDiagonal() * V.transpose() * eig.eigenvectors().col(1);
    sol.exact = false;
  }
  const double c = sol.coeffs.dot(N * sol.coeffs);
  if (c > 0.0) sol.coeffs /= std::sqrt(c);
  sol.eta = (Z * sol.coeffs).squaredNorm() / n;
  return sol;
}

}  // namespace arcid::detail
