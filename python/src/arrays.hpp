// numpy arrays in, Eigen views out. Points are rows (numpy's convention): an (n, 2) array of
// float64 in C order is, byte for byte, Eigen's 2×n column-major Matrix2Xd, so it is mapped
// without a copy; any other dtype, order or stride is converted once (numpy's own cast).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <vector>

namespace arcid::py_binding {

namespace py = pybind11;

using CArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (n, D) point array seen as D×n Eigen points. `array` keeps the data alive (it is the
// caller's array itself when no conversion was needed); only it needs the GIL to copy or drop.
template <int D>
struct PointRows {
  using Map = Eigen::Map<const Eigen::Matrix<double, D, Eigen::Dynamic>>;
  CArray array;
  const double* data = nullptr;
  Eigen::Index n = 0;
  [[nodiscard]] Map points() const { return Map(data, D, n); }
};

// Converts `obj` (ndarray or array-like of numbers) to C-ordered float64. Raises ValueError for
// non-numeric data (strings, objects, complex numbers) and when `obj` is not `ndim`-dimensional
// with last dimension `last` (0: any). `what` names the argument in the message.
CArray numeric_array(py::handle obj, int ndim, py::ssize_t last, const char* what);

// An (n, D) array of points (n may be 0: the fitter then reports too_few_points).
template <int D>
PointRows<D> point_rows(py::handle obj, const char* what) {
  PointRows<D> out{numeric_array(obj, 2, D, what)};
  out.data = out.array.data();
  out.n = out.array.shape(0);
  return out;
}

// A batch: a (k, n, D) array, or a sequence of (n_i, D) arrays (n_i may differ).
template <int D>
std::vector<PointRows<D>> point_batch(py::handle obj, const char* what);

// A new (n, D) C-ordered array holding a copy of D×n points.
template <typename Derived>
py::array_t<double> rows_array(const Eigen::MatrixBase<Derived>& points) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(points.cols()), static_cast<py::ssize_t>(points.rows())});
  auto m = a.template mutable_unchecked<2>();
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) m(j, i) = points(i, j);
  }
  return a;
}

// A 1-D array copy of a vector.
template <typename Derived>
py::array_t<double> vector_array(const Eigen::MatrixBase<Derived>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) m(i) = v(i);
  return a;
}

// A 2-D array copy of a matrix (same rows and columns).
template <typename Derived>
py::array_t<double> matrix_array(const Eigen::MatrixBase<Derived>& x) {
  py::array_t<double> a({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(x.cols())});
  auto m = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) m(i, j) = x(i, j);
  }
  return a;
}

}  // namespace arcid::py_binding
