// Input validation shared by every fitter: count and finiteness, checked before any algebra.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "arcid/core/status.hpp"

namespace arcid {

// Returns a failure summary when `points` (one point per column) has fewer than `min_points`
// columns or any non-finite coordinate; std::nullopt when the input may be fitted.
template <typename Derived>
std::optional<FitSummary> check_points(const Eigen::MatrixBase<Derived>& points,
                                       Eigen::Index min_points) {
  if (points.cols() < min_points) {
    return fit_failure(FitStatus::too_few_points, "fewer points than the method needs");
  }
  if (!points.allFinite()) {
    return fit_failure(FitStatus::non_finite_input, "a coordinate is NaN or infinite");
  }
  return std::nullopt;
}

}  // namespace arcid
