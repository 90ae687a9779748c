#include "arcid/fitters/rigid_fit.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <limits>

namespace arcid {

RigidFit fit_rigid(Points3 from, Points3 to) {
  RigidFit out;
  if (from.cols() < 3 || from.cols() != to.cols()) {
    out.summary = fit_failure(FitStatus::too_few_points, "a rigid fit needs 3 markers in each");
    return out;
  }
  if (!from.allFinite() || !to.allFinite()) {
    out.summary = fit_failure(FitStatus::non_finite_input, "a marker position is not finite");
    return out;
  }
  const Eigen::Vector3d x_mean = from.rowwise().mean(), y_mean = to.rowwise().mean();
  const Eigen::Matrix3Xd x = from.colwise() - x_mean, y = to.colwise() - y_mean;
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> shape(x);
  const Eigen::Vector3d s = shape.singularValues();
  out.condition = s[1] > 0.0 ? s[0] / s[1] : std::numeric_limits<double>::infinity();
  if (!(s[1] > 1e-10 * s[0])) {
    out.summary = fit_failure(FitStatus::degenerate_input, "collinear or coincident markers");
    return out;
  }
  const Eigen::Matrix3d H = x * y.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (V * U.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  out.rotation = V * d.asDiagonal() * U.transpose();
  out.translation = y_mean - out.rotation * x_mean;
  out.rms_residual = std::sqrt(
      ((out.rotation * from).colwise() + out.translation - to).colwise().squaredNorm().mean());
  out.summary = fit_success("closed form (SVD)", 0, out.rms_residual * out.rms_residual);
  return out;
}

}  // namespace arcid
