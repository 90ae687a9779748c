// Fits of one point set, of a batch (in parallel, without the GIL), the two-axis
// identification, the registries and the KCR bounds.
#include <omp.h>

#include <string>
#include <vector>

#include "arcid/experiments/kcr.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "method_options.hpp"
#include "results.hpp"

namespace arcid::py_binding {
namespace {

template <typename Method>
const Method& find_or_raise(std::string_view kind, std::string_view name,
                            std::span<const Method> methods) {
  for (const Method& m : methods) {
    if (m.name == name) return m;
  }
  std::string names;
  for (const Method& m : methods)
    names += std::string(names.empty() ? "" : ", ") + std::string(m.name);
  throw py::value_error("unknown " + std::string(kind) + " method '" + std::string(name) +
                        "'; one of: " + names);
}

// Converts `points` to (n, D) rows, runs `fit` on them without the GIL, and returns
// `to_dict(result, points)`.
template <int D, typename Fit, typename ToDict>
py::dict fit_without_gil(py::handle points, const Fit& fit, ToDict to_dict) {
  const PointRows<D> rows = point_rows<D>(points, "points");
  decltype(fit(rows.points())) result;
  {
    py::gil_scoped_release release;
    result = fit(rows.points());
  }
  return to_dict(result, rows.points());
}

py::dict fit_circle(py::handle points, const std::string& method, const py::dict& options) {
  return fit_without_gil<2>(points, circle2_fit_with_options(circle2_method(method), options),
                            &circle2_dict);
}

// Every fit writes only its own slots, so the result does not depend on the thread count.
py::tuple fit_circles(py::handle batch, const std::string& method, const py::dict& options,
                      int threads) {
  const Circle2FitFn fit = circle2_fit_with_options(circle2_method(method), options);
  const std::vector<PointRows<2>> sets = point_batch<2>(batch, "batch");
  const auto k = static_cast<py::ssize_t>(sets.size());
  py::array_t<double> centers({k, py::ssize_t{2}});
  py::array_t<double> radii(k);
  py::array_t<std::int8_t> statuses(k);
  py::array_t<std::int32_t> iterations(k);
  double* c = centers.mutable_data();
  double* r = radii.mutable_data();
  std::int8_t* s = statuses.mutable_data();
  std::int32_t* it = iterations.mutable_data();
  {
    py::gil_scoped_release release;
    const int n_threads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 256) num_threads(n_threads)
    for (py::ssize_t i = 0; i < k; ++i) {
      const Circle2Fit f = fit(sets[static_cast<std::size_t>(i)].points());
      c[2 * i] = f.circle.center.x();
      c[2 * i + 1] = f.circle.center.y();
      r[i] = f.circle.radius;
      s[i] = static_cast<std::int8_t>(f.summary.status);
      it[i] = f.summary.iterations;
    }
  }
  return py::make_tuple(centers, radii, statuses, iterations);
}

py::dict fit_plane(py::handle points, const std::string& method, const py::dict& options) {
  return fit_without_gil<3>(points, plane_fit_with_options(plane_method(method), options),
                            &plane_dict);
}

py::dict fit_circle3(py::handle points, const std::string& circle, const std::string& plane,
                     const py::dict& circle_options, const py::dict& plane_options) {
  const Circle3FitFn c = circle3_fit_with_options(circle3_method(circle), circle_options);
  const PlaneFitFn p = plane_fit_with_options(plane_method(plane), plane_options);
  return fit_without_gil<3>(
      points, [&](Points3 q) { return c(q, p); }, &circle3_dict);
}

py::dict identify(py::handle dp, py::handle ie, const std::string& plane, const std::string& circle,
                  int neutral_index) {
  TwoAxisOptions options;
  options.plane = &plane_method(plane);
  options.circle = &circle3_method(circle);
  options.neutral_index = neutral_index;
  const PointRows<3> dp_rows = point_rows<3>(dp, "dp");
  const PointRows<3> ie_rows = point_rows<3>(ie, "ie");
  if (neutral_index < -1 || neutral_index >= ie_rows.n) {
    throw py::value_error("neutral_index must be -1 or an index into ie (0.." +
                          std::to_string(ie_rows.n - 1) + "), got " +
                          std::to_string(neutral_index));
  }
  TwoAxisIdentification result;
  {
    py::gil_scoped_release release;
    result = identify_two_axes(dp_rows.points(), ie_rows.points(), options);
  }
  return two_axis_dict(result);
}

template <typename Method>
py::dict method_dict(const Method& m, const char* kind) {
  py::dict d;
  d["name"] = std::string(m.name);
  d["kind"] = kind;
  d["family"] = std::string(to_string(m.family));
  d["min_points"] = m.min_points;
  d["reference"] = std::string(m.reference);
  add_option_fields(d, fit_with_options(m, {}).fields);
  return d;
}

py::list methods() {
  py::list out;
  for (const auto& m : circle2_methods()) out.append(method_dict(m, "circle2"));
  for (const auto& m : plane_methods()) out.append(method_dict(m, "plane"));
  for (const auto& m : circle3_methods()) out.append(method_dict(m, "circle3"));
  return out;
}

double positive_sigma(double sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw py::value_error("sigma must be a positive finite number");
  }
  return sigma;
}

