#pragma once
#include <Eigen/Core>

#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2KarimakiOptions {
  // Apply Karimäki's first-order correction for the factor (1 + ρd)² that the closed form drops
  // from χ² = Σε²: one Gauss–Newton step with the error matrix towards the minimum of χ². With
  // ε = ½ρ(‖p − c‖² − R²) that χ² is Pratt's objective, so the corrected fit lands close to
  // Pratt's (checked in tests/fitters/test_circle2_identities.cpp); all of these agree with the
  // geometric fit to first order in σ and differ at O(σ²).
  bool correction = true;
  // Noise standard deviation per coordinate, in input units, for the covariance (unit weights:
  // Cov = σ²·W⁻¹). NaN: estimated from the fit as σ̂² = χ²/(n − 3) (NaN when n = 3).
  double noise_sigma = kNaN;
  // noise_sigma NaN (estimate it) or finite and > 0.
  [[nodiscard]] OptionsError validate() const {
    if (!std::isnan(noise_sigma) && !finite_positive(noise_sigma)) {
      return "noise_sigma must be NaN (estimated) or finite and positive";
    }
    return std::nullopt;
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("correction", correction);
    visit("noise_sigma", noise_sigma);
  }
};

// Karimäki's parameters relative to a reference point O (input units and frame): signed
// curvature ρ (1/length; > 0 when the centre lies to the right of the direction of travel, i.e.
// the points run clockwise about it), direction
// φ (radians) of the tangent (cos φ, sin φ) at the point of closest approach (PCA) to O, pointing
// from the first point towards the last, and signed distance d of the PCA from O, so that
//   PCA = O + d·(sin φ, −cos φ),  centre = O + (d + 1/ρ)·(sin φ, −cos φ),  R = 1/|ρ|.
struct KarimakiParameters {
  Eigen::Vector2d reference{kNaN, kNaN};  // O: the data point with index ⌊n/3⌋, as in CIRCLF
  double rho = kNaN;
  double phi = kNaN;
  double d = kNaN;
  double sigma = kNaN;  // σ used for the covariances (given or estimated), input units
  // First-order covariance of (ρ, φ, d): σ²·W⁻¹, W the curvature matrix of χ² (Karimäki's error
  // matrix), and of (a, b, R) by the Jacobian of the centre/radius formulas above.
  Eigen::Matrix3d covariance_rho_phi_d = Eigen::Matrix3d::Constant(kNaN);
  Eigen::Matrix3d covariance_center_radius = Eigen::Matrix3d::Constant(kNaN);
};

struct KarimakiFit {
  Circle2Fit fit;
  KarimakiParameters parameters;  // NaN unless fit.summary.output_written
};

// Karimäki's fit: V. Karimäki, "Effective circle fitting for particle trajectories", Nucl.
// Instrum. Methods A 305 (1991) 187–191. With O-relative coordinates (x, y), r² = x² + y², the
// residual ε ≈ ½ρr² − (1 + ρd)(x sin φ − y cos φ) + ½ρd² + d is (1 + ρd) times
// κr² − x sin φ + y cos φ + δ, κ = ρ/(2(1 + ρd)), δ = d(1 + ½ρd)/(1 + ρd); dropping the factor
// gives a linear LS solved in closed form (docs/methods.md §2.2):
//   tan 2φ = 2(C_xy·C_rr − C_xr·C_yr)/(C_rr(C_xx − C_yy) − C_xr² + C_yr²),
//   κ = (sin φ·C_xr − cos φ·C_yr)/C_rr, δ = −κ⟨r²⟩ + sin φ⟨x⟩ − cos φ⟨y⟩,
//   ρ = 2κ/√(1 − 4δκ), d = 2δ/(1 + √(1 − 4δκ)).
// The error matrix W = Σ ∇ε ∇εᵀ over (ρ, φ, d) and the correction step
// Δ = −W⁻¹·(1 + ρd)·χ̃²·(d, 0, ρ), the gradient of the dropped factor, come from the
// same sums, so the whole fit is one pass over the points. Unit weights.
//
// Invariance: the estimate depends on the reference point, but O is a data point chosen by
// index and the fit runs on centred, scaled data, so it is equivariant under translation,
// rotation and scaling of the input (checked by the registry suite). Needs 3 points.
Circle2Fit fit_circle_karimaki(Points2 points, const Circle2KarimakiOptions& options = {});

// The same fit with Karimäki's parameters and their covariance.
KarimakiFit fit_circle_karimaki_with_covariance(Points2 points,
                                                const Circle2KarimakiOptions& options = {});

}  // namespace arcid
