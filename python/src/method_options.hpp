// Method options from Python keyword arguments: each name is a field of the method's options
// struct (e.g. lm: start, max_iterations, gradient_tolerance, initial_lambda). An unknown name
// raises TypeError, a value of the wrong type TypeError, an unknown enum name ValueError.
#pragma once

#include <pybind11/pybind11.h>

#include "arcid/fitters/registry.hpp"

namespace arcid::py_binding {

namespace py = pybind11;

// The method with these options (its registry entry's fit when `options` is empty).
Circle2FitFn circle2_fit_with_options(const Circle2Method& method, const py::dict& options);

// A plane fit with these options.
PlaneFitFn plane_fit_with_options(const PlaneMethod& method, const py::dict& options);

}  // namespace arcid::py_binding
