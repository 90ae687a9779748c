// Method options from Python keyword arguments, set by the registry's options by name
// (core/named_options.hpp): each name is a field of the method's options struct (e.g. lm: start,
// max_iterations, gradient_tolerance, initial_lambda). An unknown name or a value of the wrong
// type raises TypeError, an unknown choice ValueError.
#pragma once

#include <pybind11/pybind11.h>

#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid::py_binding {

namespace py = pybind11;

// The method with these options (a variant starts from its own).
Circle2FitFn circle2_fit_with_options(const Circle2Method& method, const py::dict& options);
PlaneFitFn plane_fit_with_options(const PlaneMethod& method, const py::dict& options);
Circle3FitFn circle3_fit_with_options(const Circle3Method& method, const py::dict& options);
AxisFitFn axis_fit_with_options(const AxisMethod& method, const py::dict& options);

// d["options"] = {name: value the method runs with}, d["choices"] = {name: allowed names} for
// the choice options (methods()).
void add_option_fields(py::dict& d, std::span<const OptionField> fields);

}  // namespace arcid::py_binding
