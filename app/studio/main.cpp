// sparsedg-studio: the desktop application. See startup_options.h for the command line.
#include <QApplication>
#include <QThreadPool>
#include <QSettings>
#include <QStandardPaths>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "document/document.h"
#include "startup/gui_thread_setup.h"
#include "window/main_window.h"
#include "startup/opengl_setup.h"
#include "scripted/screenshot_runner.h"
#include "window/unsaved_work_guard.h"
#include "scripted/slider_benchmark.h"
#include "startup/startup_options.h"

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
    if (scripted) {
        window.setRestorePolicy(studio::MainWindow::RestorePolicy::Skip);
        // A scripted run's work is its output: it quits without asking about it.
        window.unsavedWork()->setQuestion(
            [](const QString&, const QString&) { return studio::UnsavedWorkGuard::Answer::Discard; });
    }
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
    window.setRestorePolicy(options.restore == studio::StartupOptions::Restore::Accept ? studio::MainWindow::RestorePolicy::Accept
                            : options.restore == studio::StartupOptions::Restore::Skip  ? studio::MainWindow::RestorePolicy::Skip
                                                                                        : studio::MainWindow::RestorePolicy::Ask);
    if (!options.setWeights.isEmpty()) {
        // Once, after the first result opens (and after a restore, which it then edits).
        auto connection = std::make_shared<QMetaObject::Connection>();
        *connection = QObject::connect(&window, &studio::MainWindow::resultOpened, &window, [&window, &options, connection]() {
            QObject::disconnect(*connection);
            for (const auto& [k, w] : options.setWeights) window.document()->setWeight(k, w);
        });
    }
    window.show();
    if (!options.open.isEmpty()) {
        window.openPath(options.open);
    } else if (!options.noExample) {
        window.openExample();
    }
    return leave(app.exec());
}
