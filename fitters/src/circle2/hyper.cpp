#include "arcid/fitters/circle2/hyper.hpp"

#include "algebraic_svd.hpp"
#include "run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_hyper(Points2 points, const HyperOptions& /*options*/) {
  return detail::run_circle2_fit(points, 3, [](Points2 p, const Normalization2& norm) {
    const Eigen::MatrixX4d Z = detail::algebraic_design_matrix(p, norm);
    const double Mz = Z.col(0).mean();
    Eigen::Matrix4d N;       // N_H = 2T − P for centred data (METHODS.md §1 table)
    N << 8.0 * Mz, 0, 0, 2,  //
        0, 1, 0, 0,          //
        0, 0, 1, 0,          //
        2, 0, 0, 0;
    Circle2Fit fit;
    const auto sol = detail::solve_algebraic_svd(Z, N);
    if (!sol) {
      fit.summary = fit_failure(FitStatus::numerical_failure, "no positive generalized eigenvalue");
      return fit;
    }
    fit.circle = detail::circle_from_algebraic(sol->coeffs);
    fit.summary = fit_success(sol->exact ? "exact fit (SVD)" : "closed form (SVD)", 0, sol->eta);
    return fit;
  });
}

}  // namespace arcid
