#include "python_method.hpp"

#include <cmath>
#include <string>

#include "arrays.hpp"

namespace arcid::py_binding {
namespace {

// Owns the Python object; its last copy may be dropped on any thread, so it takes the GIL.
struct Callable {
  explicit Callable(py::object f) : fn(std::move(f)) {}
  Callable(const Callable&) = delete;
  Callable& operator=(const Callable&) = delete;
  ~Callable() {
    py::gil_scoped_acquire gil;
    fn = py::object();
  }
  py::object fn;
};

Circle2Fit from_python(const py::object& r) {
  Circle2Fit out;
  double cx = kNaN, cy = kNaN, radius = kNaN;
  FitStatus status = FitStatus::ok;
  int iterations = 0;
  if (py::hasattr(r, "center") && py::hasattr(r, "radius")) {
    const CArray c = numeric_array(r.attr("center"), 1, 2, "the method's center");
    cx = c.at(0);
    cy = c.at(1);
    radius = r.attr("radius").cast<double>();
    if (py::hasattr(r, "status")) {
      const std::string name = py::str(r.attr("status"));
      const auto parsed = fit_status_from_string(name);
      if (!parsed) throw py::value_error("the method returned an unknown status '" + name + "'");
      status = *parsed;
    }
    if (py::hasattr(r, "iterations")) iterations = r.attr("iterations").cast<int>();
  } else {
    const CArray v = numeric_array(r, 1, 3, "the method's result (cx, cy, r)");
    cx = v.at(0);
    cy = v.at(1);
    radius = v.at(2);
  }
  const bool estimate = status == FitStatus::ok || status == FitStatus::max_iterations;
  if (!estimate) {
    out.summary = fit_failure(status, "the Python method reported a failure", iterations);
    return out;
  }
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(radius)) {
    out.summary = fit_failure(FitStatus::numerical_failure,
                              "the Python method returned a non-finite circle", iterations);
    return out;
  }
  out.circle = Circle2{{cx, cy}, radius};
  out.summary = fit_success("Python method", iterations, kNaN, status);
  return out;
}

}  // namespace

void PythonErrors::keep(std::exception_ptr error) {
  const std::lock_guard lock(mutex_);
  if (!first_) first_ = std::move(error);
}

bool PythonErrors::any() const {
  const std::lock_guard lock(mutex_);
  return static_cast<bool>(first_);
}

void PythonErrors::rethrow_first_error() {
  std::exception_ptr error;
  {
    const std::lock_guard lock(mutex_);
    error = std::exchange(first_, nullptr);
  }
  if (error) std::rethrow_exception(error);
}

Circle2FitFn python_circle2_method(py::object fn, std::shared_ptr<PythonErrors> errors) {
  auto callable = std::make_shared<Callable>(std::move(fn));
  return [callable, errors](Points2 points) -> Circle2Fit {
    py::gil_scoped_acquire gil;
    if (errors->any()) {
      Circle2Fit skipped;
      skipped.summary = fit_failure(FitStatus::numerical_failure,
                                    "not called: the Python method raised on an earlier trial");
      return skipped;
    }
    try {
      return from_python(callable->fn(rows_array(points)));
    } catch (...) {
      errors->keep(std::current_exception());
      Circle2Fit failed;
      failed.summary = fit_failure(FitStatus::numerical_failure, "the Python method raised");
      return failed;
    }
  };
}

}  // namespace arcid::py_binding
