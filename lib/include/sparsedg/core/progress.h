#pragma once
// Progress reporting and cancellation without any GUI dependency: long operations call the
// callback now and then; returning false asks them to stop (they then throw sdg::Cancelled).
#include <functional>
#include <string>

namespace sdg {

struct ProgressInfo {
    std::string stage;       // "loading", "geodesics", "features", "init", "iteration", ...
    int step = 0;            // 1-based step within the stage
    int total = 0;           // number of steps in the stage (0 = unknown)
    double objective = 0.0;  // current objective, for solver iterations (0 otherwise)
    std::string message;     // optional human-readable detail
    // Only a cancellation check from inside a long step (several per second): nothing new to
    // display; `stage` names the step that polls ("component step").
    bool pollOnly = false;
};

using ProgressCallback = std::function<bool(const ProgressInfo&)>;

// Calls the callback if there is one; throws Cancelled when it returns false.
void reportProgress(const ProgressCallback& callback, const ProgressInfo& info);

}  // namespace sdg
