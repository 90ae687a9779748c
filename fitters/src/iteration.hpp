// Stopping and acceptance rules shared by the iterative fits (internal). The plane iterates live
// in normalized coordinates with ‖(A,B,C,D)‖ = O(1), so absolute thresholds are relative to the
// data's spread.
#pragma once

namespace arcid::detail {

// A step shorter than this (relative to ‖p‖) changes the plane by ~1e-12 of the spread, a
// thousand ulps: the iterate is converged to the accuracy the data's rounding allows.
inline constexpr double kPlaneStepTolerance = 1e-12;
// Σ d_i² below this (normalized units) means an rms distance under ~1e-15 of the spread per
// point: the points are coplanar to rounding and the current plane interpolates them.
inline constexpr double kPlaneExactCost = 1e-28;

// Relative rounding of Σ d_i² itself (a sum of m squares: ~m·ε, with a margin). Near the minimum a
// step of δ changes the cost by only ~σ²δ², below this noise once δ ≲ √ε: comparing costs can
// then not tell a better iterate from a worse one, so a step is accepted unless it raises the cost
// by more than this, and termination is decided by the gradient or the step, which are accurate.
inline constexpr double kCostRounding = 1e-13;

inline bool acceptable_cost(double trial, double current) {
  return trial <= current * (1.0 + kCostRounding);
}

}  // namespace arcid::detail