py::array_t<double> kcr_circle2(py::handle true_points, double sigma, double cx, double cy,
                                double radius) {
  const PointRows<2> rows = point_rows<2>(true_points, "true_points");
  return matrix_array(
      exp::kcr_circle2(Circle2{{cx, cy}, radius}, rows.points(), positive_sigma(sigma)));
}

py::array_t<double> kcr_circle3(py::handle true_points, double sigma, py::handle center,
                                py::handle normal, double radius) {
  const PointRows<3> rows = point_rows<3>(true_points, "true_points");
  const CArray c = numeric_array(center, 1, 3, "center");
  const CArray n = numeric_array(normal, 1, 3, "normal");
  Circle3 truth;
  truth.center = Eigen::Vector3d(c.at(0), c.at(1), c.at(2));
  truth.normal = Eigen::Vector3d(n.at(0), n.at(1), n.at(2)).normalized();
  truth.radius = radius;
  return matrix_array(exp::kcr_circle3(truth, rows.points(), positive_sigma(sigma)));
}

}  // namespace

const Circle2Method& circle2_method(std::string_view name) {
  return find_or_raise<Circle2Method>("circle", name, circle2_methods());
}
const PlaneMethod& plane_method(std::string_view name) {
  return find_or_raise<PlaneMethod>("plane", name, plane_methods());
}
const Circle3Method& circle3_method(std::string_view name) {
  return find_or_raise<Circle3Method>("3D circle", name, circle3_methods());
}

void bind_fits(py::module_& m) {
  py::list names;
  for (int s = 0; s <= static_cast<int>(FitStatus::not_run); ++s) {
    names.append(std::string(to_string(static_cast<FitStatus>(s))));
  }
  m.attr("status_names") = names;
  m.def("fit_circle", &fit_circle, py::arg("points"), py::arg("method"), py::arg("options"));
  m.def("fit_circles", &fit_circles, py::arg("batch"), py::arg("method"), py::arg("options"),
        py::arg("threads"));
  m.def("fit_plane", &fit_plane, py::arg("points"), py::arg("method"), py::arg("options"));
  m.def("fit_circle3", &fit_circle3, py::arg("points"), py::arg("circle"), py::arg("plane"),
        py::arg("circle_options"), py::arg("plane_options"));
  m.def("identify", &identify, py::arg("dp"), py::arg("ie"), py::arg("plane"), py::arg("circle"),
        py::arg("neutral_index"));
  m.def("methods", &methods);
  m.def("kcr_circle2", &kcr_circle2, py::arg("true_points"), py::arg("sigma"), py::arg("cx"),
        py::arg("cy"), py::arg("radius"));
  m.def("kcr_circle3", &kcr_circle3, py::arg("true_points"), py::arg("sigma"), py::arg("center"),
        py::arg("normal"), py::arg("radius"));
  // The address of the data a fitter would read: equal to the array's own for a zero-copy view.
  m.def("points_address", [](py::handle points, int dim) {
    if (dim == 3) return reinterpret_cast<std::uintptr_t>(point_rows<3>(points, "points").data);
    return reinterpret_cast<std::uintptr_t>(point_rows<2>(points, "points").data);
  });
}

}  // namespace arcid::py_binding
