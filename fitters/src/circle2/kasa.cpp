#include "arcid/fitters/circle2/kasa.hpp"

#include "algebraic_moments.hpp"
#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_kasa(Points2 points, const Circle2KasaOptions& options) {
  // The accurate path: two passes (normalization, then centred moments), no cancellation.
  return detail::run_algebraic_fit(
      points, options, detail::kKasaConstraint, [](Points2 p, const Normalization2& norm) {
        return *detail::fit_from_moments(compute_circle_moments(p, norm), 0.0,
                                         detail::kKasaConstraint, false);
      });
}

}  // namespace arcid
