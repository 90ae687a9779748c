#pragma once
#include "arcid/fitters/circle3_fit.hpp"

namespace arcid {

struct Circle3Geometric3dOptions {
  PlaneFitFn plane_fit = nullptr;  // plane of the starting fit; nullptr: fit_plane_svd
  Circle2FitFn start = nullptr;    // 2D fit of the starting projected fit; nullptr: hyper
  int max_iterations = 2000;       // Newton iterations (5–7 on a 60° arc; hundreds on flat ones)
  [[nodiscard]] OptionsError validate() const { return check_iteration_cap(max_iterations); }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
  }
};

// The maximum-likelihood circle in space under i.i.d. isotropic Gaussian noise: minimise the sum
// of squared orthogonal distances of the points to the circle,
//   Σ_i dist(p_i, C)² = Σ_i h_i² + (ρ_i − R)²,   h_i = n·(p_i − c),  ρ_i = ‖p_i − c − h_i n‖,
// over centre c, unit normal n and radius R (the 3D analogue of the geometric circle fit;
// cf. Chernov, "Circular and Linear Regression", 2010, ch. 4, and the point–circle distance of
// D. Eberly, "Distance to Circles in 3D", Geometric Tools 2017). None of the seed's methods
// minimises this; it is the reference the others are judged by. Solved on centred, scaled data by
// a damped Newton iteration (Levenberg–Marquardt schedule, Jacobi-scaled exact Hessian) with two
// residuals (h_i, ρ_i − R) per point; each step turns n in its tangent plane (2 degrees of
// freedom, no gauge), and the gradient and Hessian are sums accumulated in one pass over the
// points (docs/methods.md §8.3). Stops when max|∇(F/2n)| ≤ 1e-12·max(1, R) in normalized units or
// when no step decreases F in floating point. Started from projected:hyper (or `start`) on the
// plane the prologue fitted. A result no better than the best straight
// line in space (a runaway from a start on the wrong side of a flat sample: docs/methods.md §2.12)
// is retried once from projected:chernov-lesort; if that is no better either, degenerate_input.
// Needs 3 points.
Circle3Fit fit_circle3_geometric3d(Points3 points, const Circle3Geometric3dOptions& options = {});

}  // namespace arcid
