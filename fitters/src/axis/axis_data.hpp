// The common prologue and epilogue of every joint-axis method (internal): validation, the
// proximal (and distal) poses, the distal markers in the proximal frame, normalization, and the
// sign and reference-point rules of axis_method.hpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/axis_method.hpp"

namespace arcid::detail {

// x_lab = R x_local + t, in normalized coordinates.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

struct AxisData {
  Normalization3 normalization;  // of the lab coordinates: x_n = (x − centroid)/scale
  int markers = 0;               // distal markers M
  std::vector<int> frames;       // the kept frames (indices into the input)
  // 3 × (kept·M): distal marker m at kept frame k in the proximal frame (normalized), column
  // k·M + m; NaN when missing.
  Eigen::Matrix3Xd local;
  std::vector<Pose> proximal;  // per kept frame (identity without proximal markers)
  std::vector<Pose> distal;    // per kept frame, pose-based methods only (reference: frame 0)
  Eigen::Vector3d reference;   // normalized, proximal frame
  std::vector<AxisDiagnostic> diagnostics;  // pose conditions

  [[nodiscard]] int kept() const { return static_cast<int>(frames.size()); }
  [[nodiscard]] auto v(int k, int m) const { return local.col(k * markers + m); }
  [[nodiscard]] bool present(int k, int m) const { return !std::isnan(local(0, k * markers + m)); }
  // The present observations of marker m (3 × count).
  [[nodiscard]] Eigen::Matrix3Xd observations(int m) const;
  // The distal segment's pose in the proximal frame at kept frame k (pose-based only).
  [[nodiscard]] Pose relative(int k) const;
};

// What a method needs from its input.
struct AxisNeeds {
  int min_markers = 1;      // distal markers
  bool pose_based = false;  // distal poses (frames with a missing distal marker are dropped)
};

// Fills `data`; a failure summary when the input cannot be used.
FitSummary prepare_axis_data(const AxisInput& input, const AxisNeeds& needs, AxisData& data);

// The same after the method's options check (`options_error`, its options' validate()): out of
// range, invalid_options with validate()'s message before the input is read.
FitSummary prepare_axis_data(const AxisInput& input, const AxisNeeds& needs,
                             const OptionsError& options_error, AxisData& data);

// The reported fit: `axis` (normalized, proximal frame) with the sign rule and the
// reference-point rule applied, mapped back to the input unit; the data's diagnostics appended.
AxisFit finish_axis(const AxisData& data, const Axis3& axis, const FitSummary& summary,
                    std::vector<AxisDiagnostic> diagnostics);

// The sign rule alone (normalized frame) and the point nearest the reference.
Eigen::Vector3d signed_direction(const AxisData& data, const Axis3& axis);
Eigen::Vector3d nearest_to(const Axis3& axis, const Eigen::Vector3d& reference);

// Lines in the normalized frame back to the input's.
Axis3 to_input_frame(const AxisData& data, const Axis3& axis);

// A failure: the summary and the data's diagnostics, no axis.
AxisFit failed_axis(const AxisData& data, const FitSummary& summary);

}  // namespace arcid::detail
