#include "arcid/fitters/circle2/pratt.hpp"

#include "algebraic_moments.hpp"
#include "algebraic_svd.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_pratt(Points2 points, const Circle2PrattOptions& options) {
  return detail::run_algebraic_fit(
      points, options, detail::kPrattConstraint, [](Points2 p, const Normalization2& norm) {
        Eigen::Matrix4d N;  // N_P: 𝐀ᵀN_P𝐀 = B² + C² − 4AD
        N << 0, 0, 0, -2,   //
            0, 1, 0, 0,     //
            0, 0, 1, 0,     //
            -2, 0, 0, 0;
        return detail::fit_constrained_algebraic(detail::algebraic_r_factor(p, norm), N);
      });
}

}  // namespace arcid
