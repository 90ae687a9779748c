#include "arcid/fitters/circle3/projected.hpp"

#include <Eigen/Geometry>

#include "arcid/fitters/circle2/hyper.hpp"
#include "run_circle3_fit.hpp"

namespace arcid {
namespace {

// Below 1e-6 of the data's extent, p_N − p₁ (a closed or nearly closed arc) gives an in-plane
// direction dominated by noise; the farthest point from p₁ is then used.
constexpr double kShortChord = 1e-6;

}  // namespace

namespace detail {

Circle3Fit project_and_fit_circle2(const Circle3KernelInput& in, const Circle2FitFn& circle2_fit) {
  const Eigen::Vector3d& n = in.plane.normal;
  const Points3& p = in.points;
  const Eigen::Vector3d p1 = p.col(0);
  const Eigen::Vector3d origin = p1 - (n.dot(p1) - in.plane.offset) * n;
  const auto in_plane = [&](Eigen::Index i) -> Eigen::Vector3d {
    const Eigen::Vector3d rel = p.col(i) - origin;
    return rel - n * n.dot(rel);
  };
  Eigen::Vector3d a = in_plane(p.cols() - 1);
  const double extent = 2.0 * in.normalization.scale;
  // stableNorm/stableNormalize: coordinates ~1e±300 would overflow or underflow a plain sum of
  // squares and leave a = 0 (adversarial corpus, magnitude_1e±300).
  if (!(a.stableNorm() > kShortChord * extent)) {
    double farthest = -1.0;
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      const Eigen::Vector3d v = in_plane(i);
      if (const double d = v.stableNorm(); d > farthest) {
        farthest = d;
        a = v;
      }
    }
  }
  a.stableNormalize();
  const Eigen::Vector3d o = n.cross(a);
  // One pass straight into the 2D coordinates: no 3×n temporaries.
  Eigen::Matrix2Xd uv(2, p.cols());
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const Eigen::Vector3d rel = p.col(i) - origin;
    uv(0, i) = a.dot(rel);
    uv(1, i) = o.dot(rel);
  }
  const Circle2Fit fit2 = circle2_fit != nullptr ? circle2_fit(uv) : fit_circle_hyper(uv);
  Circle3Fit fit;
  if (!fit2.summary.output_written) {
    fit.summary = fit2.summary;
    return fit;
  }
  fit.circle.center = origin + fit2.circle.center.x() * a + fit2.circle.center.y() * o;
  fit.circle.normal = n;
  fit.circle.radius = fit2.circle.radius;
  fit.plane = in.plane;
  fit.summary = fit2.summary;
  return fit;
}

}  // namespace detail

Circle3Fit fit_circle3_projected(Points3 points, const Circle2FitFn& circle2_fit,
                                 const Circle3ProjectedOptions& options) {
  return detail::run_circle3_fit(points, options,
                                 [&circle2_fit](const detail::Circle3KernelInput& in) {
                                   return detail::project_and_fit_circle2(in, circle2_fit);
                                 });
}

}  // namespace arcid
