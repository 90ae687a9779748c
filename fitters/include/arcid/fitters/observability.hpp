// Identifiability and observability of a fit (dissertation §4.2 a–b).
//
// The identification Jacobian J (m measurements × n parameters) of a fit at its solution is
// analysed by SVD, with or without the column scaling of eq. 8 (J → J·H, H = diag(h_i),
// h_i = 1/‖J_i‖, or 1 for a zero column). Singular values below `relative_rank_tolerance`·σ₁
// count as zero; p is the numerical rank and σ_p the smallest non-zero singular value. The
// observability indices (larger is better for all five):
//   O1 = (σ₁σ₂⋯σ_p)^{1/p} / √m    product of singular values (Borm & Menq, IJRR 10 (1991) 51,
//                                  in the normalised form of Sun & Hollerbach, ICRA 2008)
//   O2 = σ_p / σ₁                  inverse condition number (Driels & Pathre, IEEE TRA 6 (1990))
//   O3 = σ_p                       smallest singular value (Nahvi, Hollerbach & Hayward 1994)
//   O4 = σ_p² / σ₁                 noise amplification index (Nahvi & Hollerbach, ICRA 1996):
//                                  the seed's O; it weighs both the size and the shape of the
//                                  error ellipsoid of the estimate
//   O5 = 1 / Σ_{j≤p} (1/σ_j)       (Sun & Hollerbach, ICRA 2008, "Observability index selection
//                                  for robot calibration"; the definition is recalled, not checked
//                                  against the paper's text, which was not available)
// All indices use the first p singular values, so a gauge direction (the plane fit's 4th) does not
// zero them. Units: σ_j carry the units of residual per unit of (scaled) parameter, so indices
// are only comparable between Jacobians of the same model and scaling.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "arcid/core/types.hpp"

namespace arcid {

struct ObservabilityOptions {
  bool column_scaling = true;  // eq. 8
  // Relative threshold for a vanishing singular value: a Jacobian evaluated in double precision
  // carries relative rounding ~1e-16·√m; 1e-10 separates that from any genuinely observable
  // direction of the fits here (a 10° arc gives σ_p/σ₁ ~ 1e-3).
  double relative_rank_tolerance = 1e-10;
};

struct Observability {
  Eigen::VectorXd singular_values;  // all n, descending, of J (or J·H when column-scaled)
  Eigen::VectorXd column_scales;    // h_i (all 1 when not column-scaled)
  int rank = 0;                     // p
  // Unit directions (columns) in the original, unscaled parameter space that J maps to zero:
  // H·v_j for the vanishing σ_j, normalised. Parameters with weight in them are not identifiable.
  Eigen::MatrixXd null_space;
  double condition_number = kNaN;  // κ = σ₁/σ_p
  double o1 = kNaN;
  double o2 = kNaN;
  double o3 = kNaN;
  double o4 = kNaN;  // noise amplification index
  double o5 = kNaN;
};

// h_i of eq. 8 for the columns of `jacobian`.
Eigen::VectorXd column_scales(const Eigen::Ref<const Eigen::MatrixXd>& jacobian);

// SVD analysis of a Jacobian. An empty or non-finite Jacobian gives rank 0 and NaN indices.
Observability analyze_jacobian(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                               const ObservabilityOptions& options = {});

// --- identification Jacobians of the fits, evaluated in the input frame and units ---------

// Step 1 (eq. 10): rows ∂d_i/∂(A, B, C, D) of d_i = (A x_i + B y_i + C z_i + D)/‖(A,B,C)‖,
// at the plane (A,B,C,D) = (n, −offset). Rank 3: the 4th direction is the scale gauge p itself.
Eigen::MatrixXd plane_jacobian(Points3 points, const Eigen::Vector4d& abcd);
Eigen::MatrixXd plane_jacobian(Points3 points, const Plane3& plane);

// Step 2 (eq. 11): the sphere residuals e_i = ‖p_i − c‖² − R² with the centre confined to the
// circle's plane, over the 3 free parameters (u, v, R), c = c₀ + u·e₁ + v·e₂ with (e₁, e₂) an
// orthonormal basis of the plane: rows [−2(p_i − c)·e₁, −2(p_i − c)·e₂, −2R]. (Over the seed's 4
// parameters (x_c, y_c, z_c, R) the unconstrained J_s is rank 3 for planar data: the constraint
// row supplies the 4th.)
Eigen::MatrixXd constrained_center_jacobian(Points3 points, const Circle3& circle);

// The 3D circle by orthogonal distances (geometric3d's model): two residuals per point, the height
// h_i = n·(p_i − c) above the plane and ρ_i − R in it, over the 6 parameters
// (c_x, c_y, c_z, t₁, t₂, R) where the normal is tilted as n(t) = (n + t₁e₁ + t₂e₂)/‖·‖ about
// the fitted normal (the tangent space of the unit sphere). Full rank 6 for ≥ 3 points in
// general position on an arc. Rows 2i and 2i+1 belong to point i.
Eigen::MatrixXd circle3_jacobian(Points3 points, const Circle3& circle);

// An orthonormal basis (e₁, e₂) of the plane orthogonal to the unit vector `normal`, as columns;
// e₁ × e₂ = normal. Deterministic (built from the coordinate axis least aligned with the normal).
Eigen::Matrix<double, 3, 2> plane_basis(const Eigen::Vector3d& normal);

// --- pose-set selection -----------------------------------------------------------------

struct RankedPoseSubset {
  std::size_t candidate = 0;                // index into the candidate list
  double noise_amplification_index = kNaN;  // O4 of the stacked rows
  int rank = 0;
};

// Ranks candidate subsets of measurement poses by O4 (the seed's pose-set selection: "the
// measurement poses set with larger O results in a more accurate identification"), best first.
// `jacobian` stacks `rows_per_pose` consecutive rows per candidate pose (1 for the plane and
// centre Jacobians, 2 for circle3_jacobian); each subset lists pose indices. The column scaling
// (if enabled) is computed once from the full candidate Jacobian and shared, so the indices of
// different subsets are comparable. A subset naming a pose out of range gets rank 0 and NaN O4,
// ranked last; ties keep candidate order.
std::vector<RankedPoseSubset> rank_pose_subsets(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                                                int rows_per_pose,
                                                std::span<const std::vector<int>> subsets,
                                                const ObservabilityOptions& options = {});

}  // namespace arcid
