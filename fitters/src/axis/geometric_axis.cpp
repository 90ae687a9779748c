#include "arcid/fitters/axis/geometric_axis.hpp"

#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>

#include <cmath>

#include "arcid/fitters/axis/bcls.hpp"
#include "axis_data.hpp"
#include "ceres_solver.hpp"

namespace arcid {
namespace {

// Residuals (h, ρ − r) of one observation; parameters c (3), a (3, unit), r (1), d (1).
class CircleAboutAxis final : public ceres::SizedCostFunction<2, 3, 3, 1, 1> {
 public:
  explicit CircleAboutAxis(const Eigen::Vector3d& v) : v_(v) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> c(parameters[0]);
    const Eigen::Map<const Eigen::Vector3d> a(parameters[1]);
    const Eigen::Vector3d w = v_ - c;
    const double along = a.dot(w);
    const Eigen::Vector3d radial = w - along * a;
    const double rho = radial.norm();
    residuals[0] = along - parameters[3][0];
    residuals[1] = rho - parameters[2][0];
    if (jacobians == nullptr) return true;
    // On the axis (ρ = 0) the radial direction is undefined: its derivatives are taken as 0.
    const Eigen::Vector3d u = rho > 0.0 ? Eigen::Vector3d(radial / rho) : Eigen::Vector3d::Zero();
    if (jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> J(jacobians[0]);
      J.row(0) = -a.transpose();
      J.row(1) = -u.transpose();
    }
    if (jacobians[1] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> J(jacobians[1]);
      J.row(0) = w.transpose();
      J.row(1) = -along * u.transpose();
    }
    if (jacobians[2] != nullptr) {
      jacobians[2][0] = 0.0;
      jacobians[2][1] = -1.0;
    }
    if (jacobians[3] != nullptr) {
      jacobians[3][0] = -1.0;
      jacobians[3][1] = 0.0;
    }
    return true;
  }

 private:
  Eigen::Vector3d v_;
};

}  // namespace

AxisFit fit_axis_geometric(const AxisInput& input, const AxisGeometricOptions& options) {
  detail::AxisData data;
  if (const FitSummary s = detail::prepare_axis_data(input, {}, options.validate(), data);
      !s.ok()) {
    return detail::failed_axis(data, s);
  }
  const AxisFit start = fit_axis_bcls(input);
  if (!start.summary.output_written) return detail::failed_axis(data, start.summary);
  const Normalization3& norm = data.normalization;
  Eigen::Vector3d a = start.axis.direction;
  const Eigen::Vector3d p0 = (start.axis.point - norm.centroid) / norm.scale;

  std::vector<Eigen::Matrix3Xd> markers;
  for (int m = 0; m < data.markers; ++m) {
    Eigen::Matrix3Xd v = data.observations(m);
    if (v.cols() >= 3) markers.push_back(std::move(v));
  }
  if (markers.empty()) {
    return detail::failed_axis(
        data, fit_failure(FitStatus::too_few_points, "no marker is seen in three frames"));
  }
  const auto m_count = markers.size();
  Eigen::Vector3d c = p0 + a * a.dot(markers[0].rowwise().mean() - p0);
  std::vector<double> radius(m_count), offset(m_count);
  for (std::size_t m = 0; m < m_count; ++m) {
    const Eigen::Matrix3Xd w = markers[m].colwise() - c;
    const Eigen::RowVectorXd along = a.transpose() * w;
    offset[m] = m == 0 ? 0.0 : along.mean();
    radius[m] = (w - a * along).colwise().norm().mean();
  }
  ceres::Problem problem;
  for (std::size_t m = 0; m < m_count; ++m) {
    for (Eigen::Index k = 0; k < markers[m].cols(); ++k) {
      problem.AddResidualBlock(new CircleAboutAxis(markers[m].col(k)), nullptr, c.data(), a.data(),
                               &radius[m], &offset[m]);
    }
  }
  problem.SetParameterBlockConstant(&offset[0]);
  problem.SetManifold(a.data(), new ceres::SphereManifold<3>());
  ceres::Solver::Summary summary;
  ceres::Solve(detail::least_squares_options(ceres::DENSE_QR, options.max_iterations), &problem,
               &summary);
  const int iterations = detail::iterations_of(summary);
  if (!summary.IsSolutionUsable() || summary.termination_type == ceres::FAILURE) {
    return detail::failed_axis(
        data, fit_failure(FitStatus::numerical_failure, "Ceres failed", iterations));
  }
  const double cost = 2.0 * summary.final_cost;  // Ceres reports ½Σr²
  const double observations = static_cast<double>(summary.num_residuals) / 2.0;
  return detail::finish_axis(
      data, {c, a.normalized()},
      summary.termination_type == ceres::CONVERGENCE
          ? fit_success("converged (Ceres LM, orthogonal distances)", iterations, cost)
          : fit_success("iteration limit reached", iterations, cost, FitStatus::max_iterations),
      {{"rms_distance", std::sqrt(cost / observations) * norm.scale}});
}

}  // namespace arcid
