// Lines in space: the common normal of two lines and the standard Denavit-Hartenberg row that
// relates consecutive joint axes. Lengths are in the unit of the input; angles in radians.
//
// Convention (standard, distal D-H; KDL Frame::DH, Spong): frame i+1 is reached from frame i by
//   A_i = Rz(θ)·Tz(d)·Tx(a)·Rx(α)
// z_i is joint axis i, x_{i+1} is the common normal from z_i to z_{i+1}, a its length, d the
// offset along z_i from origin i to the foot of the common normal, θ the angle from x_i to x_{i+1}
// about z_i, α the angle from z_i to z_{i+1} about x_{i+1}.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "arcid/core/types.hpp"

namespace arcid {

struct DhParameters {
  double theta = 0.0;  // rad
  double d = 0.0;      // length unit of the input
  double a = 0.0;      // length unit of the input
  double alpha = 0.0;  // rad
};

enum class LinePairKind { skew, intersecting, parallel, coincident };

std::string_view to_string(LinePairKind kind);  // "skew", "intersecting", ...

struct CommonNormal {
  LinePairKind kind = LinePairKind::skew;
  Eigen::Vector3d foot_first;   // foot of the common normal on the first line
  Eigen::Vector3d foot_second;  // foot on the second line
  double distance = 0.0;        // ‖foot_second − foot_first‖ ≥ 0
  double angle = 0.0;           // angle between the directions, [0, π] (not modulo sign)
};

// Angle between two lines with directions u and v (any length, sign ignored): radians in
// [0, π/2]. atan2 keeps full accuracy near 0 and π/2, where acos/asin of a dot product lose it.
double angle_between_lines(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

// Distance of point p from a line (its direction need not be unit).
double distance_to_line(const Eigen::Vector3d& p, const Axis3& line);

// Relative tolerances: directions whose cross product is below `parallel_tolerance` are parallel;
// lines closer than `intersect_tolerance` × (scale of the line points) intersect. For parallel
// lines the common normal is not unique: the one through `first.point` is returned.
CommonNormal common_normal(const Axis3& first, const Axis3& second,
                           double parallel_tolerance = 1e-12, double intersect_tolerance = 1e-12);

// A D-H frame: origin, x axis and z axis (unit, orthogonal); y = z × x.
struct DhFrame {
  Eigen::Vector3d origin{0, 0, 0};
  Eigen::Vector3d x{1, 0, 0};
  Eigen::Vector3d z{0, 0, 1};
};

struct DhStep {
  DhParameters parameters;
  DhFrame next;  // frame i+1: z along `next_axis`, x along the common normal
  LinePairKind kind = LinePairKind::skew;
};

// The D-H row from frame i (whose z is joint axis i) to the joint axis `next_axis` (its direction
// sign is kept as z_{i+1}). Special cases: intersecting axes give a = 0 and x_{i+1} along
// z_i × z_{i+1}; parallel axes take the common normal through frame i's origin (d = 0);
// coincident axes keep x_{i+1} = x_i. The tolerances are those of common_normal.
DhStep dh_from_lines(const DhFrame& frame, const Axis3& next_axis,
                     double parallel_tolerance = 1e-12, double intersect_tolerance = 1e-12);

}  // namespace arcid
