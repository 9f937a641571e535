#pragma once
// The core's progress callback for work that runs with the GIL released: each report takes the
// GIL briefly, runs Python's signal handlers (Ctrl-C raises KeyboardInterrupt there, as Python
// itself would between bytecodes) and calls the Python progress callable, if any, as
// progress(stage, step, objective). A False return, an exception or an interrupt makes the
// callback return false, so that the core stops and throws Cancelled; raisePending() then raises
// what stopped it in Python. Reports may come from any thread.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/progress.h"

namespace sdg::python {

namespace py = pybind11;

class ProgressBridge {
public:
    // `callable`: None, or called as callable(stage: str, step: int, objective: float) -> bool.
    explicit ProgressBridge(py::object callable);
    ~ProgressBridge();
    ProgressBridge(const ProgressBridge&) = delete;
    ProgressBridge& operator=(const ProgressBridge&) = delete;

    // The callback for the core (it refers to this bridge: keep the bridge alive while it runs).
    ProgressCallback callback();

    // After the core threw Cancelled, with the GIL held: raises the exception that progress
    // raised (KeyboardInterrupt for Ctrl-C), else sparsedg.Cancelled.
    [[noreturn]] void raiseCancelled();

private:
    bool report(const ProgressInfo& info);

    py::object callable_;
    std::unique_ptr<py::error_already_set> error_;  // what stopped the work (touched with the GIL held)
    bool stopped_ = false;
};

// Runs `work` with the GIL released and a bridge's callback for `progress`; a cancel raises in
// Python as ProgressBridge::raiseCancelled says. `work` gets the callback.
template <typename Work>
auto withProgress(const py::object& progress, Work&& work) -> decltype(work(ProgressCallback())) {
    ProgressBridge bridge(progress);
    const ProgressCallback callback = bridge.callback();
    try {
        py::gil_scoped_release release;
        return work(callback);
    } catch (const Cancelled&) {
        bridge.raiseCancelled();
    }
}

}  // namespace sdg::python
