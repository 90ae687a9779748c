#pragma once
#include "arcid/fitters/plane_fit.hpp"

namespace arcid {

struct PlaneLmOptions {
  int max_iterations = 100;
  // Column scaling of eq. 8 (h_i = 1/‖J_i‖). It changes the conditioning of each step, not the
  // minimiser: both settings converge to the same plane (tested).
  bool column_scaling = true;
  [[nodiscard]] OptionsError validate() const { return check_iteration_cap(max_iterations); }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
    visit("column_scaling", column_scaling);
  }
};

// Levenberg–Marquardt plane fit on the 4-parameter plane Ax + By + Cz + D = 0 (dissertation
// §4.2 Step 1): minimise Σ d_i² with the point–plane distances of eq. 10,
//   d_i = (A x_i + B y_i + C z_i + D) / √(A² + B² + C²),
// by the linearisation of eq. 7 with the identification Jacobian rows
// J_i = [∂d_i/∂A ∂d_i/∂B ∂d_i/∂C ∂d_i/∂D] and column scaling (eq. 8; the seed's ‖J_ki⁻¹‖ means
// 1/‖J_ki‖). The damping is Marquardt's (D. W. Marquardt, SIAM J. Appl. Math. 11 (1963) 431),
// applied to Newton's Hessian JᵀJ + Σ d_i ∇²d_i (closed form from Jᵀd and Σd_i²; Gauss–Newton's
// JᵀJ alone converges at the linear rate λ₁/λ₂ of the scatter, docs/methods.md §7.2–7.3).
// d is invariant to the scale of (A,B,C,D) (J·p = 0); the damping keeps each step defined and
// the iterate is renormalised to ‖p‖ = 1, which changes no residual. Started from the plane
// through three well-spread data points (the first, the farthest from it, and the farthest from
// their line), not from the SVD solution, so the iteration is independent of `svd`.
PlaneFit fit_plane_lm(Points3 points, const PlaneLmOptions& options = {});

}  // namespace arcid
