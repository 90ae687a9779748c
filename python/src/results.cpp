#include "results.hpp"

#include "arcid/core/residuals.hpp"
#include "arrays.hpp"

namespace arcid::py_binding {
namespace {

py::dict axis_dict(const Axis3& axis) {
  py::dict d;
  d["point"] = vector_array(axis.point);
  d["direction"] = vector_array(axis.direction);
  return d;
}

py::dict dh_dict(const DhParameters& p) {
  py::dict d;
  d["theta"] = p.theta;
  d["d"] = p.d;
  d["a"] = p.a;
  d["alpha"] = p.alpha;
  return d;
}

py::dict estimate_dict(const AxisEstimate& e) {
  py::dict d = summary_dict(e.fit.summary);
  d["center"] = vector_array(e.fit.circle.center);
  d["normal"] = vector_array(e.fit.circle.normal);
  d["radius"] = e.fit.circle.radius;
  d["axis"] = axis_dict(e.axis);
  d["covariance"] = matrix_array(e.covariance);
  d["noise_sigma"] = e.noise_sigma;
  d["direction_sd"] = e.direction_sd;
  d["point_sd"] = e.point_sd;
  d["condition_number"] = e.observability.condition_number;
  return d;
}

// The rms of `residuals()` when the fit wrote an estimate for some points, else NaN.
template <typename Residuals>
double rms_if_written(const FitSummary& summary, Eigen::Index points, Residuals residuals) {
  return summary.output_written && points > 0 ? rms(residuals()) : kNaN;
}

}  // namespace

py::dict summary_dict(const FitSummary& s) {
  py::dict d;
  d["status"] = std::string(to_string(s.status));
  d["ok"] = s.ok();
  d["message"] = std::string(s.message);
  d["iterations"] = s.iterations;
  d["final_cost"] = s.final_cost;
  return d;
}

py::dict circle2_dict(const Circle2Fit& fit, Points2 points) {
  py::dict d = summary_dict(fit.summary);
  d["center"] = vector_array(fit.circle.center);
  d["radius"] = fit.circle.radius;
  d["rms_residual"] = rms_if_written(fit.summary, points.cols(),
                                     [&] { return circle_residuals(points, fit.circle); });
  return d;
}

py::dict plane_dict(const PlaneFit& fit, Points3 points) {
  py::dict d = summary_dict(fit.summary);
  d["normal"] = vector_array(fit.plane.normal);
  d["offset"] = fit.plane.offset;
  d["jacobian_rank"] = fit.jacobian_rank;
  d["rms_residual"] = rms_if_written(fit.summary, points.cols(),
                                     [&] { return plane_residuals(points, fit.plane); });
  return d;
}

py::dict circle3_dict(const Circle3Fit& fit, Points3 points) {
  py::dict d = summary_dict(fit.summary);
  d["center"] = vector_array(fit.circle.center);
  d["normal"] = vector_array(fit.circle.normal);
  d["radius"] = fit.circle.radius;
  py::dict plane;
  plane["normal"] = vector_array(fit.plane.normal);
  plane["offset"] = fit.plane.offset;
  d["plane"] = plane;
  const bool written = fit.summary.output_written && points.cols() > 0;
  d["axis"] = axis_dict(written ? axis_from_circle(fit.circle, points) : Axis3{});
  d["rms_residual"] = rms_if_written(fit.summary, points.cols(),
                                     [&] { return circle3_distances(points, fit.circle); });
  return d;
}

py::dict two_axis_dict(const TwoAxisIdentification& id) {
  py::dict d = summary_dict(id.summary);
  d["uaj"] = estimate_dict(id.uaj);
  d["stj"] = estimate_dict(id.stj);
  d["angle"] = id.angle;
  d["angle_sd"] = id.angle_sd;
  d["distance"] = id.distance;
  d["distance_sd"] = id.distance_sd;
  d["neutral_marker"] = vector_array(id.neutral_marker);
  py::dict base;
  base["origin"] = vector_array(id.base.origin);
  base["x"] = vector_array(id.base.x);
  base["z"] = vector_array(id.base.z);
  d["base"] = base;
  py::list dh, dh_sd;
  for (int k = 0; k < 2; ++k) {
    dh.append(dh_dict(id.dh[static_cast<std::size_t>(k)]));
    dh_sd.append(dh_dict(id.dh_sd[static_cast<std::size_t>(k)]));
  }
  d["dh"] = dh;
  d["dh_sd"] = dh_sd;
  return d;
}

}  // namespace arcid::py_binding
