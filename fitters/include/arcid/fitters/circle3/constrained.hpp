#pragma once
#include "arcid/fitters/circle3_fit.hpp"

namespace arcid {

struct Circle3ConstrainedOptions {
  PlaneFitFn plane_fit = nullptr;  // nullptr: fit_plane_svd
  int max_iterations = 100;
  [[nodiscard]] OptionsError validate() const { return check_iteration_cap(max_iterations); }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
  }
};

// Sphere fit with the centre constrained to the fitted plane (dissertation §4.2 Step 2, eq. 11):
// minimise Σ e_i², e_i = ‖p_i − c‖² − R², subject to h(c) = n·c − offset = 0, by Gauss–Newton
// steps that each solve the KKT (Lagrange) system
//   [ J_sᵀJ_s  J_hᵀ ] [δ]   [ −J_sᵀe ]
//   [ J_h      0    ] [λ] = [ −h     ],   J_s rows [−2(p_i − c)ᵀ, −2R],  J_h = [nᵀ, 0]
// (the seed's eq. 11 up to the sign of its right-hand side and of λ). Solved on centred, scaled
// data, started from the centroid and the rms distance to it; a step that raises the cost is
// halved (at most 20 times). The objective is algebraic (Kåsa-like in the plane), so the fit is
// exact on exact data but biased under noise on short arcs. Needs 3 points.
Circle3Fit fit_circle3_constrained(Points3 points, const Circle3ConstrainedOptions& options = {});

}  // namespace arcid
