#pragma once
// --benchmark-slider FOLDER: opens FOLDER in the real main window, decomposes it with a small K,
// selects the component with the largest support, shows the edited pose, then moves the weight
// slider through `steps` positions the way a drag does (QSlider::setValue -> Document ->
// PoseModel::pose -> vtkPoints in place -> repaint) and waits for each repaint. Prints the
// update rate and the time spent in PoseModel::pose; quits with 0.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <vector>

namespace studio {

class MainWindow;

struct SliderBenchmarkResult {
    int updates = 0;
    double seconds = 0;
    double updatesPerSecond = 0;
    double poseMeanMs = 0, poseP95Ms = 0;
    double frameMeanMs = 0, frameP95Ms = 0;  // slider move to repainted view
    double syncMeanMs = 0;                   // of which the slider's handlers (pose, vtkPoints, normals)
    double paintMeanMs = 0;                  // of which VtkViewWidget::paintGL (VTK render + blit)
};

class SliderBenchmark : public QObject {
    Q_OBJECT
public:
    SliderBenchmark(MainWindow* window, int components, int iterations, int steps, const QString& method,
                    QObject* parent = nullptr);
    void start(const QString& folder);
    // Runs the drag on a window that already has a result (for tests); blocks while it runs,
    // processing events.
    static SliderBenchmarkResult drag(MainWindow* window, int steps);

private:
    void fail(const QString& message);

    MainWindow* window_;
    int components_, iterations_, steps_;
    QString method_;
    QElapsedTimer clock_;
};

}  // namespace studio
