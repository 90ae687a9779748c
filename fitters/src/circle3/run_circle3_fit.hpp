// Shared prologue/epilogue of the 3D circle fitters (internal): validate → normalize → plane fit
// → kernel → check the circle. Kernels get the raw points, the fitted plane (input frame) and
// the normalization, and return the circle in the input frame.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "arcid/core/normalize.hpp"
#include "arcid/core/points.hpp"
#include "arcid/fitters/circle3_fit.hpp"
#include "arcid/fitters/plane/svd.hpp"

namespace arcid::detail {

// As for the 2D fits (arcid/fitters/circle2/run_fit.hpp): beyond 1e12 times the data's spread the
// curvature has fewer than four significant digits and the points are collinear in practice.
inline constexpr double kMaxNormalizedRadius3 = 1e12;

inline PlaneFit fit_plane_with(const PlaneFitFn& plane_fit, Points3 points) {
  return plane_fit != nullptr ? plane_fit(points) : fit_plane_svd(points);
}

// The plane n·x = offset in normalized coordinates x̃ = (x − m)/s: n·x̃ = (offset − n·m)/s.
inline Plane3 normalize_plane(const Plane3& plane, const Normalization3& norm) {
  return {plane.normal, (plane.offset - plane.normal.dot(norm.centroid)) / norm.scale};
}

struct Circle3KernelInput {
  Points3 points;
  Plane3 plane;  // input frame
  Normalization3 normalization;
};

// The projected fit's kernel (projected.cpp): the points in coordinates of `in.plane`, fitted by
// `circle2_fit` (nullptr: hyper), the circle mapped back. geometric3d starts from it on the plane
// its prologue has already fitted.
Circle3Fit project_and_fit_circle2(const Circle3KernelInput& in, const Circle2FitFn& circle2_fit);

// `options.validate()` first (options out of range give invalid_options before the points are
// read); the plane is fitted with `options.plane_fit`.
template <typename Options, typename Kernel>
Circle3Fit run_circle3_fit(Points3 points, const Options& options, Kernel&& kernel) {
  Circle3Fit out;
  if (const OptionsError bad = options.validate()) {
    out.summary = fit_failure(FitStatus::invalid_options, *bad);
    return out;
  }
  if (auto bad = check_points(points.cols(), true, kCircle3MinPoints)) {
    out.summary = *bad;
    return out;
  }
  // One pass for finiteness and the normalization.
  const PointScan<3> scan = scan_points<3>(points);
  if (auto bad = check_points(points.cols(), scan.all_finite, kCircle3MinPoints)) {
    out.summary = *bad;
    return out;
  }
  const PlaneFit plane = fit_plane_with(options.plane_fit, points);
  if (!plane.summary.output_written) {
    out.summary = plane.summary;
    return out;
  }
  const Circle3KernelInput input{points, plane.plane, scan.normalization};
  Circle3Fit fit = kernel(input);
  if (!fit.summary.output_written) {
    out.summary = fit.summary;
    return out;
  }
  const Circle3& c = fit.circle;
  const double scale = input.normalization.scale;
  if (!(c.center.allFinite() && c.normal.allFinite() && std::isfinite(c.radius) &&
        c.radius > 0.0)) {
    out.summary = fit_failure(FitStatus::numerical_failure, "the circle is not finite",
                              fit.summary.iterations);
    return out;
  }
  if (c.radius > kMaxNormalizedRadius3 * scale ||
      (c.center - input.normalization.centroid).norm() > 2.0 * kMaxNormalizedRadius3 * scale) {
    out.summary =
        fit_failure(FitStatus::degenerate_input, "points are collinear: no finite circle fits them",
                    fit.summary.iterations);
    return out;
  }
  return fit;
}

}  // namespace arcid::detail
