#include "arcid/fitters/circle2/kasa.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {

Circle2Fit fit_circle_kasa(Points2 points, const Circle2KasaOptions& options) {
  return detail::run_circle2_fit(points, options, 3, [](Points2 p, const Normalization2& norm) {
    const CircleMoments m = compute_circle_moments(p, norm);
    const double det = m.Muu * m.Mvv - m.Muv * m.Muv;
    Circle2Fit fit;
    if (detail::scatter_collinear(m.Muu, m.Muv, m.Mvv)) {
      fit.summary = fit_failure(FitStatus::degenerate_input,
                                "points are collinear: no finite circle fits them");
      return fit;
    }
    // Cramer's rule on the 2×2 system.
    const double a = 0.5 * (m.Muz * m.Mvv - m.Mvz * m.Muv) / det;
    const double b = 0.5 * (m.Mvz * m.Muu - m.Muz * m.Muv) / det;
    fit.circle.center = {a, b};
    fit.circle.radius = std::sqrt(a * a + b * b + m.Mz);
    // Kasa objective per point ⟨(z − 2a·u − 2b·v − k)²⟩ with k = R² − a² − b² = Mz, expanded
    // in moments; clamped because the expansion cancels to rounding noise on exact data.
    const double k = m.Mz;
    const double cost = m.Mzz - k * k - 4.0 * (a * m.Muz + b * m.Mvz) +
                        4.0 * (a * a * m.Muu + 2.0 * a * b * m.Muv + b * b * m.Mvv);
    fit.summary = fit_success("closed form", 0, std::max(0.0, cost));
    return fit;
  });
}

}  // namespace arcid
