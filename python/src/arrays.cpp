#include "arrays.hpp"

#include <string>

namespace arcid::py_binding {

namespace {

// numpy dtype kinds that are numbers arcid accepts: bool, signed, unsigned, float.
bool real_numeric(const py::dtype& dtype) {
  const char kind = dtype.kind();
  return kind == 'b' || kind == 'i' || kind == 'u' || kind == 'f';
}

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

CArray numeric_array(py::handle obj, int ndim, py::ssize_t last, const char* what) {
  py::array raw;
  try {
    raw = py::module_::import("numpy").attr("asarray")(obj);
  } catch (const py::error_already_set&) {
    throw py::value_error(std::string(what) + ": not convertible to a numeric array");
  }
  if (!real_numeric(raw.dtype())) {
    throw py::value_error(std::string(what) + " must hold real numbers, got dtype " +
                          std::string(py::str(raw.dtype())));
  }
  if (raw.ndim() != ndim || (last > 0 && raw.shape(ndim - 1) != last)) {
    std::string want = ndim == 3 ? "(k, n, " : "(n, ";
    want += last > 0 ? std::to_string(last) : std::string("d");
    throw py::value_error(std::string(what) + " must have shape " + want + "), got " +
                          shape_text(raw));
  }
  return CArray::ensure(raw);
}

template <int D>
std::vector<PointRows<D>> point_batch(py::handle obj, const char* what) {
  std::vector<PointRows<D>> out;
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    const auto seq = py::reinterpret_borrow<py::sequence>(obj);
    out.reserve(seq.size());
    for (std::size_t i = 0; i < seq.size(); ++i) {
      const std::string item = std::string(what) + "[" + std::to_string(i) + "]";
      out.push_back(point_rows<D>(seq[i], item.c_str()));
    }
    return out;
  }
  const CArray all = numeric_array(obj, 3, D, what);
  const py::ssize_t n = all.shape(1);
  out.reserve(static_cast<std::size_t>(all.shape(0)));
  for (py::ssize_t k = 0; k < all.shape(0); ++k) {
    // Every slice shares the batch's buffer: slice k of a C-ordered array is contiguous.
    out.push_back({all, all.data() + k * n * D, n});
  }
  return out;
}

template std::vector<PointRows<2>> point_batch<2>(py::handle, const char*);
template std::vector<PointRows<3>> point_batch<3>(py::handle, const char*);

}  // namespace arcid::py_binding
