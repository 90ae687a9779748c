#pragma once
#include "arcid/fitters/circle3_fit.hpp"

namespace arcid {

struct Circle3ProjectedOptions {
  PlaneFitFn plane_fit = nullptr;                                       // nullptr: fit_plane_svd
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // nullptr is the default
};

// Project, fit in 2D, map back (dissertation §4.3 Step 2, eq. 12). With the fitted plane (n, o):
// p₁' = projection of the first point onto the plane; a = (p_N − p₁) projected into the plane
// and normalised (if p_N − p₁ is shorter than 1e-6 of the data's extent, e.g. a closed circle,
// the point farthest from p₁ is used instead); o = n × a. The in-plane coordinates are
// (x, y) = ((p − p₁')·a, (p − p₁')·o) — the inverse of T = [a o n p₁'; 0 0 0 1] of eq. 12 —
// and the 2D centre maps back as c = p₁' + x_c a + y_c o. Using p₁' rather than the seed's p₁
// keeps the centre on the plane when p₁ is noisy. Any 2D fitter works; its status (e.g.
// too_few_points below its minimum) is passed through.
Circle3Fit fit_circle3_projected(Points3 points, const Circle2FitFn& circle2_fit,
                                 const Circle3ProjectedOptions& options = {});

}  // namespace arcid
