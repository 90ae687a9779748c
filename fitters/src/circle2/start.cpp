#include "start.hpp"

#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/taubin.hpp"

namespace arcid::detail {

Circle2Fit start_circle(Points2 points, const Normalization2& normalization, Circle2Start start) {
  Circle2Fit fit;
  switch (start) {
    case Circle2Start::hyper:
      fit = fit_circle_hyper(points);
      break;
    case Circle2Start::taubin:
      fit = fit_circle_taubin(points);
      break;
    case Circle2Start::kasa:
      fit = fit_circle_kasa(points);
      break;
    case Circle2Start::pratt:
      fit = fit_circle_pratt(points);
      break;
  }
  if (!fit.summary.output_written) return fit;
  fit.circle.center = (fit.circle.center - normalization.centroid) / normalization.scale;
  fit.circle.radius /= normalization.scale;
  return fit;
}

}  // namespace arcid::detail
