// Input validation shared by every fitter: count and finiteness, checked before any algebra.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "arcid/core/status.hpp"

namespace arcid {

// Returns a failure summary when there are fewer than `min_points` points or any non-finite
// coordinate; std::nullopt when the input may be fitted. For callers that already know both
// (e.g. from scan_points) without another pass over the points.
inline std::optional<FitSummary> check_points(Eigen::Index count, bool all_finite,
                                              Eigen::Index min_points) {
  if (count < min_points) {
    return fit_failure(FitStatus::too_few_points, "fewer points than the method needs");
  }
  if (!all_finite) {
    return fit_failure(FitStatus::non_finite_input, "a coordinate is NaN or infinite");
  }
  return std::nullopt;
}

// The same for `points` (one point per column).
template <typename Derived>
std::optional<FitSummary> check_points(const Eigen::MatrixBase<Derived>& points,
                                       Eigen::Index min_points) {
  if (points.cols() < min_points) return check_points(points.cols(), true, min_points);
  return check_points(points.cols(), points.allFinite(), min_points);
}

}  // namespace arcid
