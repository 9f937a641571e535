#pragma once
// File system paths from Python values: a str or an os.PathLike (pathlib.Path), or a list of them.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace sdg::python {

namespace py = pybind11;

// One path; ValueError naming `what` for anything else.
std::string pathArgument(py::handle value, const std::string& what);
// One path or a non-empty list of them.
std::vector<std::string> pathsArgument(py::handle value, const std::string& what);

}  // namespace sdg::python
