#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

struct AxisTwoAxisOptions {
  int max_iterations = 500;  // per start, screening included; status max_iterations when hit
  // max_iterations ≥ 1.
  [[nodiscard]] OptionsError validate() const { return check_iteration_cap(max_iterations); }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
  }
};

// The simultaneous two-revolute (2R) fit in the manner of van den Bogert, Smith & Nigg 1994,
// J Biomech 27:1477 (cf. Reinbolt et al. 2005, J Biomech 38:621): distal marker m at kept frame
// k, in the proximal frame, is modelled as
//   v̂_mk = Rot(L1, θ1_k) · Rot(L2, θ2_k) · G · y_m,
// with L1 the proximal joint's axis (fixed in the proximal frame), L2 the distal joint's axis
// at the reference frame, G a rigid motion and y_m the marker's position at the reference frame.
// Geometry: L1 and L2 (4 each: a direction and a point in the plane normal to its start
// direction), G (6); the joint angles are free per frame and fixed at 0 at the reference frame,
// which removes the two angle offsets: 14 − 2 = 12 identifiable geometric parameters. Minimises
// Σ ‖v̂_mk − v_mk‖² with Ceres Levenberg–Marquardt (analytic derivatives, one residual block per
// frame, G's rotation a unit quaternion); the per-frame angles are eliminated in each step by the
// Schur complement (DENSE_SCHUR), the inner solve of the nested formulation. Stops at a relative
// cost change of 1e-10 (about 2e-4 standard errors on noisy data; never reached early on exact
// data) or a gradient or step of 1e-14 (normalized).
//
// Starts [derived, docs/axis-methods.md]: for a 2R chain a1ᵀ R_k a2 is the same for every frame
// (R_k the distal rotation in the proximal frame), so vec(a1 a2ᵀ) spans the null space of the
// rows vec(R_k − R_0)ᵀ when both joints move; its rank-1 factors give both directions, the
// angles follow in closed form and the axis points by linear least squares. Further starts
// replace either direction by the sara and the mfha axis. Each start runs 20 iterations and the
// lowest cost goes on to convergence (the 2R cost has local minima, but a start that trails after
// 20 iterations rarely wins; finishing every start cost 6× as much). Needs ≥ 3
// non-collinear distal markers and ≥ 9 kept frames; degenerate_input when the motion does not
// move both joints (the null space is not one-dimensional).
//
// Output: axis = L1, second = L2 with its D-H row (axis_method.hpp). Signs: each direction such
// that its joint angle at the last kept frame is ≥ its angle at the first (ties: largest
// component positive). rms_residual: rms ‖v̂ − v‖ (input unit). Diagnostics: excitation (the
// null space's s₈/s₁: small when a joint hardly moves), starts (tried), best_start.
// invalid_options (input unread) when options.validate() fails.
AxisFit fit_axis_two_axis(const AxisInput& input, const AxisTwoAxisOptions& options = {});

}  // namespace arcid
