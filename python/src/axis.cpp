// The joint-axis methods (fitters/axis_method.hpp) on marker arrays: (frames, markers, 3), or
// (frames, 3) for one marker, in the lab frame and any length unit.
#include <string>

#include "arcid/core/markers.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "method_options.hpp"
#include "results.hpp"

namespace arcid::py_binding {
namespace {

// Marker trajectories from an array: C-ordered (frames, markers, 3) is already frame-major, the
// layout of MarkerTrajectories, so one copy into its matrix suffices. Markers are named m1, m2, …
MarkerTrajectories marker_array(py::handle obj, const char* what) {
  py::array raw;
  try {
    raw = py::module_::import("numpy").attr("asarray")(obj);
  } catch (const py::error_already_set&) {
    throw py::value_error(std::string(what) + ": not convertible to a numeric array");
  }
  const int ndim = static_cast<int>(raw.ndim());
  if (ndim != 2 && ndim != 3) {
    throw py::value_error(std::string(what) +
                          " must have shape (frames, markers, 3) or (frames, 3)");
  }
  const CArray a = numeric_array(obj, ndim, 3, what);
  const py::ssize_t frames = a.shape(0);
  const py::ssize_t markers = ndim == 3 ? a.shape(1) : 1;
  MarkerTrajectories t;
  for (py::ssize_t m = 0; m < markers; ++m) {
    std::string name = "m";  // appended, not "m" + …: GCC 12 warns falsely on that (-Wrestrict)
    name += std::to_string(m + 1);
    t.names.push_back(std::move(name));
  }
  t.positions = Eigen::Map<const Eigen::Matrix3Xd>(a.data(), 3, frames * markers);
  return t;
}

py::dict axis_fit(py::handle distal, const std::string& method, py::object proximal,
                  py::object reference, int marker, const py::dict& options) {
  const AxisMethod* m = find_axis_method(method);
  if (m == nullptr) {
    std::string names;
    for (const AxisMethod& x : axis_methods()) {
      if (!names.empty()) names += ", ";
      names += x.name;
    }
    throw py::value_error("unknown axis method '" + method + "'; one of: " + names);
  }
  const MarkerTrajectories d = marker_array(distal, "distal");
  MarkerTrajectories p;
  AxisInput input;
  input.distal = &d;
  if (!proximal.is_none()) {
    p = marker_array(proximal, "proximal");
    input.proximal = &p;
  }
  if (!reference.is_none()) {
    const CArray r = numeric_array(reference, 1, 3, "reference");
    input.reference = Eigen::Vector3d(r.at(0), r.at(1), r.at(2));
  }
  if (marker < 0 || marker >= d.markers()) {
    throw py::value_error("marker must index a distal marker (0.." +
                          std::to_string(d.markers() - 1) + "), got " + std::to_string(marker));
  }
  input.marker = marker;
  const AxisFitFn fit_fn = axis_fit_with_options(*m, options);
  AxisFit fit;
  {
    py::gil_scoped_release release;
    fit = fit_fn(input);
  }
  py::dict out = summary_dict(fit.summary);
  out["method"] = m->name;
  out["point"] = vector_array(fit.axis.point);
  out["direction"] = vector_array(fit.axis.direction);
  py::dict diagnostics;
  for (const AxisDiagnostic& x : fit.diagnostics) diagnostics[py::str(x.name)] = x.value;
  out["diagnostics"] = diagnostics;
  if (fit.second) {
    py::dict second;
    second["point"] = vector_array(fit.second->axis.point);
    second["direction"] = vector_array(fit.second->axis.direction);
    py::dict dh;
    dh["theta"] = fit.second->dh.theta;
    dh["d"] = fit.second->dh.d;
    dh["a"] = fit.second->dh.a;
    dh["alpha"] = fit.second->dh.alpha;
    second["dh"] = dh;
    out["second"] = second;
    out["rms_residual"] = fit.rms_residual;
  }
  return out;
}

py::list axis_method_list() {
  py::list out;
  for (const AxisMethod& m : axis_methods()) {
    py::dict d;
    d["name"] = m.name;
    d["kind"] = "axis";
    d["family"] = std::string(to_string(m.family));
    d["min_points"] = m.min_markers;
    d["pose_based"] = m.pose_based;
    d["axes"] = m.axes;
    d["reference"] = m.reference;
    add_option_fields(d, fit_with_options(m, {}).fields);
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_axis(py::module_& m) {
  m.def("axis", &axis_fit, py::arg("distal"), py::arg("method"), py::arg("proximal"),
        py::arg("reference"), py::arg("marker"), py::arg("options"));
  m.def("axis_methods", &axis_method_list);
}

}  // namespace arcid::py_binding
