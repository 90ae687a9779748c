#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2TaubinOptions {
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
};

// Taubin's fit: G. Taubin, "Estimation of planar curves, surfaces and nonplanar space curves
// defined by implicit equations...", IEEE PAMI 13 (1991) 1115–1138 (the gradient-weighted algebraic
// fit): minimise Σ P(p_i)² / Σ‖∇P(p_i)‖² for P = A·z + B·u + C·v + D, i.e. 𝐀ᵀM𝐀 subject to 4M_z·A²
// + B² + C² = 1 on centred data. In Chernov's TaubinSVD form (docs/methods.md §2.10): the last
// right-singular vector (A', B, C) of the n×3 matrix [(z − M_z)/(2√M_z), u, v], then
// A = A'/(2√M_z), D = −M_z·A. Essential radius bias +σ²/R. Needs 3 points.
Circle2Fit fit_circle_taubin(Points2 points, const Circle2TaubinOptions& options = {});

}  // namespace arcid
