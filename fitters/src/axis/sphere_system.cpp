#include "sphere_system.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace arcid::detail {

FitSummary build_sphere_system(const AxisData& data, SphereSystem& s) {
  for (int m = 0; m < data.markers; ++m) {
    Eigen::Matrix3Xd v = data.observations(m);
    if (v.cols() < 2) continue;
    const double n = static_cast<double>(v.cols());
    const Eigen::Vector3d mean = v.rowwise().mean();
    const Eigen::Matrix3Xd w = v.colwise() - mean;  // centred: cov without cancellation
    const Eigen::RowVectorXd q = v.colwise().squaredNorm();
    s.A += 2.0 * (w * w.transpose()) / n;
    // mean(v q) − mean(v) mean(q) = mean((v − v̄) q) = mean(w (q − q̄)).
    s.b += w * (q.array() - q.mean()).matrix().transpose() / n;
    s.markers.push_back(std::move(v));
  }
  if (s.markers.empty()) {
    return fit_failure(FitStatus::too_few_points, "no marker is seen in two frames");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s.A);
  s.eigenvalues = eig.eigenvalues();
  s.eigenvectors = eig.eigenvectors();
  s.axis = s.eigenvectors.col(0);
  // Normalized data: trace A ≤ 2M, so 1e-24 M is rounding only.
  if (!(s.eigenvalues[2] > 1e-24 * static_cast<double>(data.markers))) {
    return fit_failure(FitStatus::degenerate_input, "no motion: every marker stands still");
  }
  if (!(s.eigenvalues[1] > 1e-10 * s.eigenvalues[2])) {
    return fit_failure(FitStatus::degenerate_input, "the markers move along a line");
  }
  return fit_success("closed form", 0, kNaN);
}

FitSummary prepare_sphere_system(const AxisInput& input, const OptionsError& options_error,
                                 AxisData& data, SphereSystem& system) {
  if (const FitSummary s = prepare_axis_data(input, {}, options_error, data); !s.ok()) return s;
  return build_sphere_system(data, system);
}

Eigen::Vector3d hinge_centre(const SphereSystem& s, const Eigen::Vector3d& rhs) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 1; i < 3; ++i) {
    c += s.eigenvectors.col(i) * (s.eigenvectors.col(i).dot(rhs) / s.eigenvalues[i]);
  }
  return c;
}

double hinge_index(const SphereSystem& s) {
  return std::max(0.0, s.eigenvalues[0]) / s.eigenvalues[2];
}

double sphere_cost(const SphereSystem& s, const Eigen::Vector3d& c) {
  double cost = 0.0;
  for (const auto& v : s.markers) {
    const Eigen::ArrayXd d = (v.colwise() - c).colwise().squaredNorm().transpose().array();
    cost += (d - d.mean()).square().sum();
  }
  return cost;
}

}  // namespace arcid::detail
