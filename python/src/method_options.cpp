#include "method_options.hpp"

#include <pybind11/stl.h>

#include <string>
#include <variant>
#include <vector>

namespace arcid::py_binding {
namespace {

// Python's bool is an int, so it is tested first.
std::vector<NamedOption> named_options(std::string_view method, const py::dict& options) {
  std::vector<NamedOption> given;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) {
      given.push_back({name, value.cast<bool>()});
    } else if (py::isinstance<py::int_>(value)) {
      try {
        given.push_back({name, value.cast<std::int64_t>()});
      } catch (const py::cast_error&) {
        throw py::type_error("method '" + std::string(method) + "': option '" + name +
                             "' is an integer beyond 64 bits");
      }
    } else if (py::isinstance<py::float_>(value)) {
      given.push_back({name, value.cast<double>()});
    } else if (py::isinstance<py::str>(value)) {
      given.push_back({name, value.cast<std::string>()});
    } else {
      throw py::type_error("method '" + std::string(method) + "': option '" + name +
                           "' must be a bool, int, float or str, got " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    }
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
