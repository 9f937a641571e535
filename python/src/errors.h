#pragma once
// The core's exceptions as Python's (docs/python.md, "Errors"):
//   sdg::ParameterError   ValueError (a bad keyword or value)
//   sdg::InputError       ValueError for data passed in as arrays; OSError where a file is read
//                         or written (fileOperation), FileNotFoundError for a missing one
//   sdg::Cancelled        sparsedg.Cancelled when progress returned False; the exception that
//                         progress raised, KeyboardInterrupt for Ctrl-C (progress_bridge.h)
//   other sdg::Error      RuntimeError
#include <pybind11/pybind11.h>

#include <string>

#include "sparsedg/core/errors.h"

namespace sdg::python {

namespace py = pybind11;

// Registers sparsedg.Cancelled and the translation of the core's exceptions into `m`.
void registerErrors(py::module_& m);

// The Python class sparsedg.Cancelled (a subclass of Exception).
py::handle cancelledType();

// OSError (FileNotFoundError when it names a missing file) with `message`. Needs the GIL.
[[noreturn]] void raiseOSError(const std::string& message, const std::string& path = {});

// FileNotFoundError (errno ENOENT, the path) when `path` does not exist.
void requireExists(const std::string& path);

// Runs `work` (which may release the GIL inside) and turns the core's file errors (sdg::InputError
// and any other sdg::Error but a ParameterError) into OSError with the core's message.
template <typename Work>
auto fileOperation(Work&& work) -> decltype(work()) {
    try {
        return work();
    } catch (const ParameterError&) {
        throw;
    } catch (const Error& e) {
        raiseOSError(e.what());
    }
}

}  // namespace sdg::python
