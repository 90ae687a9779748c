// Normalize → fit → denormalize (cf. PoseLib's normalize_points): subtract the centroid and divide
// by the rms distance from it, so algebraic fits see O(1) coordinates whatever the user's offset
// and units. Tolerances inside fitters are then relative by construction.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "arcid/core/types.hpp"

namespace arcid {

template <int Dim>
struct Normalization {
  Eigen::Matrix<double, Dim, 1> centroid = Eigen::Matrix<double, Dim, 1>::Zero();
  double scale = 1.0;  // rms distance of the points from the centroid (0 if all coincide)

  // x_normalized = (x − centroid) / scale
  Eigen::Matrix<double, Dim, Eigen::Dynamic> apply(
      const Eigen::Ref<const Eigen::Matrix<double, Dim, Eigen::Dynamic>>& points) const {
    return (points.colwise() - centroid) / scale;
  }
  Eigen::Matrix<double, Dim, 1> unapply(const Eigen::Matrix<double, Dim, 1>& normalized) const {
    return centroid + scale * normalized;
  }
};

using Normalization2 = Normalization<2>;
using Normalization3 = Normalization<3>;

// What the fitters' prologue needs from the points, gathered in one pass: the normalization
// (centroid and rms radius), the largest coordinate magnitude (for points_coincide) and whether
// every coordinate is finite. With a non-finite coordinate the normalization is meaningless.
template <int Dim>
struct PointScan {
  Normalization<Dim> normalization;
  double max_abs_coordinate = 0.0;
  bool all_finite = true;
};

// Sums are taken relative to the first point, so a large common offset does not cancel away the
// spread (the shift is at most the data's diameter). Exactness is not needed here: the same
// centroid and scale are used both ways.
template <int Dim>
PointScan<Dim> scan_points(
    const Eigen::Ref<const Eigen::Matrix<double, Dim, Eigen::Dynamic>>& points) {
  PointScan<Dim> scan;
  if (points.cols() == 0) return scan;
  const Eigen::Matrix<double, Dim, 1> origin = points.col(0);
  Eigen::Matrix<double, Dim, 1> sum = Eigen::Matrix<double, Dim, 1>::Zero();
  double sum_sq = 0.0;
  double max_abs = 0.0;
  bool finite = true;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Matrix<double, Dim, 1> d = points.col(i) - origin;
    sum += d;
    sum_sq += d.squaredNorm();
    for (int k = 0; k < Dim; ++k) {
      const double a = std::abs(points(k, i));
      finite &= a <= std::numeric_limits<double>::max();  // false for ±Inf and NaN
      max_abs = std::max(max_abs, a);
    }
  }
  const auto count = static_cast<double>(points.cols());
  Eigen::Matrix<double, Dim, 1> mean = sum / count;
  Normalization<Dim>& n = scan.normalization;
  n.centroid = origin + mean;
  n.scale = std::sqrt(std::max(0.0, sum_sq / count - mean.squaredNorm()));
  scan.max_abs_coordinate = max_abs;
  scan.all_finite = finite;
  // Squares of differences beyond ~1e154 overflow and below ~1e-154 leave the normal range
  // (coordinates ~1e±300 that still have a spread): then again in units of the largest
  // difference, which costs two more passes but only for such inputs.
  constexpr double kSafeSpreadLow = 1e-150, kSafeSpreadHigh = 1e150;
  if (!(n.scale >= kSafeSpreadLow && n.scale <= kSafeSpreadHigh)) {
    const double unit = (points.colwise() - origin).cwiseAbs().maxCoeff();
    if (!(unit > 0.0) || !std::isfinite(unit)) return scan;  // coincident, or overflow
    sum.setZero();
    sum_sq = 0.0;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Eigen::Matrix<double, Dim, 1> d = (points.col(i) - origin) / unit;
      sum += d;
      sum_sq += d.squaredNorm();
    }
    mean = sum / count;
    n.centroid = origin + unit * mean;
    n.scale = unit * std::sqrt(std::max(0.0, sum_sq / count - mean.squaredNorm()));
  }
  return scan;
}

// Centroid and rms radius of the points (see scan_points).
template <int Dim>
Normalization<Dim> compute_normalization(
    const Eigen::Ref<const Eigen::Matrix<double, Dim, Eigen::Dynamic>>& points) {
  return scan_points<Dim>(points).normalization;
}

// Maps a circle fitted in normalized coordinates back to the input frame.
inline Circle2 denormalize(const Circle2& c, const Normalization2& n) {
  return {n.unapply(c.center), c.radius * n.scale};
}

// Relative spread below which points count as coincident: the rms radius is then at the level of
// rounding error of the coordinates themselves (a few ulps of the largest magnitude).
bool points_coincide(double scale, double max_abs_coordinate);

}  // namespace arcid
