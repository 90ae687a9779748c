#include <Eigen/Geometry>

#include "../iteration.hpp"
#include "../scatter.hpp"
#include "run_plane_fit.hpp"

namespace arcid::detail {

Eigen::Vector4d three_point_plane(const Eigen::Matrix3Xd& points) {
  const Eigen::Vector3d p0 = points.col(0);
  Eigen::Index far = 0;
  (points.colwise() - p0).colwise().squaredNorm().maxCoeff(&far);
  const Eigen::Vector3d dir = (points.col(far) - p0).normalized();
  Eigen::Index off = 0;
  const Eigen::Matrix3Xd rel = points.colwise() - p0;
  (rel - dir * (dir.transpose() * rel)).colwise().squaredNorm().maxCoeff(&off);
  const Eigen::Vector3d n = dir.cross(points.col(off) - p0).normalized();
  Eigen::Vector4d abcd;
  abcd << n, -n.dot(p0);
  return abcd;
}

Eigen::VectorXd plane_distances(const Eigen::Matrix3Xd& points, const Eigen::Vector4d& abcd) {
  return ((abcd.head<3>().transpose() * points).array() + abcd[3]).matrix().transpose() /
         abcd.head<3>().norm();
}

PlaneIterate start_plane_iteration(const Eigen::Matrix3Xd& points) {
  PlaneIterate it;
  it.abcd = three_point_plane(points);
  it.distances = plane_distances(points, it.abcd);
  it.cost = it.distances.squaredNorm();
  it.converged = it.cost <= kPlaneExactCost;
  return it;
}

ScaledPlaneJacobian scaled_plane_jacobian(const Eigen::Matrix3Xd& points,
                                          const Eigen::Vector4d& abcd, bool column_scaling) {
  ScaledPlaneJacobian s;
  s.J = plane_jacobian(points, abcd);
  s.h = column_scaling ? column_scales(s.J) : Eigen::VectorXd::Ones(4);
  return s;
}

PlaneKernelResult finish_iterative_plane(const Eigen::Matrix3Xd& points,
                                         const Eigen::Vector4d& abcd, bool converged,
                                         std::string_view converged_message, int iterations,
                                         double cost, const ObservabilityOptions& jacobian) {
  PlaneKernelResult k;
  k.jacobian_rank = analyze_jacobian(plane_jacobian(points, abcd), jacobian).rank;
  k.abcd = abcd;
  k.summary = converged ? fit_success(converged_message, iterations, cost)
                        : fit_success("iteration limit reached", iterations, cost,
                                      FitStatus::max_iterations);
  return k;
}

Eigen::Matrix3d normalized_scatter(Points3 points, const Normalization3& normalization) {
  const double inv_scale = 1.0 / normalization.scale;
  const Eigen::Vector3d& m = normalization.centroid;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double x = (points(0, i) - m.x()) * inv_scale;
    const double y = (points(1, i) - m.y()) * inv_scale;
    const double z = (points(2, i) - m.z()) * inv_scale;
    sxx += x * x;
    sxy += x * y;
    sxz += x * z;
    syy += y * y;
    syz += y * z;
    szz += z * z;
  }
  Eigen::Matrix3d scatter;
  scatter << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  return scatter;
}

PlaneFit plane_from_kernel(const PlaneKernelResult& k, const Normalization3& norm) {
  PlaneFit out;
  out.jacobian_rank = k.jacobian_rank;
  const double g = k.abcd.head<3>().norm();
  if (!k.summary.output_written || !k.abcd.allFinite() || !(g > 0.0)) {
    out.summary = k.summary.output_written
                      ? fit_failure(FitStatus::numerical_failure, "plane normal vanished",
                                    k.summary.iterations)
                      : k.summary;
    return out;
  }
  // n·(x − m)/s = −D/g  ⇔  n·x = n·m − s·D/g.
  const Eigen::Vector3d n = k.abcd.head<3>() / g;
  out.plane = canonical_plane(n, n.dot(norm.centroid) - norm.scale * k.abcd[3] / g);
  out.summary = k.summary;
  return out;
}

}  // namespace arcid::detail
