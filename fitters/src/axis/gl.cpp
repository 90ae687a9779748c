#include "arcid/fitters/axis/gl.hpp"

#include "axis_data.hpp"
#include "sphere_system.hpp"

namespace arcid {
AxisFit fit_axis_gl(const AxisInput& input) {
  detail::AxisData data;
  detail::SphereSystem system;
  if (const FitSummary s = detail::prepare_sphere_system(input, std::nullopt, data, system);
      !s.ok()) {
    return detail::failed_axis(data, s);
  }
  const Eigen::Vector3d c = detail::hinge_centre(system, system.b);
  return detail::finish_axis(
      data, {c, system.axis},
      fit_success("closed form (A's smallest eigenvector, axis-removed pseudo-inverse)", 0,
                  detail::sphere_cost(system, c)),
      {{"hinge_index", detail::hinge_index(system)}});
}

}  // namespace arcid
