#include "paths.h"

namespace sdg::python {

namespace {

bool isPath(py::handle value) { return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"); }

}  // namespace

std::string pathArgument(py::handle value, const std::string& what) {
    if (!isPath(value))
        throw py::value_error(what + " must be a path (str or os.PathLike), got " + py::repr(value).cast<std::string>());
    const py::module_ os = py::module_::import("os");
    return os.attr("fsdecode")(os.attr("fspath")(value)).cast<std::string>();
}

std::vector<std::string> pathsArgument(py::handle value, const std::string& what) {
    if (isPath(value) || !py::isinstance<py::sequence>(value)) return {pathArgument(value, what)};
    std::vector<std::string> paths;
    for (py::handle p : py::reinterpret_borrow<py::sequence>(value)) paths.push_back(pathArgument(p, what));
    if (paths.empty()) throw py::value_error(what + ": the list of paths is empty");
    return paths;
}

}  // namespace sdg::python
