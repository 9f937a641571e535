#include "progress_printer.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace sdg::cli {

std::atomic<bool> interrupted{false};

void installInterruptHandler() {
    std::signal(SIGINT, [](int) { interrupted = true; });
    std::signal(SIGTERM, [](int) { interrupted = true; });
}

ProgressPrinter::ProgressPrinter(bool quiet) : terminal_(isatty(STDERR_FILENO) != 0), quiet_(quiet) {}

ProgressPrinter::~ProgressPrinter() { finishLine(); }

ProgressCallback ProgressPrinter::callback() {
    return [this](const ProgressInfo& info) { return onProgress(info); };
}

void ProgressPrinter::finishLine() {
    if (barShown_) std::fputc('\n', stderr);
    barShown_ = false;
}

bool ProgressPrinter::onProgress(const ProgressInfo& info) {
    if (interrupted) return false;
    if (quiet_ || info.pollOnly) return true;
    if (info.stage == "iteration") {
        finishLine();
        // 0-based and formatted as the reference SPLOCS tool prints it, so traces can be diffed.
        std::fprintf(stderr, "iteration %03d, E=%f\n", info.step - 1, info.objective);
        return true;
    }
    const auto now = std::chrono::steady_clock::now();
    const bool stageChanged = info.stage != lastStage_;
    const bool last = info.total > 0 && info.step == info.total;
    if (terminal_) {
        if (!stageChanged && !last && now - lastDraw_ < std::chrono::milliseconds(100)) return true;
        if (stageChanged) finishLine();
        const int width = 30;
        const int filled = info.total > 0 ? width * info.step / info.total : 0;
        std::fprintf(stderr, "\r%-10s [%s%s] %d/%d %s", info.stage.c_str(), std::string(filled, '#').c_str(),
                     std::string(width - filled, ' ').c_str(), info.step, info.total, info.message.c_str());
        std::fflush(stderr);
        barShown_ = true;
    } else if (stageChanged || last || now - lastDraw_ > std::chrono::seconds(2)) {
        std::fprintf(stderr, "%s %d/%d%s%s\n", info.stage.c_str(), info.step, info.total,
                     info.message.empty() ? "" : " ", info.message.c_str());
    }
    lastStage_ = info.stage;
    lastDraw_ = now;
    return true;
}

}  // namespace sdg::cli
