#include "axis_data.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "arcid/fitters/rigid_fit.hpp"

namespace arcid::detail {
namespace {

// A position is missing when all three coordinates are NaN; anything else non-finite is invalid.
bool invalid(const Eigen::Vector3d& p) { return !p.allFinite() && !p.array().isNaN().all(); }
bool missing(const Eigen::Vector3d& p) { return p.array().isNaN().all(); }

bool any_invalid(const MarkerTrajectories& t) {
  for (Eigen::Index i = 0; i < t.positions.cols(); ++i) {
    if (invalid(t.positions.col(i))) return true;
  }
  return false;
}

bool frame_complete(const MarkerTrajectories& t, int f) {
  for (int m = 0; m < t.markers(); ++m) {
    if (missing(t.at(f, m))) return false;
  }
  return true;
}

}  // namespace

Eigen::Matrix3Xd AxisData::observations(int m) const {
  Eigen::Matrix3Xd p(3, kept());
  Eigen::Index n = 0;
  for (int k = 0; k < kept(); ++k) {
    if (present(k, m)) p.col(n++) = v(k, m);
  }
  p.conservativeResize(3, n);
  return p;
}

Pose AxisData::relative(int k) const {
  const Pose& P = proximal[k];
  const Pose& D = distal[k];
  return {P.R.transpose() * D.R, P.R.transpose() * (D.t - P.t)};
}

FitSummary prepare_axis_data(const AxisInput& input, const AxisNeeds& method, AxisData& data) {
  if (input.distal == nullptr) return fit_failure(FitStatus::too_few_points, "no distal markers");
  const MarkerTrajectories& distal = *input.distal;
  const MarkerTrajectories* proximal = input.proximal;
  data.markers = distal.markers();
  if (distal.markers() < method.min_markers) {
    return fit_failure(FitStatus::too_few_points, "fewer distal markers than the method needs");
  }
  if (proximal != nullptr && proximal->frames() != distal.frames()) {
    return fit_failure(FitStatus::degenerate_input,
                       "the distal and proximal trajectories have different frame counts");
  }
  if (proximal != nullptr && proximal->markers() < 3) {
    return fit_failure(FitStatus::too_few_points, "the proximal segment needs 3 markers");
  }
  if (any_invalid(distal) || (proximal != nullptr && any_invalid(*proximal)) ||
      (input.reference && !input.reference->allFinite())) {
    return fit_failure(FitStatus::non_finite_input,
                       "a coordinate is infinite, or NaN beside finite ones");
  }
  for (int f = 0; f < distal.frames(); ++f) {
    if (proximal != nullptr && !frame_complete(*proximal, f)) continue;
    if (method.pose_based && !frame_complete(distal, f)) continue;
    data.frames.push_back(f);
  }
  if (data.kept() < 2) {
    return fit_failure(FitStatus::too_few_points, "fewer than two usable frames");
  }
  // Normalization from the distal observations of the kept frames (lab).
  Eigen::Matrix3Xd lab(3, static_cast<Eigen::Index>(data.kept()) * data.markers);
  Eigen::Index n = 0;
  for (const int f : data.frames) {
    for (int m = 0; m < data.markers; ++m) {
      if (!missing(distal.at(f, m))) lab.col(n++) = distal.at(f, m);
    }
  }
  lab.conservativeResize(3, n);
  const PointScan<3> scan = scan_points<3>(lab);
  if (n == 0 || points_coincide(scan.normalization.scale, scan.max_abs_coordinate)) {
    return fit_failure(FitStatus::degenerate_input, "the distal observations coincide");
  }
  data.normalization = scan.normalization;
  const Normalization3& norm = data.normalization;
  const auto normalized = [&](const MarkerTrajectories& t, int f) {
    return Eigen::Matrix3Xd(norm.apply(t.frame(f)));
  };
  data.proximal.assign(data.frames.size(), Pose{});
  if (proximal != nullptr) {
    const Eigen::Matrix3Xd from = normalized(*proximal, data.frames[0]);
    for (int k = 1; k < data.kept(); ++k) {
      const RigidFit fit = fit_rigid(from, normalized(*proximal, data.frames[k]));
      if (k == 1) data.diagnostics.push_back({"proximal_pose_condition", fit.condition});
      if (!fit.summary.ok()) {
        return fit_failure(fit.summary.status, "the proximal markers give no pose");
      }
      data.proximal[k] = {fit.rotation, fit.translation};
    }
  }
  if (method.pose_based) {
    data.distal.assign(data.frames.size(), Pose{});
    const Eigen::Matrix3Xd from = normalized(distal, data.frames[0]);
    for (int k = 1; k < data.kept(); ++k) {
      const RigidFit fit = fit_rigid(from, normalized(distal, data.frames[k]));
      if (k == 1) data.diagnostics.push_back({"distal_pose_condition", fit.condition});
      if (!fit.summary.ok())
        return fit_failure(fit.summary.status, "the distal markers give no pose");
      data.distal[k] = {fit.rotation, fit.translation};
    }
  }
  data.local =
      Eigen::Matrix3Xd::Constant(3, static_cast<Eigen::Index>(data.kept()) * data.markers, kNaN);
  for (int k = 0; k < data.kept(); ++k) {
    const Pose& P = data.proximal[k];
    for (int m = 0; m < data.markers; ++m) {
      const Eigen::Vector3d x = distal.at(data.frames[k], m);
      if (!missing(x)) {
        data.local.col(k * data.markers + m) =
            P.R.transpose() * ((x - norm.centroid) / norm.scale - P.t);
      }
    }
  }
  if (input.reference) {
    data.reference = (*input.reference - norm.centroid) / norm.scale;
  } else {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int used = 0;
    for (int m = 0; m < data.markers; ++m) {
      const Eigen::Matrix3Xd p = data.observations(m);
      if (p.cols() == 0) continue;
      sum += p.rowwise().mean();
      ++used;
    }
    data.reference = sum / used;
  }
  return fit_success("prepared", 0, kNaN);
}

FitSummary prepare_axis_data(const AxisInput& input, const AxisNeeds& needs,
                             const OptionsError& options_error, AxisData& data) {
  if (options_error) return fit_failure(FitStatus::invalid_options, *options_error);
  return prepare_axis_data(input, needs, data);
}

Eigen::Vector3d signed_direction(const AxisData& data, const Axis3& axis) {
  const Eigen::Vector3d d = axis.direction.normalized();
  double turn = 0.0;
  for (int k = 0; k + 1 < data.kept(); ++k) {
    for (int m = 0; m < data.markers; ++m) {
      if (!data.present(k, m) || !data.present(k + 1, m)) continue;
      turn += (data.v(k, m) - axis.point).cross(data.v(k + 1, m) - axis.point).dot(d);
    }
  }
  if (turn < 0.0) return -d;
  if (turn > 0.0) return d;
  Eigen::Index largest = 0;
  d.cwiseAbs().maxCoeff(&largest);
  return d[largest] < 0.0 ? Eigen::Vector3d(-d) : d;
}

Eigen::Vector3d nearest_to(const Axis3& axis, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d d = axis.direction.normalized();
  return axis.point + d * d.dot(reference - axis.point);
}

Axis3 to_input_frame(const AxisData& data, const Axis3& axis) {
  return {data.normalization.unapply(axis.point), axis.direction};
}

AxisFit failed_axis(const AxisData& data, const FitSummary& summary) {
  AxisFit fit;
  fit.summary = summary;
  fit.summary.output_written = false;
  fit.diagnostics = data.diagnostics;
  return fit;
}

AxisFit finish_axis(const AxisData& data, const Axis3& axis, const FitSummary& summary,
                    std::vector<AxisDiagnostic> diagnostics) {
  AxisFit fit;
  fit.summary = summary;
  fit.diagnostics = data.diagnostics;
  fit.diagnostics.insert(fit.diagnostics.end(), diagnostics.begin(), diagnostics.end());
  if (!summary.output_written) return fit;
  Axis3 out{nearest_to(axis, data.reference), signed_direction(data, axis)};
  if (!out.point.allFinite() || !out.direction.allFinite()) {
    fit.summary = fit_failure(FitStatus::numerical_failure, "the axis is not finite");
    return fit;
  }
  fit.axis = to_input_frame(data, out);
  return fit;
}

}  // namespace arcid::detail
