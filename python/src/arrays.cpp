#include "arrays.h"

#include <algorithm>

namespace sdg::python {

namespace {

using Float64Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shapeOf(const py::array& a) { return py::str(py::tuple(a.attr("shape"))).cast<std::string>(); }

}  // namespace

py::array_t<double> positionsArray(const Positions& x) {
    py::array_t<double> out({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(3)});
    std::copy(x.data(), x.data() + x.size(), out.mutable_data());  // both row-major
    return out;
}

py::array_t<double> vectorArray(const Eigen::VectorXd& v) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    std::copy(v.data(), v.data() + v.size(), out.mutable_data());
    return out;
}

py::array_t<double, py::array::c_style> float64Array(py::handle value, const std::string& what) {
    // The same object when it is a C-contiguous float64 array already (NumPy's asarray rule).
    Float64Array a = Float64Array::ensure(value);
    if (!a) throw py::value_error(what + " must be an array of numbers");
    return a;
}

Positions positionsFrom(py::handle value, const std::string& what, Eigen::Index rows) {
    const Float64Array a = Float64Array::ensure(value);
    if (!a) throw py::value_error(what + " must be an array of numbers, N x 3");
    if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error(what + " must be N x 3, got shape " + shapeOf(a));
    if (rows >= 0 && a.shape(0) != rows)
        throw py::value_error(what + " has " + std::to_string(a.shape(0)) + " rows, expected " + std::to_string(rows));
    Positions x(a.shape(0), 3);
    std::copy(a.data(), a.data() + a.size(), x.data());
    if (!x.allFinite()) throw py::value_error(what + " has a NaN or infinite coordinate");
    return x;
}

Eigen::VectorXd vectorFrom(py::handle value, const std::string& what, Eigen::Index size) {
    const Float64Array a = Float64Array::ensure(value);
    if (!a) throw py::value_error(what + " must be an array of " + std::to_string(size) + " numbers");
    if (a.ndim() != 1 || a.shape(0) != size)
        throw py::value_error(what + " must hold " + std::to_string(size) + " numbers, got shape " + shapeOf(a));
    Eigen::VectorXd v(size);
    std::copy(a.data(), a.data() + size, v.data());
    if (!v.allFinite()) throw py::value_error(what + " has a NaN or infinite value");
    return v;
}

py::array_t<int32_t, py::array::c_style> indexArray(py::handle value, const std::string& what, long long limit) {
    const py::module_ numpy = py::module_::import("numpy");
    const py::array a = numpy.attr("asarray")(value);
    const char kind = a.dtype().kind();
    if (a.size() > 0 && kind != 'i' && kind != 'u')
        throw py::value_error(what + " must be integers, got dtype " + py::str(a.dtype()).cast<std::string>());
    if (a.size() > 0) {
        const long long low = a.attr("min")().cast<long long>(), high = a.attr("max")().cast<long long>();
        if (low < 0 || high >= limit)
            throw py::value_error(what + " holds index " + std::to_string(low < 0 ? low : high) + ", out of range (0.." +
                                  std::to_string(limit - 1) + ")");
    }
    // The same object when it is a C-contiguous int32 array already.
    return py::array_t<int32_t, py::array::c_style | py::array::forcecast>::ensure(a);
}

}  // namespace sdg::python
