#pragma once
#include "arcid/fitters/plane_fit.hpp"

namespace arcid {

struct PlaneSvdOptions {
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
};

// Total-least-squares plane by SVD: C. M. Shakarji, "Least-squares fitting algorithms of the NIST
// algorithm testing system", J. Res. NIST 103 (1998) 633–641, §3.1; the dissertation's §4.3
// Step 1. Minimises Σ d_i² with d_i = n·(p_i − p̄), ‖n‖ = 1: n is the left singular vector of the
// smallest singular value of the centred 3×n data matrix, and the plane passes through the
// centroid p̄. Two corrections to the seed's text: the objective is Σ d_i² (the seed writes
// Σ d_i, which is zero at the centroid for every n), and the data must be centred first (the
// seed's uncentred M = [x y z] gives the plane through the origin). Closed form, 3 points. n comes
// from the eigenvectors of the centred 3×3 scatter (one pass, no copy) when an error bound shows it
// within 1e-12 rad of the SVD's; otherwise from the SVD of the centred data (docs/methods.md §7.1).
// The summary's message says which.
PlaneFit fit_plane_svd(Points3 points, const PlaneSvdOptions& options = {});

}  // namespace arcid
