// The calling convention of every plane fitter:
//
//   PlaneFit fit_plane_<name>(Points3 points, const <Name>Options& options = {});
//
// `points` is 3×n (one point per column) in any unit. The plane comes back in the same unit and
// frame as n·x = offset with ‖n‖ = 1 and the sign of `canonical_plane` (offset ≥ 0). No
// exceptions: every outcome is a FitStatus in `summary`; when `summary.output_written` is false
// the plane is NaN.
//
// Every fitter works on centred, scaled data (centroid at the origin, rms distance 1 from it),
// so `summary.final_cost` is Σ d_i² of the normalized points (unit-free) and every tolerance is
// relative to the data's spread. Inputs whose points coincide, or lie on one line (the plane is
// then not unique), are degenerate_input.
#pragma once

#include <functional>

#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"

namespace arcid {

struct PlaneFit {
  Plane3 plane;
  FitSummary summary;
  // Iterative fits (lm, tsvd-gn): numerical rank of the column-scaled identification Jacobian
  // ∂d/∂(A,B,C,D) at the last iterate. It is 3, not 4: d_i is homogeneous of degree 0 in
  // (A,B,C,D), so J·(A,B,C,D)ᵀ = 0 (a scale gauge, not a non-identifiable parameter).
  // 0 for closed-form fits, which build no Jacobian.
  int jacobian_rank = 0;
};

// A plane fitter with its options bound (the registry's and the 3D circle fits' currency): a
// function or any callable with state. Empty: none.
using PlaneFitFn = std::function<PlaneFit(Points3 points)>;

// Three points not on one line determine a plane: the minimum of every built-in plane fitter,
// checked by its prologue and written in its registry descriptor from here.
inline constexpr int kPlaneMinPoints = 3;

}  // namespace arcid
