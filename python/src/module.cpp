// The compiled part of the Python package arcid (python/arcid/__init__.py is its interface).
#include "bindings.hpp"

PYBIND11_MODULE(_arcid, m) {
  m.doc() = "arcid's C++ fitters, generators and experiments (use the arcid package)";
  arcid::py_binding::bind_fits(m);
  arcid::py_binding::bind_studies(m);
}
