#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

// Gamage & Lasenby 2002, J Biomech 35:87, eqs. 5–8 (closed-form sphere fit, one radius per
// marker eliminated): minimise U = Σ_m Σ_k (‖v_mk − c‖² − r_m²)², whose normal equations are
// A c = b with A = 2 Σ_m cov_m and b = Σ_m (mean(v q) − mean(v) mean(q)), q = ‖v‖². Hinge
// variant: the axis is A's eigenvector of the smallest eigenvalue (A is symmetric, so its SVD),
// the centre the pseudo-inverse solution with that direction removed. With one marker this is
// the svd plane normal and the Kåsa circle in that plane (docs/axis-methods.md).
// Diagnostics: hinge_index = s_min/s_max of A (0 for a perfect hinge, ~1 for a ball joint),
// cost = U on normalized data. Needs 1 marker; biased under noise (see bcls).
AxisFit fit_axis_gl(const AxisInput& input);

}  // namespace arcid
