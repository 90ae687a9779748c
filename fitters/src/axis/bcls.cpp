#include "arcid/fitters/axis/bcls.hpp"

#include <cmath>

#include "axis_data.hpp"
#include "sphere_system.hpp"

namespace arcid {
AxisFit fit_axis_bcls(const AxisInput& input, const AxisBclsOptions& options) {
  detail::AxisData data;
  detail::SphereSystem system;
  if (const FitSummary s = detail::prepare_sphere_system(input, options.validate(), data, system);
      !s.ok()) {
    return detail::failed_axis(data, s);
  }
  Eigen::Vector3d c = detail::hinge_centre(system, system.b);
  double sigma2 = 0.0;
  int iterations = 0;
  bool converged = false;
  while (iterations < options.max_iterations && !converged) {
    ++iterations;
    double sum_sigma2 = 0.0;
    Eigen::Vector3d sum_offset = Eigen::Vector3d::Zero();
    for (const auto& v : system.markers) {
      const Eigen::ArrayXd d = (v.colwise() - c).colwise().squaredNorm().transpose().array();
      const double u2 = d.mean();
      sum_sigma2 +=
          u2 > 0.0 ? (d - u2).square().sum() / (4.0 * static_cast<double>(d.size()) * u2) : 0.0;
      sum_offset += v.rowwise().mean() - c;
    }
    sigma2 = sum_sigma2 / static_cast<double>(system.markers.size());
    const Eigen::Vector3d next = detail::hinge_centre(system, system.b - 2.0 * sigma2 * sum_offset);
    converged = (next - c).norm() <= options.tolerance;
    c = next;
  }
  const std::vector<AxisDiagnostic> diagnostics{
      {"hinge_index", detail::hinge_index(system)},
      {"noise_sigma", std::sqrt(sigma2) * data.normalization.scale}};
  const double cost = detail::sphere_cost(system, c);
  return detail::finish_axis(
      data, {c, system.axis},
      converged
          ? fit_success("bias compensation converged", iterations, cost)
          : fit_success("iteration limit reached", iterations, cost, FitStatus::max_iterations),
      diagnostics);
}

}  // namespace arcid
