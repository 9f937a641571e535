// sparsedg-studio: the desktop application. See startup_options.h for the command line.
#include <QApplication>
#include <QThreadPool>
#include <QSettings>
#include <QStandardPaths>
#include <cstdio>
#include <cstdlib>

#include "gui_thread_setup.h"
#include "main_window.h"
#include "opengl_setup.h"
#include "screenshot_runner.h"
#include "slider_benchmark.h"
#include "startup_options.h"

namespace {

// A cancelled core computation ends only at its next progress report (up to a solver iteration).
// On quit, do not make the user wait for it: nothing it computes would be used, and files are
// written atomically by the core.
int leave(int code) {
    if (QThreadPool::globalInstance()->activeThreadCount() > 0) {
        std::fflush(stdout);
        std::fflush(stderr);
        std::_Exit(code);
    }
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    studio::configureOpenGLBeforeApplication();
    studio::configureGuiThreadCompute();
    QApplication app(argc, argv);
    studio::setApplicationIdentity();

    studio::StartupOptions options;
    QString message;
    int exitCode = 0;
    if (!studio::parseStartupOptions(app.arguments(), options, message, exitCode)) {
        std::fprintf(exitCode ? stderr : stdout, "%s\n", qPrintable(message));
        return exitCode;
    }
    const bool scripted = !options.screenshotDir.isEmpty() || !options.benchmarkFolder.isEmpty();
    if (scripted) {
        // Scripted runs neither read nor change the user's settings and layout.
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    studio::MainWindow window;
    if (!options.benchmarkFolder.isEmpty()) {
        auto* benchmark = new studio::SliderBenchmark(&window, options.components, options.iterations, options.benchmarkSteps,
                                                      options.method, &window);
        benchmark->start(options.benchmarkFolder);
        return leave(app.exec());
    }
    if (!options.screenshotDir.isEmpty()) {
        auto* runner = new studio::ScreenshotRunner(&window, options.screenshotDir, options.components, options.iterations,
                                                    options.method, &window);
        runner->start(options.open);
        return leave(app.exec());
    }
    window.show();
    if (!options.open.isEmpty()) {
        window.openPath(options.open);
    } else if (!options.noExample) {
        window.openExample();
    }
    return leave(app.exec());
}
