#include "arcid/core/lines.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace arcid {

std::string_view to_string(LinePairKind kind) {
  switch (kind) {
    case LinePairKind::skew:
      return "skew";
    case LinePairKind::intersecting:
      return "intersecting";
    case LinePairKind::parallel:
      return "parallel";
    case LinePairKind::coincident:
      return "coincident";
  }
  return "unknown";
}

double angle_between_lines(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), std::abs(u.dot(v)));
}

double distance_to_line(const Eigen::Vector3d& p, const Axis3& line) {
  return line.direction.normalized().cross(Eigen::Vector3d(p - line.point)).norm();
}

CommonNormal common_normal(const Axis3& first, const Axis3& second, double parallel_tolerance,
                           double intersect_tolerance) {
  const Eigen::Vector3d u = first.direction.normalized();
  const Eigen::Vector3d v = second.direction.normalized();
  const Eigen::Vector3d w = second.point - first.point;
  const Eigen::Vector3d cross = u.cross(v);
  const double sin_angle = cross.norm();
  CommonNormal cn;
  cn.angle = std::atan2(sin_angle, u.dot(v));
  const double scale = std::max({1.0, first.point.norm(), second.point.norm()});
  if (sin_angle <= parallel_tolerance) {
    cn.foot_first = first.point;
    cn.foot_second = second.point - v * v.dot(w);  // projection of first.point onto line 2
    cn.distance = (cn.foot_second - cn.foot_first).norm();
    cn.kind = cn.distance <= intersect_tolerance * scale ? LinePairKind::coincident
                                                         : LinePairKind::parallel;
    return cn;
  }
  // Closest points p1 + s·u and p2 + t·v: solve the 2×2 normal equations in closed form
  // (well conditioned once the lines are not parallel: the determinant is sin²(angle)).
  const double b = u.dot(v);
  const double d = u.dot(w);
  const double e = v.dot(w);
  const double denom = 1.0 - b * b;
  const double s = (d - b * e) / denom;
  const double t = (b * d - e) / denom;
  cn.foot_first = first.point + s * u;
  cn.foot_second = second.point + t * v;
  cn.distance = std::abs(w.dot(cross)) / sin_angle;
  cn.kind =
      cn.distance <= intersect_tolerance * scale ? LinePairKind::intersecting : LinePairKind::skew;
  return cn;
}

DhStep dh_from_lines(const DhFrame& frame, const Axis3& next_axis, double parallel_tolerance,
                     double intersect_tolerance) {
  const Eigen::Vector3d z0 = frame.z.normalized();
  const Eigen::Vector3d z1 = next_axis.direction.normalized();
  const CommonNormal cn = common_normal(Axis3{frame.origin, z0}, Axis3{next_axis.point, z1},
                                        parallel_tolerance, intersect_tolerance);
  DhStep step;
  step.kind = cn.kind;
  Eigen::Vector3d x1 = frame.x;
  Eigen::Vector3d foot0 = cn.foot_first;
  switch (cn.kind) {
    case LinePairKind::skew: {
      // Along z0 × z1 (exact direction), oriented from line i to line i+1: the difference of
      // the two feet alone loses its direction when the lines nearly intersect.
      const Eigen::Vector3d n = z0.cross(z1).normalized();
      x1 = n.dot(cn.foot_second - cn.foot_first) < 0.0 ? Eigen::Vector3d(-n) : n;
      break;
    }
    case LinePairKind::parallel:
      x1 = (cn.foot_second - cn.foot_first).normalized();
      break;
    case LinePairKind::intersecting:
      x1 = z0.cross(z1).normalized();
      break;
    case LinePairKind::coincident:
      foot0 = frame.origin;
      break;
  }
  // Remove any component along z0 left by rounding so that the frame stays orthonormal.
  x1 = (x1 - z0 * z0.dot(x1)).normalized();
  step.parameters.theta = std::atan2(frame.x.cross(x1).dot(z0), frame.x.dot(x1));
  step.parameters.d = z0.dot(foot0 - frame.origin);
  step.parameters.a = x1.dot(cn.foot_second - foot0);
  step.parameters.alpha = std::atan2(z0.cross(z1).dot(x1), z0.dot(z1));
  step.next.origin = foot0 + step.parameters.a * x1;
  step.next.x = x1;
  step.next.z = z1;
  return step;
}

}  // namespace arcid
