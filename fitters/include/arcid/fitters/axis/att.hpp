#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

// ATT, the axis transformation technique as surveyed by Ehrig et al. 2007, J Biomech 40:2150:
// SARA after expressing the distal pose in the proximal frame, [I, −R_k] and t_k with
// (R_k, t_k) the relative pose. Not symmetric in the two segments' noise. Needs ≥ 3
// non-collinear distal markers. Diagnostics: hinge_index = s₆/s₁.
AxisFit fit_axis_att(const AxisInput& input);

}  // namespace arcid
