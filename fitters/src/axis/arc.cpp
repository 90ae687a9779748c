#include "arcid/fitters/axis/arc.hpp"

#include "arcid/core/residuals.hpp"
#include "axis_data.hpp"

namespace arcid {

AxisFit fit_axis_arc(const AxisInput& input, const PlaneFitFn& plane_fit,
                     const Circle3FitFn& circle_fit) {
  detail::AxisData data;
  if (const FitSummary s = detail::prepare_axis_data(input, {}, data); !s.ok()) {
    return detail::failed_axis(data, s);
  }
  if (input.marker < 0 || input.marker >= data.markers) {
    return detail::failed_axis(
        data, fit_failure(FitStatus::too_few_points, "the arc's marker is not in the input"));
  }
  const Eigen::Matrix3Xd points = data.observations(input.marker);
  const Circle3Fit fit = circle_fit(points, plane_fit);
  if (!fit.summary.output_written) return detail::failed_axis(data, fit.summary);
  const double scale = data.normalization.scale;
  return detail::finish_axis(
      data, {fit.circle.center, fit.circle.normal}, fit.summary,
      {{"radius", fit.circle.radius * scale},
       {"rms_distance", rms(circle3_distances(points, fit.circle)) * scale}});
}

}  // namespace arcid
