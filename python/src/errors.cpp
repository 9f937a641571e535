#include "errors.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace sdg::python {

namespace {

PyObject* cancelled = nullptr;

}  // namespace

py::handle cancelledType() { return cancelled; }

void registerErrors(py::module_& m) {
    cancelled = PyErr_NewExceptionWithDoc(
        "sparsedg.Cancelled",
        "The progress callable returned False: the operation stopped and nothing was returned or written.",
        PyExc_Exception, nullptr);
    m.attr("Cancelled") = py::handle(cancelled);
    // Translators run in reverse order of registration: the specific ones last.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Cancelled& e) {
            PyErr_SetString(cancelled, e.what());
        } catch (const ParameterError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const Error& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        }
    });
}

void raiseOSError(const std::string& message, const std::string& path) {
    if (path.empty()) {
        PyErr_SetString(PyExc_OSError, message.c_str());
    } else {
        // OSError(errno, strerror, filename) picks FileNotFoundError for ENOENT.
        py::object error = py::reinterpret_borrow<py::object>(PyExc_OSError)(ENOENT, message, path);
        PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    }
    throw py::error_already_set();
}

void requireExists(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) raiseOSError(std::strerror(ENOENT), path);
}

}  // namespace sdg::python
