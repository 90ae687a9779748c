// The scatter of normalized points (internal), shared by the svd plane and geometric3d's
// best-line check.
#pragma once

#include <Eigen/Core>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"

namespace arcid::detail {

// S = Σ q_i q_iᵀ of the normalized points q_i = (p_i − centroid)/scale (the scatter about the
// centroid in units of the rms spread, trace ≈ n): one pass, no copy of the points.
Eigen::Matrix3d normalized_scatter(Points3 points, const Normalization3& normalization);

}  // namespace arcid::detail
