// C++ results as Python dicts (the package's __init__.py gives them attribute access).
#pragma once

#include <pybind11/pybind11.h>

#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"

namespace arcid::py_binding {

namespace py = pybind11;

// status (the C++ name), ok, message, iterations, final_cost.
py::dict summary_dict(const FitSummary& summary);
// summary fields + center (2,), radius, rms_residual of `points` about the circle.
py::dict circle2_dict(const Circle2Fit& fit, Points2 points);
py::dict plane_dict(const PlaneFit& fit, Points3 points);
py::dict circle3_dict(const Circle3Fit& fit, Points3 points);
py::dict two_axis_dict(const TwoAxisIdentification& id);

}  // namespace arcid::py_binding
