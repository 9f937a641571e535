#include "scripted/slider_benchmark.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QEventLoop>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <algorithm>
#include <cstdio>

#include "jobs/background_job.h"
#include "docks/component_dock.h"
#include "jobs/decomposition_job.h"
#include "document/document.h"
#include "window/main_window.h"
#include "docks/settings_dock.h"
#include "view/vtk_view_widget.h"

namespace studio {

namespace {

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const size_t i = std::min(values.size() - 1, static_cast<size_t>(p * static_cast<double>(values.size() - 1) + 0.5));
    return values[i];
}

double mean(const std::vector<double>& values) {
    double s = 0;
    for (double v : values) s += v;
    return values.empty() ? 0 : s / static_cast<double>(values.size());
}

}  // namespace

SliderBenchmark::SliderBenchmark(MainWindow* window, int components, int iterations, int steps, const QString& method,
                                 QObject* parent)
    : QObject(parent), window_(window), components_(components), iterations_(iterations), steps_(steps), method_(method) {}

SliderBenchmarkResult SliderBenchmark::drag(MainWindow* window, int steps) {
    SliderBenchmarkResult result;
    const ResultBundle& bundle = *window->document()->result();
    const auto largest = std::max_element(bundle.supportShare.begin(), bundle.supportShare.end());
    window->componentDock()->selectComponent(static_cast<int>(largest - bundle.supportShare.begin()));
    window->setViewMode(ViewMode::EditedPose);
    QSlider* slider = window->componentDock()->weightSlider();
    VtkViewWidget* view = window->view();
    // Let the first frames (shader compilation, buffer allocation) happen before measuring.
    for (int i = 0; i < 3; ++i) {
        slider->setValue(slider->minimum() + i);
        const int before = view->paintCount();
        QElapsedTimer wait;
        wait.start();
        while (view->paintCount() == before && wait.elapsed() < 5000) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }

    std::vector<double> poseMs, frameMs, paintMs, syncMs;
    const int low = 0, high = slider->maximum() / 2 * 2;  // 0 .. 2 in slider units (weights 0 .. 2)
    int value = low, direction = 1;
    slider->setSliderDown(true);  // pressed, as a mouse drag (the view shows the preview pose)
    QElapsedTimer total;
    total.start();
    for (int i = 0; i < steps; ++i) {
        value += direction * 3;  // 0.03 per mouse move, a brisk drag
        if (value >= high || value <= low) direction = -direction;
        QElapsedTimer frame;
        frame.start();
        const int before = view->paintCount();
        slider->setValue(value);
        syncMs.push_back(static_cast<double>(frame.nsecsElapsed()) * 1e-6);
        poseMs.push_back(window->scene()->lastPoseMilliseconds());
        while (view->paintCount() == before && frame.elapsed() < 5000) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        frameMs.push_back(static_cast<double>(frame.nsecsElapsed()) * 1e-6);
        paintMs.push_back(view->lastPaintMilliseconds());
    }
    result.seconds = static_cast<double>(total.nsecsElapsed()) * 1e-9;
    slider->setSliderDown(false);
    result.updates = steps;
    result.updatesPerSecond = result.seconds > 0 ? steps / result.seconds : 0;
    result.poseMeanMs = mean(poseMs);
    result.poseP95Ms = percentile(poseMs, 0.95);
    result.frameMeanMs = mean(frameMs);
    result.frameP95Ms = percentile(frameMs, 0.95);
    result.paintMeanMs = mean(paintMs);
    result.syncMeanMs = mean(syncMs);
    return result;
}

void SliderBenchmark::start(const QString& folder) {
    window_->setErrorDialogsEnabled(false);
    connect(window_, &MainWindow::errorReported, this, [this](const QString& title, const QString& message) {
        fail(title + QStringLiteral(": ") + message);
    });
    connect(window_, &MainWindow::sequenceOpened, this, [this]() {
        std::printf("benchmark: loaded in %.1f s\n", static_cast<double>(clock_.elapsed()) / 1000.0);
        std::fflush(stdout);
        SettingsDock* settings = window_->settingsDock();
        settings->methodBox()->setCurrentIndex(method_ == QLatin1String("vertex") ? 1 : 0);
        settings->componentsBox()->setValue(components_);
        settings->iterationsBox()->setValue(iterations_);
        clock_.restart();
        window_->startDecomposition();
    }, Qt::QueuedConnection);
    connect(window_->decompositionJob(), &DecompositionJob::resultReady, this, [this]() {
        std::printf("benchmark: decomposed (K = %d, %d iterations) in %.1f s\n", components_, iterations_,
                    static_cast<double>(clock_.elapsed()) / 1000.0);
        std::fflush(stdout);
        const ResultBundle& bundle = *window_->document()->result();
        const SliderBenchmarkResult r = drag(window_, steps_);
        std::printf("benchmark: %d vertices, %d triangles, method %s, K = %d, view %dx%d\n",
                    static_cast<int>(bundle.decomposition->reference.rows()), static_cast<int>(bundle.decomposition->faces.rows()),
                    sdg::methodName(bundle.decomposition->method()), bundle.componentCount(), window_->view()->width(),
                    window_->view()->height());
        std::printf("benchmark: %d slider updates in %.2f s = %.1f updates/s (slider move to repainted view: mean %.1f ms, p95 %.1f ms, "
                    "of which the slider's handlers %.1f ms and paintGL %.1f ms; PoseModel::pose mean %.2f ms, p95 %.2f ms)\n",
                    r.updates, r.seconds, r.updatesPerSecond, r.frameMeanMs, r.frameP95Ms, r.syncMeanMs, r.paintMeanMs, r.poseMeanMs, r.poseP95Ms);
        std::fflush(stdout);
        window_->close();
        QCoreApplication::exit(0);
    }, Qt::QueuedConnection);
    connect(window_->decompositionJob(), &BackgroundJob::progress, this,
            [](const QString& stage, int step, int total, double objective, const QString&) {
                std::printf("benchmark: %s %d/%d %g\n", qPrintable(stage), step, total, objective);
                std::fflush(stdout);
            });
    window_->resize(1280, 860);
    window_->show();
    clock_.start();
    window_->openSequenceFolder(folder);
}

void SliderBenchmark::fail(const QString& message) {
    std::fprintf(stderr, "benchmark: %s\n", qPrintable(message));
    QCoreApplication::exit(1);
}

}  // namespace studio
