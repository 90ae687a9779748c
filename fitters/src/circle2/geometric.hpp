// The geometric objective F(a, b, R) = Σ(r_i − R)², r_i = ‖p_i − (a, b)‖ (internal; docs/methods.md
// §1.4), shared by the geometric fitters (lm, trust-region, landau) and their stopping rule.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"

namespace arcid::detail {

// Everything one pass over the points gives at θ = (a, b, R) in normalized coordinates. With
// unit vectors (ũ_i, ṽ_i) = (p_i − c)/r_i and g_i = r_i − R, the Jacobian rows of g are
// J_i = (−ũ_i, −ṽ_i, −1), so JᵀJ/n is the moment matrix [[⟨ũ²⟩, ⟨ũṽ⟩, ⟨ũ⟩], [⟨ũṽ⟩, ⟨ṽ²⟩, ⟨ṽ⟩],
// [⟨ũ⟩, ⟨ṽ⟩, 1]] and Jᵀg/n = −(⟨ũg⟩, ⟨ṽg⟩, ⟨g⟩) (Chernov's moment form: no n×3 Jacobian).
// A point at the centre (r_i = 0) has no direction; it gets ũ = ṽ = 0, a subgradient of r_i.
struct GeometricPass {
  double cost = 0;                                    // F = Σ g_i²
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Identity();  // JᵀJ / n
  Eigen::Vector3d jtg = Eigen::Vector3d::Zero();      // Jᵀg / n = ∇(F/2n)
};

GeometricPass geometric_pass(Points2 points, const Normalization2& normalization,
                             const Eigen::Vector3d& abR);

// The gradient stopping rule shared by every geometric fitter (docs/methods.md §1.4, §6: step-size
// rules stop early on slowly converging arcs). Converged when max_j |∂(F/2n)/∂θ_j| ≤
// tolerance · max(1, R) in normalized coordinates (rms spread 1). The gradient has units of
// length, and its rounding floor is ~ε·max(r_i) ≈ ε·R for large circles; hence the max(1, R).
inline bool gradient_converged(const Eigen::Vector3d& gradient, double radius, double tolerance) {
  return gradient.cwiseAbs().maxCoeff() <= tolerance * std::max(1.0, radius);
}

// Beyond this normalized radius a geometric iterate has run away towards a line (Chernov's
// "circle too big"); the same bound as run_circle2_fit's plausibility check.
bool runaway_circle(const Eigen::Vector3d& abR);

// A slow runaway never reaches that bound: along it F decreases towards the cost of the best
// straight line with a gradient ~ 1/R², which passes any gradient test at a large but finite R
// (Chernov's "W example" stops at R ≈ 1e4–1e5 from a Taubin start). A circle whose F is not below
// the total-least-squares line's Σ(distance)² is therefore no finite minimum: the fit is
// degenerate. One pass over the points.
bool no_better_than_line(Points2 points, const Normalization2& normalization, double cost);

// The total-least-squares line in normalized coordinates: it passes through the centroid (the
// origin), `normal` is the unit eigenvector of the smallest eigenvalue of the 2×2 scatter, and
// `cost` = Σ(distance)² = n·λ_min. One pass over the points.
struct TlsLine {
  Eigen::Vector2d normal{0.0, 1.0};
  double cost = 0;
};
TlsLine best_line(Points2 points, const Normalization2& normalization);

}  // namespace arcid::detail
