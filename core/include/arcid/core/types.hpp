// Geometric value types. Units are those of the input points (arcid never rescales the user's
// units); frames are right-handed. Angles are radians unless a name says `_deg`.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace arcid {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Points are stored one per column: Matrix2Xd is 2×n, Matrix3Xd is 3×n.
using Points2 = Eigen::Ref<const Eigen::Matrix2Xd>;
using Points3 = Eigen::Ref<const Eigen::Matrix3Xd>;

// Circle (x − a)² + (y − b)² = R² in the plane.
struct Circle2 {
  Eigen::Vector2d center{kNaN, kNaN};
  double radius = kNaN;
};

// Plane n·x = offset with ‖n‖ = 1. Sign convention: offset ≥ 0 (n points away from the
// origin); for a plane through the origin the largest-magnitude component of n is positive.
struct Plane3 {
  Eigen::Vector3d normal{kNaN, kNaN, kNaN};
  double offset = kNaN;
};

// Circle in space: centre, unit normal of its plane, radius.
struct Circle3 {
  Eigen::Vector3d center{kNaN, kNaN, kNaN};
  Eigen::Vector3d normal{kNaN, kNaN, kNaN};
  double radius = kNaN;
};

// The closed interval [lo, hi] of one quantity, in that quantity's unit (a name ending in `_deg`
// means degrees). NaN until set.
struct Interval {
  double lo = kNaN;
  double hi = kNaN;
  [[nodiscard]] bool contains(double x) const { return lo <= x && x <= hi; }
};

// Line in space through `point` with unit `direction`.
struct Axis3 {
  Eigen::Vector3d point{kNaN, kNaN, kNaN};
  Eigen::Vector3d direction{kNaN, kNaN, kNaN};
};

// Fixes the sign of a plane: offset ≥ 0, ties broken by the largest normal component > 0.
Plane3 canonical_plane(const Eigen::Vector3d& normal, double offset);

}  // namespace arcid
