#pragma once

#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

struct AxisMfhaOptions {
  // Pairs rotating less than this are skipped: a helical axis's position error grows like
  // cot(φ/2)·noise, so small rotations carry no position information (1°, the flag of Ancillao
  // et al. 2022 for unreliable finite helical axes).
  double min_angle = kRadiansPerDegree;
  // min_angle in (0, π]: at 0 a pair that does not rotate would enter with n = 0/0, and no pair
  // rotates by more than π.
  [[nodiscard]] OptionsError validate() const {
    if (!(min_angle > 0.0 && min_angle <= std::numbers::pi)) return "min_angle must be in (0, pi]";
    return std::nullopt;
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("min_angle", min_angle);
  }
};

// Mean finite helical axis, Ehrig & Heller 2019, J Biomech 84:4 (weights w = sin²(φ/2), all
// frame pairs). For each pair (i, j) of kept frames, the distal displacement in the proximal
// frame R = R_j R_iᵀ, v = t_j − R t_i has the finite helical axis (Spoor & Veldpaus 1980,
// J Biomech 13:391): φ = atan2(½‖vee(R − Rᵀ)‖, ½(tr R − 1)), n = vee(R − Rᵀ)/(2 sin φ) (from
// R + Rᵀ when φ > π/2, where that loses accuracy), point s = ½(v − (n·v)n) + ½cot(φ/2) n × v.
// Direction: the principal eigenvector of Σ w n nᵀ (sign-free); point: the weighted least-squares
// point nearest all pair axes, (Σ w (I − n nᵀ))⁺ Σ w s with the axis direction removed. O(N²)
// pairs. Equals sara's direction for two frames (one pair). Needs ≥ 3 non-collinear distal
// markers; degenerate_input when no pair rotates by min_angle. Diagnostics: pairs (used),
// mean_angle (rad, weighted by w). invalid_options (input unread) when options.validate() fails.
AxisFit fit_axis_mfha(const AxisInput& input, const AxisMfhaOptions& options = {});

}  // namespace arcid
