#include "arcid/core/residuals.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace arcid {

Eigen::VectorXd circle_residuals(Points2 points, const Circle2& circle) {
  return (points.colwise() - circle.center).colwise().norm().transpose().array() - circle.radius;
}

Eigen::VectorXd plane_residuals(Points3 points, const Plane3& plane) {
  return (plane.normal.transpose() * points).transpose().array() - plane.offset;
}

Eigen::VectorXd circle3_distances(Points3 points, const Circle3& circle) {
  const Eigen::Vector3d n = circle.normal.normalized();
  Eigen::VectorXd d(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d v = points.col(i) - circle.center;
    const double h = n.dot(v);
    const double rho = (v - h * n).norm();
    d[i] = std::hypot(h, rho - circle.radius);
  }
  return d;
}

Eigen::VectorXd axis_distances(Points3 points, const Axis3& axis) {
  const Eigen::Vector3d u = axis.direction.normalized();
  Eigen::VectorXd d(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    d[i] = u.cross(Eigen::Vector3d(points.col(i) - axis.point)).norm();
  }
  return d;
}

double rms(const Eigen::Ref<const Eigen::VectorXd>& residuals) {
  if (residuals.size() == 0) return kNaN;
  return std::sqrt(residuals.squaredNorm() / static_cast<double>(residuals.size()));
}

}  // namespace arcid
