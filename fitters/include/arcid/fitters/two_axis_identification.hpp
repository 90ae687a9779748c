// Rotation axes from fitted circles, and the two-axis (2R) identification of the ankle protocol
// (dissertation §4.2–4.3; docs/kinematics.md §4). Lengths are in the unit of the input points (the
// digitizer's, typically mm); angles in radians; every frame is the input (digitizer) frame.
#pragma once

#include <Eigen/Core>
#include <array>

#include "arcid/core/lines.hpp"
#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/circle3_fit.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid {

// The rotation axis of a circular arc: point = the circle's centre, direction = its unit normal
// with the sign fixed by the right-hand rule on the motion in point order: the direction d is
// the one for which the points, taken in the order given, turn positively about d, i.e.
// Σ_i ((p_i − c) × (p_{i+1} − c))·d > 0. (A rotation by +θ about the returned axis, per
// kinematics' rotation_about_line, carries p_i towards p_{i+1}.) If that sum is zero — fewer than
// two points, or an arc that returns exactly — the circle's normal is kept as it is.
Axis3 axis_from_circle(const Circle3& circle, Points3 points);

// One identified axis with its linearised uncertainty.
struct AxisEstimate {
  Circle3Fit fit;
  Axis3 axis;
  // Covariance of (c_x, c_y, c_z, t₁, t₂, R), the parameters of circle3_jacobian (t: tilts of the
  // normal, rad), as σ̂²(JᵀJ)⁻¹ with σ̂² = Σ r²/(2n − 6) from the orthogonal-distance residuals
  // at the fitted circle: the Gauss–Newton (maximum-likelihood) covariance. For a method other
  // than geometric3d it is the covariance of the ML estimate at that method's circle, a first-
  // order stand-in for the method's own. NaN when n ≤ 3 (no residual degrees of freedom) or the
  // Jacobian is rank deficient.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Constant(kNaN);
  double noise_sigma = kNaN;    // σ̂ (input units)
  double direction_sd = kNaN;   // rms tilt of the direction, √(var t₁ + var t₂) (rad)
  double point_sd = kNaN;       // √(trace of the centre's covariance) (input units)
  Observability observability;  // of circle3_jacobian at the fit, column-scaled
};

struct TwoAxisOptions {
  const PlaneMethod* plane = nullptr;     // nullptr: "svd"
  const Circle3Method* circle = nullptr;  // nullptr: "geometric3d" (the ML reference)
  // Index into the inversion/eversion points of the neutral pose (both joints at zero), in
  // [−1, number of ie points). −1: the
  // ie point closest (orthogonal distance) to the fitted UAJ circle, i.e. where the two arcs meet,
  // since both arcs pass through the neutral pose in the ankle protocol (docs/kinematics.md §4.1).
  int neutral_index = -1;
  // Central-difference step for propagating the covariance: 1e-6 of the radius for lengths and
  // 1e-6 rad for tilts balance truncation (~1e-12) against rounding (~1e-10) relative error.
  double relative_step = 1e-6;
  // Axes whose directions' cross product is below this are parallel, and axes closer than this
  // times the scale of their points intersect (core/lines.hpp). Even exact arcs give axes only
  // to ~1e-12 (rounding amplified by the arc's conditioning), so the defaults of lines.hpp
  // (1e-12) would call exactly parallel or intersecting joints skew with a wild common normal.
  double parallel_tolerance = 1e-9;
  double intersect_tolerance = 1e-9;

  [[nodiscard]] OptionsError validate() const {
    if (neutral_index < -1) return "neutral_index must be -1 (automatic) or a point index";
    if (!finite_positive(relative_step)) return "relative_step must be finite and positive";
    if (!finite_nonnegative(parallel_tolerance) || !finite_nonnegative(intersect_tolerance)) {
      return "parallel_tolerance and intersect_tolerance must be finite and non-negative";
    }
    return std::nullopt;
  }
};

// The ankle protocol's result: both axes, how they sit to each other, and a 2R D-H chain.
//
// D-H convention as core/lines.hpp (standard, A = Rz(θ)·Tz(d)·Tx(a)·Rx(α)). Frames:
//   base  (frame 0): z₀ = UAJ direction, origin = the UAJ circle's centre, x₀ = the radial
//                    direction of the neutral marker about the UAJ (so θ_dp = 0 at neutral);
//   row 0 (UAJ → STJ): dh_from_lines(base, STJ axis): x₁ along the common normal, a = its length,
//                    α = twist from z₀ to z₁ about x₁, d and θ locate its foot on the UAJ;
//   row 1 (STJ → marker): z₂ ∥ z₁ (α = 0), d = offset of the STJ circle's centre along z₁ from
//                    frame 1's origin, a = the STJ circle's radius, θ = angle from x₁ to the
//                    neutral marker's radial direction about z₁.
// The marker is then the origin of frame 2 at neutral, and base_T_marker(q_dp, q_ie) =
// base · A₀(θ₀ + q_dp) · A₁(θ₁ + q_ie) (kinematics::dh_standard) for joint angles measured from
// neutral with the axis signs of axis_from_circle. Only relative quantities (a, α of row 0, and
// row 1) compare with an anatomical model; base is the digitizer frame.
// The D-H row of an identification that did not produce one.
inline constexpr DhParameters kUnknownDh{kNaN, kNaN, kNaN, kNaN};

// summary: ok when both arc fits are ok (its message says when the axes are parallel, so that
// θ₀, d₀ are a convention without uncertainty, and when an arc has too few points for any
// uncertainty); otherwise the first failing fit's status, or degenerate_input when both arcs
// give the same line (the same arc twice): no 2R chain, the D-H rows are NaN (the axes, angle
// and distance are kept); numerical_failure for a neutral_index out of range.
struct TwoAxisIdentification {
  FitSummary summary;
  AxisEstimate uaj;            // from the dorsi/plantarflexion arc (STJ fixed)
  AxisEstimate stj;            // from the inversion/eversion arc (UAJ fixed)
  CommonNormal common_normal;  // UAJ → STJ (feet, kind, distance, angle)
  double angle = kNaN;         // between the axis directions, [0, π] (rad)
  double angle_sd = kNaN;
  double distance = kNaN;  // length of the common normal (input units); 0 if they intersect
  double distance_sd = kNaN;
  Eigen::Vector3d neutral_marker{kNaN, kNaN, kNaN};
  DhFrame base;
  std::array<DhParameters, 2> dh{kUnknownDh, kUnknownDh};
  std::array<DhParameters, 2> dh_sd{kUnknownDh, kUnknownDh};  // 1-σ of each entry (same units)
};

// Uncertainties: the two fits are independent, so the 12×12 parameter covariance is block
// diagonal (AxisEstimate::covariance); every derived quantity's standard deviation is
// √(G Σ Gᵀ) with G its Jacobian by central differences (the neutral marker held fixed).
// Near-parallel or near-intersecting axes make a, d and θ non-differentiable (the common normal
// flips): their standard deviations are then not meaningful.
TwoAxisIdentification identify_two_axes(Points3 dorsi_plantarflexion, Points3 inversion_eversion,
                                        const TwoAxisOptions& options = {});

// The AxisEstimate of one arc with the given methods (nullptr: svd, geometric3d).
AxisEstimate estimate_axis(Points3 points, const PlaneMethod* plane = nullptr,
                           const Circle3Method* circle = nullptr);

}  // namespace arcid
