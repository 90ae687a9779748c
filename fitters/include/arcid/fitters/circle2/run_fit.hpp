// The prologue/epilogue every 2D fitter runs, built-in or a user's: check the options → validate
// the points → normalize → kernel → check the circle → denormalize. A fitter supplies only its
// kernel, which works in normalized coordinates (centroid at 0, rms radius 1), so thresholds
// inside kernels are relative by construction; the guarantees of circle2_fit.hpp (a status for
// every outcome, NaN when nothing is written, no collinear "circle") then hold for it too.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>

#include "arcid/core/normalize.hpp"
#include "arcid/core/points.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid::detail {

// Beyond this radius (in units of the data's rms spread) the curvature 1/R is below 1e-12 and,
// known only to absolute accuracy ~1e-16, has fewer than four significant digits: the points are
// collinear for every practical purpose and no finite circle is reported.
inline constexpr double kMaxNormalizedRadius = 1e12;

// Points on a line to rounding, judged by the 2×2 scatter [[Suu, Suv], [Suv, Svv]] (any positive
// scale, centred): det/trace² ≈ λ_min/λ_max. Below 64ε the determinant, computed with an absolute
// error ~ε·trace², has fewer than two significant digits, so a centre solved from it by Cramer's
// rule (Kåsa, Thomas–Chan) is rounding divided by rounding: finite but meaningless.
inline bool scatter_collinear(double suu, double suv, double svv) {
  constexpr double kRelativeDeterminant = 64.0 * std::numeric_limits<double>::epsilon();
  const double trace = suu + svv;
  return !(suu * svv - suv * suv > kRelativeDeterminant * trace * trace);
}

// A normalized-coordinate circle is acceptable when finite and within kMaxNormalizedRadius.
inline bool plausible_normalized_circle(const Circle2& c) {
  return c.center.allFinite() && std::isfinite(c.radius) && c.radius > 0.0 &&
         c.radius <= kMaxNormalizedRadius && c.center.norm() <= 2.0 * kMaxNormalizedRadius;
}

// The shared epilogue: a kernel's normalized-coordinate result is checked for plausibility and
// mapped back to the input frame.
inline Circle2Fit finish_circle2_fit(const Circle2Fit& fit, const Normalization2& norm) {
  Circle2Fit out;
  if (!fit.summary.output_written) {
    out.summary = fit.summary;
    return out;
  }
  if (!plausible_normalized_circle(fit.circle)) {
    out.summary =
        fit_failure(FitStatus::degenerate_input, "points are collinear: no finite circle fits them",
                    fit.summary.iterations);
    return out;
  }
  out.circle = denormalize(fit.circle, norm);
  out.summary = fit.summary;
  if (!out.circle.center.allFinite() || !std::isfinite(out.circle.radius)) {
    out.summary = fit_failure(FitStatus::numerical_failure, "result overflows the input's range",
                              fit.summary.iterations);
    out.circle = Circle2{};
  }
  return out;
}

// Kernel: Circle2Fit kernel(Points2 points, const Normalization2& normalization), returning the
// circle in normalized coordinates. Kernels read the raw points through the normalization so no
// normalized copy is needed unless the method wants one.
template <typename Kernel>
Circle2Fit run_circle2_fit(Points2 points, Eigen::Index min_points, Kernel&& kernel) {
  Circle2Fit out;
  // One pass for the count, finiteness, normalization and coincidence checks: for the cheapest
  // fits (Kasa, Thomas) a separate pass per check costs as much as the fit itself.
  const PointScan<2> scan = scan_points<2>(points);
  if (auto bad = check_points(points.cols(), scan.all_finite, min_points)) {
    out.summary = *bad;
    return out;
  }
  const Normalization2& norm = scan.normalization;
  if (points_coincide(norm.scale, scan.max_abs_coordinate)) {
    out.summary = fit_failure(FitStatus::degenerate_input, "all points coincide");
    return out;
  }
  return finish_circle2_fit(kernel(points, norm), norm);
}

// The same, after `options.validate()`: options out of range give invalid_options before the
// points are read.
template <typename Options, typename Kernel>
Circle2Fit run_circle2_fit(Points2 points, const Options& options, Eigen::Index min_points,
                           Kernel&& kernel) {
  if (const OptionsError bad = options.validate()) {
    Circle2Fit out;
    out.summary = fit_failure(FitStatus::invalid_options, *bad);
    return out;
  }
  return run_circle2_fit(points, min_points, std::forward<Kernel>(kernel));
}

// The same with the minimum of every built-in fitter, kCircle2MinPoints (circle2_fit.hpp), the
// count its registry descriptor states too.
template <typename Options, typename Kernel>
requires requires(const Options& o) { o.validate(); }
Circle2Fit run_circle2_fit(Points2 points, const Options& options, Kernel&& kernel) {
  return run_circle2_fit(points, options, kCircle2MinPoints, std::forward<Kernel>(kernel));
}

// The algebraic circle A·z + B·u + C·v + D = 0 (docs/methods.md §1.2) as a circle; NaN radius when
// A = 0 or R² < 0 (rejected by plausible_normalized_circle).
inline Circle2 circle_from_algebraic(const Eigen::Vector4d& coeffs) {
  const double A = coeffs[0], B = coeffs[1], C = coeffs[2], D = coeffs[3];
  Circle2 c;
  c.center = Eigen::Vector2d(-B / (2.0 * A), -C / (2.0 * A));
  const double r2 = (B * B + C * C - 4.0 * A * D) / (4.0 * A * A);
  c.radius = r2 >= 0.0 ? std::sqrt(r2) : kNaN;
  return c;
}

}  // namespace arcid::detail
