#include "arcid/fitters/circle2/thomas.hpp"

#include <algorithm>
#include <cmath>

#include "algebraic_moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {
namespace {

// Thomas & Chan's closed form from the power sums of (x − origin)/scale. The circle comes back
// in those coordinates.
Circle2Fit thomas_chan(Points2 p, const Eigen::Vector2d& origin, double scale) {
  const double inv_scale = 1.0 / scale;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sxxx = 0, sxxy = 0, sxyy = 0, syyy = 0;
  double szz = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const double x = (p(0, i) - origin.x()) * inv_scale;
    const double y = (p(1, i) - origin.y()) * inv_scale;
    const double xx = x * x, yy = y * y;
    sx += x;
    sy += y;
    sxx += xx;
    sxy += x * y;
    syy += yy;
    sxxx += xx * x;
    sxxy += xx * y;
    sxyy += x * yy;
    syyy += yy * y;
    szz += (xx + yy) * (xx + yy);
  }
  const double n = static_cast<double>(p.cols());
  const double a1 = 2.0 * (sx * sx - n * sxx);
  const double b1 = 2.0 * (sx * sy - n * sxy);
  const double b2 = 2.0 * (sy * sy - n * syy);
  const double c1 = sxx * sx - n * sxxx + sx * syy - n * sxyy;
  const double c2 = sxx * sy - n * syyy + sy * syy - n * sxxy;
  Circle2Fit fit;
  // a1 = −2n²·Suu, b1 = −2n²·Suv, b2 = −2n²·Svv in terms of the centred scatter.
  if (detail::scatter_collinear(-a1, -b1, -b2)) {
    fit.summary = fit_failure(FitStatus::degenerate_input,
                              "points are collinear: no finite circle fits them");
    return fit;
  }
  const double det = a1 * b2 - b1 * b1;
  const double a = (c1 * b2 - c2 * b1) / det;
  const double b = (a1 * c2 - b1 * c1) / det;
  const double r2 = (sxx - 2.0 * a * sx + syy - 2.0 * b * sy) / n + a * a + b * b;
  fit.circle.center = {a, b};
  fit.circle.radius = r2 >= 0.0 ? std::sqrt(r2) : kNaN;
  // Kåsa's objective ⟨(z − 2a·x − 2b·y − k)²⟩, k = R² − a² − b², expanded in the sums; clamped
  // because on exact data it cancels to rounding noise.
  const double k = r2 - a * a - b * b;
  const double cost = (szz + 4.0 * (a * a * sxx + 2.0 * a * b * sxy + b * b * syy) -
                       4.0 * (a * (sxxx + sxyy) + b * (sxxy + syyy)) - 2.0 * k * (sxx + syy) +
                       4.0 * k * (a * sx + b * sy)) /
                          n +
                      k * k;
  fit.summary = fit_success("closed form (power sums)", 0, std::max(0.0, cost));
  return fit;
}

}  // namespace

Circle2Fit fit_circle_thomas(Points2 points, const Circle2ThomasOptions& options) {
  if (!options.raw_power_sums) {
    // The centred power sums are Kåsa's moments, and Cramer's rule on them Kåsa's solve: the
    // one-pass moment route when it is well conditioned, the centred two-pass sums otherwise.
    return detail::run_algebraic_fit(points, options, detail::kKasaConstraint,
                                     [](Points2 p, const Normalization2& norm) {
                                       return thomas_chan(p, norm.centroid, norm.scale);
                                     });
  }
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    // Deliberately bypass the normalization: sums of the user's own coordinates. The circle is
    // then mapped into run_circle2_fit's normalized frame only so that its plausibility check
    // and denormalization apply; that round trip costs ~ε·offset, far below the raw sums' loss.
    Circle2Fit fit = thomas_chan(p, Eigen::Vector2d::Zero(), 1.0);
    fit.circle.center = (fit.circle.center - norm.centroid) / norm.scale;
    fit.circle.radius /= norm.scale;
    fit.summary.final_cost /= std::pow(norm.scale, 4);  // Kåsa's objective is length⁴
    return fit;
  });
}

}  // namespace arcid
