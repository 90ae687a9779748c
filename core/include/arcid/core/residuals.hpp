// Residual helpers: signed geometric distances of points to fitted models, in input units.
#pragma once

#include <Eigen/Core>

#include "arcid/core/types.hpp"

namespace arcid {

// d_i = ‖p_i − c‖ − R (positive outside the circle).
Eigen::VectorXd circle_residuals(Points2 points, const Circle2& circle);

// d_i = n·p_i − offset.
Eigen::VectorXd plane_residuals(Points3 points, const Plane3& plane);

// Orthogonal distance of each point to the circle in space (always ≥ 0):
// √(h² + (ρ − R)²), h = height above the circle's plane, ρ = in-plane distance from the centre.
Eigen::VectorXd circle3_distances(Points3 points, const Circle3& circle);

// Distance of each point to a line.
Eigen::VectorXd axis_distances(Points3 points, const Axis3& axis);

// √(mean r_i²); NaN for an empty vector.
double rms(const Eigen::Ref<const Eigen::VectorXd>& residuals);

}  // namespace arcid
