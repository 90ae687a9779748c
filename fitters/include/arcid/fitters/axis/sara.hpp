#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

// SARA, the symmetrical axis of rotation approach: Ehrig, Taylor, Duda & Heller 2007,
// J Biomech 40:2150, eq. 2. From both segments' poses (proximal: identity without proximal
// markers) stack [R1_k, −R2_k] and t2_k − t1_k; the axis is the right singular vector of the
// smallest singular value, the point the pseudo-inverse solution without it. The axis is
// reported in the proximal frame (a1, c1). Needs ≥ 3 non-collinear distal markers.
// Diagnostics: hinge_index = s₆/s₁.
AxisFit fit_axis_sara(const AxisInput& input);

}  // namespace arcid
