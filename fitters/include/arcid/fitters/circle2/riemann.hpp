#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2RiemannOptions {
  // false: Lillekjendlie's unweighted plane fit. true: Strandlie, Wroldsen, Frühwirth &
  // Lillekjendlie's weights w_i = (1 + z_i)², which make the plane residuals equal to the
  // planar algebraic residuals (docs/methods.md §2.5, "SWFL").
  bool weighted = false;
  // The data are centred and scaled so that the mean squared distance from the centroid, ⟨z⟩,
  // is this (dimensionless) value before the stereographic map; it sets where on the sphere the
  // points land and so changes the estimate. ¼ is the scale of Chernov's SWFL code (division by
  // 2√⟨z⟩).
  double mean_square_radius = 0.25;
  [[nodiscard]] OptionsError validate() const {
    if (!finite_positive(mean_square_radius)) {
      return "mean_square_radius must be finite and positive";
    }
    return std::nullopt;
  }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("weighted", weighted);
    visit("mean_square_radius", mean_square_radius);
  }
};

// Riemann-sphere fit: B. Lillekjendlie, "Circular arcs fitted on a Riemann sphere", CVIU 67(3)
// (1997) 311–317; weighted variant: A. Strandlie, J. Wroldsen, R. Frühwirth, B. Lillekjendlie,
// "Particle tracks fitted on the Riemann sphere", Comput. Phys. Commun. 131 (2000) 95–108. The
// centred, scaled points map stereographically onto the sphere X² + Y² + (Z − ½)² = ¼ by (X, Y, Z)
// = (u, v, z)/(1 + z), z = u² + v²; circles become plane sections n₁X + n₂Y + n₃Z + c = 0, fitted
// by total least squares (smallest eigenvector of the (weighted) scatter matrix); the plane is the
// algebraic circle (n₃ + c)·z + n₁u + n₂v + c = 0.
//
// Invariance: the sphere map is not scale- or translation-invariant on raw coordinates, but the
// fit here always runs on data centred at their centroid and scaled to a fixed ⟨z⟩, and the
// sphere is symmetric about its Z axis, so the result is equivariant under translation,
// rotation and scaling of the input. Needs 3 points.
Circle2Fit fit_circle_riemann(Points2 points, const Circle2RiemannOptions& options = {});

}  // namespace arcid
