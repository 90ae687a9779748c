// A Python callable as a 2D circle method of an experiment. The experiment's threads call it
// one at a time under the GIL (so a Python method gains nothing from more threads); each call
// gets a fresh (n, 2) copy of its trial's points.
//
// It may return (cx, cy, r), or an object with `center` and `radius` (and optionally `status`,
// a FitStatus name, and `iterations`), such as arcid.fit_circle's result. An exception cannot
// cross the experiment's threads: the first one is kept, later calls report numerical_failure
// without calling Python, and rethrow_first_error() raises it once the run is over.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <mutex>

#include "arcid/fitters/circle2_fit.hpp"

namespace arcid::py_binding {

namespace py = pybind11;

class PythonErrors {
 public:
  void keep(std::exception_ptr error);
  [[nodiscard]] bool any() const;
  void rethrow_first_error();  // call with the GIL held

 private:
  mutable std::mutex mutex_;
  std::exception_ptr first_;
};

// The callable as a Circle2FitFn; `errors` must outlive every call.
Circle2FitFn python_circle2_method(py::object fn, std::shared_ptr<PythonErrors> errors);

}  // namespace arcid::py_binding
