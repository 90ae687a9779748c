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

Circle3Fit fit_circle3_projected(Points3 points, const Circle2FitFn& circle2_fit,
                                 const Circle3ProjectedOptions& options) {
  return detail::run_circle3_fit(
      points, options, [&circle2_fit](const detail::Circle3KernelInput& in) {
        const Eigen::Vector3d& n = in.plane.normal;
        const Eigen::Vector3d p1 = in.points.col(0);
        const Eigen::Vector3d origin = p1 - (n.dot(p1) - in.plane.offset) * n;
        const Eigen::Matrix3Xd rel = in.points.colwise() - origin;
        const Eigen::Matrix3Xd in_plane = rel - n * (n.transpose() * rel);
        Eigen::Vector3d a = in_plane.col(in_plane.cols() - 1);
        const double extent = 2.0 * in.normalization.scale;
        // stableNorm/stableNormalize: coordinates ~1e±300 would overflow or underflow a plain
        // sum of squares and leave a = 0 (adversarial corpus, magnitude_1e±300).
        if (!(a.stableNorm() > kShortChord * extent)) {
          Eigen::Index far = 0;
          in_plane.colwise().stableNorm().maxCoeff(&far);
          a = in_plane.col(far);
        }
        a.stableNormalize();
        const Eigen::Vector3d o = n.cross(a);
        Eigen::Matrix2Xd uv(2, in.points.cols());
        uv.row(0) = a.transpose() * rel;
        uv.row(1) = o.transpose() * rel;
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
      });
}

}  // namespace arcid
