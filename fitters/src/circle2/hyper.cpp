#include "arcid/fitters/circle2/hyper.hpp"

#include "algebraic_moments.hpp"
#include "algebraic_svd.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_hyper(Points2 points, const Circle2HyperOptions& options) {
  return detail::run_algebraic_fit(
      points, options, detail::kHyperConstraint, [](Points2 p, const Normalization2& norm) {
        const detail::AlgebraicRFactor factor = detail::algebraic_r_factor(p, norm);
        const double Mz = factor.z_mean;
        Eigen::Matrix4d N;       // N_H = 2T − P for centred data (docs/methods.md §1.2 table)
        N << 8.0 * Mz, 0, 0, 2,  //
            0, 1, 0, 0,          //
            0, 0, 1, 0,          //
            2, 0, 0, 0;
        return detail::fit_constrained_algebraic(factor, N);
      });
}

}  // namespace arcid
