#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2ThomasOptions {
  // false: power sums of the centred, scaled points (the default; numerically Kåsa's fit).
  // true: Thomas & Chan's raw power sums of the user's coordinates, exactly as published. Only
  // for showing their conditioning: the sums cancel catastrophically once the offset of the data
  // from the origin is large against its spread (docs/methods.md §2.9: at an offset of 1e5
  // with R = 1 the centre is off by ~1e2).
  bool raw_power_sums = false;
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("raw_power_sums", raw_power_sums);
  }
};

// Thomas & Chan: S. M. Thomas, Y. T. Chan, "A simple approach for the estimation of circular arc
// center and its radius", CVGIP 45 (1989) 362–370: minimise Σ(‖p_i − c‖² − R²)²
// (Kåsa's objective); ∂/∂R² = 0 gives R² = ⟨‖p_i − c‖²⟩, and the remaining 2×2 linear system
// a₁a + b₁b = c₁, a₂a + b₂b = c₂ in the power sums Σx, Σy, Σx², Σxy, Σy², Σx³, Σx²y, Σxy², Σy³
// is solved by Cramer's rule (docs/methods.md §2.9). Identical to Kåsa in exact arithmetic.
// Needs 3 points.
Circle2Fit fit_circle_thomas(Points2 points, const Circle2ThomasOptions& options = {});

}  // namespace arcid
