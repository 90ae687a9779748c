#pragma once
#include "arcid/fitters/plane_fit.hpp"

namespace arcid {

struct PlaneTsvdGnOptions {
  int max_iterations = 100;
  bool column_scaling = true;  // eq. 8
  // Singular values below relative_threshold·σ₁ are treated as zero (1/σ_j := 0 in eq. 9).
  // The scale gauge of (A,B,C,D) gives σ₄ at the rounding level (≈ 1e-16·σ₁); a direction with
  // σ_j < 1e-8·σ₁ (≈ √ε) would amplify the Jacobian's own rounding into the step by more than
  // 1/√ε, so it carries no information. Genuine directions of a plane fit on a 10° arc are
  // ~1e-2·σ₁, far above.
  double relative_threshold = 1e-8;
  [[nodiscard]] OptionsError validate() const {
    if (const OptionsError bad = check_iteration_cap(max_iterations)) return bad;
    if (!(relative_threshold >= 0.0 && relative_threshold < 1.0)) {
      return "relative_threshold must be in [0, 1)";
    }
    return std::nullopt;
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
    visit("column_scaling", column_scaling);
    visit("relative_threshold", relative_threshold);
  }
};

// Gauss–Newton plane fit whose step is the truncated-SVD solution of eq. 9 of the dissertation
// (§4.2, identifiability (ii), "zeroing small singular values"; Hollerbach & Wampler, IJRR 15
// (1996) 573): with the column-scaled Jacobian J H = U Σ Vᵀ,
//   Δx = H Σ_{σ_j > τ} (u_jᵀ Δf / σ_j) v_j,   Δf = −d,
// on the distances d_i of eq. 10. The 4th singular value vanishes by construction (d_i is
// homogeneous of degree 0 in (A,B,C,D)); the truncation drops exactly that gauge direction, so
// the step never moves along p and no renormalisation is needed inside the iteration. A step
// that raises the cost is halved (at most 20 times) as a safeguard. Same start as `lm`.
PlaneFit fit_plane_tsvd_gn(Points3 points, const PlaneTsvdGnOptions& options = {});

}  // namespace arcid
