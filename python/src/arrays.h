#pragma once
// NumPy arrays from and to the core's Eigen types: read-only views that keep their owner alive,
// copies where the core's memory is not laid out as the array (or is temporary), and checked
// conversions of what callers pass in.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg::python {

namespace py = pybind11;

// A read-only array over `data` (strides in bytes) that keeps `owner` alive.
template <typename T>
py::array readOnlyView(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
    py::array_t<T> view(std::move(shape), std::move(strides), data, owner);
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return std::move(view);
}

// A new V x 3 float64 array holding `x`.
py::array_t<double> positionsArray(const Positions& x);
// A new 1-D float64 array holding `v`.
py::array_t<double> vectorArray(const Eigen::VectorXd& v);

// `value` as V x 3 positions (any array-like of numbers); ValueError naming `what` otherwise.
// `rows` >= 0: the row count it must have.
Positions positionsFrom(py::handle value, const std::string& what, Eigen::Index rows = -1);
// `value` as a vector of `size` numbers; ValueError naming `what` otherwise.
Eigen::VectorXd vectorFrom(py::handle value, const std::string& what, Eigen::Index size);

// `value` as a C-contiguous float64 array, the same object when it already is one (no copy).
py::array_t<double, py::array::c_style> float64Array(py::handle value, const std::string& what);
// `value` as a C-contiguous int32 array of indices in [0, limit), the same object when it
// already is one; other integer types are converted after a range check.
py::array_t<int32_t, py::array::c_style> indexArray(py::handle value, const std::string& what, long long limit);

}  // namespace sdg::python
