#include "progress_bridge.h"

#include "errors.h"
#include "sparsedg/core/errors.h"

namespace sdg::python {

ProgressBridge::ProgressBridge(py::object callable) : callable_(std::move(callable)) {
    if (!callable_.is_none() && !PyCallable_Check(callable_.ptr()))
        throw py::value_error("progress must be callable as progress(stage, step, objective) -> bool, or None");
}

ProgressBridge::~ProgressBridge() = default;  // destroyed with the GIL held (withProgress)

ProgressCallback ProgressBridge::callback() {
    return [this](const ProgressInfo& info) { return report(info); };
}

bool ProgressBridge::report(const ProgressInfo& info) {
    py::gil_scoped_acquire gil;
    if (stopped_) return false;
    try {
        // Ctrl-C: Python's SIGINT handler raises KeyboardInterrupt here (main thread only).
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (callable_.is_none()) return true;
        const py::object answer = callable_(info.stage, info.step, info.objective);
        if (answer.is_none() || PyObject_IsTrue(answer.ptr()) == 1) return true;  // None: go on (a print)
        stopped_ = true;
        return false;
    } catch (py::error_already_set& e) {
        error_ = std::make_unique<py::error_already_set>(std::move(e));
        stopped_ = true;
        return false;
    }
}

void ProgressBridge::raiseCancelled() {
    if (error_) {
        error_->restore();
        error_.reset();
        throw py::error_already_set();
    }
    PyErr_SetString(cancelledType().ptr(), "cancelled: progress returned False");
    throw py::error_already_set();
}

}  // namespace sdg::python
