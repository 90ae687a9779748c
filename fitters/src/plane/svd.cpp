#include "arcid/fitters/plane/svd.hpp"

#include "run_plane_fit.hpp"

namespace arcid {

PlaneFit fit_plane_svd(Points3 points, const PlaneSvdOptions& options) {
  return detail::run_plane_fit(points, options, [](const detail::NormalizedCloud& cloud) {
    detail::PlaneKernelResult k;
    // The centred data's centroid is the origin, so D = 0 in normalized coordinates.
    k.abcd << cloud.left.col(2), 0.0;
    const double s3 = cloud.singular_values[2];
    k.summary = fit_success("closed form (SVD of the centred data)", 0, s3 * s3);
    return k;
  });
}

}  // namespace arcid
