#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

// The arc method in the joint-axis interface (dissertation sec. 4.2–4.3): one distal marker
// (input.marker) traces an arc in the proximal frame; a plane method, then a 3D circle method,
// and the axis is the circle's centre and normal (axis.hpp, axis_from_circle). Registered as
// arc:<plane>+<circle3>, e.g. arc:svd+geometric3d, which takes the plane method's options by
// name as plane.<name> and the circle method's as circle.<name>. Needs that marker in 3 kept
// frames. Diagnostics: radius and rms_distance (input unit) of the circle.
AxisFit fit_axis_arc(const AxisInput& input, const PlaneFitFn& plane_fit,
                     const Circle3FitFn& circle_fit);

}  // namespace arcid
