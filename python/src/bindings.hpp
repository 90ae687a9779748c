// The parts of the compiled module _arcid, one function per group of bindings.
#pragma once

#include <pybind11/pybind11.h>

#include <string_view>

#include "arcid/fitters/registry.hpp"

namespace arcid::py_binding {

namespace py = pybind11;

void bind_fits(py::module_& m);     // fits, batch fits, identification, methods, KCR
void bind_studies(py::module_& m);  // generators and experiment runs
void bind_axis(py::module_& m);     // the joint-axis methods on marker arrays

// Registry look-ups that raise ValueError naming the valid choices.
const Circle2Method& circle2_method(std::string_view name);
const PlaneMethod& plane_method(std::string_view name);
const Circle3Method& circle3_method(std::string_view name);

}  // namespace arcid::py_binding
