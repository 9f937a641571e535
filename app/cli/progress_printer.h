#pragma once
// Progress on stderr: a redrawn bar on a terminal, plain lines otherwise (logs, pipes). Solver
// iterations are always printed as lines, so the objective of every iteration stays visible.
#include <atomic>
#include <chrono>
#include <string>

#include "sparsedg/core/progress.h"

namespace sdg::cli {

// Set by SIGINT (Ctrl-C); the callback then asks the core to stop.
extern std::atomic<bool> interrupted;
void installInterruptHandler();

class ProgressPrinter {
public:
    explicit ProgressPrinter(bool quiet = false);
    ~ProgressPrinter();
    ProgressCallback callback();
    void finishLine();

private:
    bool onProgress(const ProgressInfo& info);
    bool terminal_;
    bool quiet_;
    bool barShown_ = false;
    std::string lastStage_;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace sdg::cli
