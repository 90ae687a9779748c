#include "method_options.hpp"

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace arcid::py_binding {
namespace {

// A Python value as an option's: bool or numpy.bool_ → bool; an integer (int, numpy integers:
// anything with __index__) → int64, beyond 64 bits a double (an int option then rejects it); str
// → text; anything else with __float__ (float, numpy floats) → double. bool is an int in Python,
// so it is tested first.
std::optional<OptionValue> option_value(py::handle value) {
  // Looked up per value, not kept in a static: a static py::object would be released after the
  // interpreter has shut down.
  const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  if (PyBool_Check(value.ptr()) || py::isinstance(value, numpy_bool)) {
    return PyObject_IsTrue(value.ptr()) == 1;
  }
  if (PyIndex_Check(value.ptr())) {  // an ndarray has __index__ even when it holds a float
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (index) {
      int overflow = 0;
      const long long integer = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
      if (overflow == 0) return static_cast<std::int64_t>(integer);
      return PyLong_AsDouble(index.ptr());  // ±inf beyond double's range
    }
    PyErr_Clear();
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__float__")) {
    const double real = PyFloat_AsDouble(value.ptr());
    if (real == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    return real;
  }
  return std::nullopt;
}

std::vector<NamedOption> named_options(std::string_view method, const py::dict& options) {
  std::vector<NamedOption> given;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    std::optional<OptionValue> v = option_value(value);
    if (!v) {
      throw py::type_error("method '" + std::string(method) + "': option '" + name +
                           "' must be a bool, int, float or str, got " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    }
    given.push_back({name, std::move(*v)});
  }
  return given;
}

template <typename FitFn>
FitFn fit_or_raise(ConfiguredFit<FitFn> configured) {
  if (!configured.error) return std::move(configured.fit);
  if (configured.error->kind == NamedOptionsError::Kind::unknown_choice) {
    throw py::value_error(configured.error->message);
  }
  throw py::type_error(configured.error->message);
}

py::object python_value(const OptionValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

}  // namespace

Circle2FitFn circle2_fit_with_options(const Circle2Method& method, const py::dict& options) {
  return fit_or_raise(fit_with_options(method, named_options(method.name, options)));
}

PlaneFitFn plane_fit_with_options(const PlaneMethod& method, const py::dict& options) {
  return fit_or_raise(fit_with_options(method, named_options(method.name, options)));
}

Circle3FitFn circle3_fit_with_options(const Circle3Method& method, const py::dict& options) {
  return fit_or_raise(fit_with_options(method, named_options(method.name, options)));
}

AxisFitFn axis_fit_with_options(const AxisMethod& method, const py::dict& options) {
  return fit_or_raise(fit_with_options(method, named_options(method.name, options)));
}

void add_option_fields(py::dict& d, std::span<const OptionField> fields) {
  py::dict defaults, choices;
  for (const OptionField& f : fields) {
    defaults[py::str(f.name)] = python_value(f.value);
    if (!f.choices.empty()) choices[py::str(f.name)] = py::tuple(py::cast(f.choices));
  }
  d["options"] = defaults;
  d["choices"] = choices;
}

}  // namespace arcid::py_binding
