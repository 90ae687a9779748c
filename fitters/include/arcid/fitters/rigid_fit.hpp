// Least-squares rigid motion between two marker clusters (Kabsch 1976, Acta Cryst A32:922;
// Söderkvist & Wedin 1993, J Biomech 26:1473, the SVD solution): R, t minimising
// Σ_i ‖R x_i + t − y_i‖² over rotations R (det +1). With H = Σ (x_i − x̄)(y_i − ȳ)ᵀ = U S Vᵀ,
// R = V diag(1, 1, det(V Uᵀ)) Uᵀ (the reflection fix) and t = ȳ − R x̄.
#pragma once

#include <Eigen/Core>

#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"

namespace arcid {

struct RigidFit {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Constant(kNaN);
  Eigen::Vector3d translation{kNaN, kNaN, kNaN};
  FitSummary summary;
  // s₁/s₂ of the centred `from` cluster (singular values s₁ ≥ s₂ ≥ s₃): the rotation is fixed
  // only when s₂ > 0 (markers not collinear), and its sensitivity to marker noise grows with this
  // ratio. ∞ for collinear clusters.
  double condition = kNaN;
  double rms_residual = kNaN;  // of ‖R x_i + t − y_i‖
};

// Corresponding columns of `from` and `to` (3 × M each, M ≥ 3). too_few_points below 3 markers
// or on a size mismatch; non_finite_input; degenerate_input when s₂ ≤ 1e-10 s₁ (collinear or
// coincident markers: the rotation about their line is free; 1e-10 is far above the rounding of
// centred coordinates, ~1e-16, and far below any real cluster's shape).
RigidFit fit_rigid(Points3 from, Points3 to);

}  // namespace arcid
