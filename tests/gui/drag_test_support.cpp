// Drag helpers of the GUI tests of app/studio/editing (test_editing, test_handles): drag plans
// the weights can follow, mouse drags, screenshots, the example ready to drag.
#include "drag_test_support.h"

#include <QApplication>
#include <QDir>
#include <QTimer>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTextStream>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include "docks/component_dock.h"
#include "docks/component_model.h"
#include "docks/timeline_dock.h"
#include "document/document.h"
#include "document/weight_range.h"
#include "editing/drag_tool.h"
#include "editing/edit_history.h"
#include "editing/marker_fit.h"
#include "jobs/background_job.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"
#include "view/vtk_view_widget.h"
#include "window/edit_actions.h"
#include "window/main_window.h"

using namespace studio;

namespace guitest {

double pixelDistance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }


DragPlan planDrag(MainWindow& window, int excludedFrame, int onlyFrame, double minimumPixels,
                  const std::vector<QPointF>& avoid) {
    VtkViewWidget* view = window.view();
    const ResultBundle& result = *window.document()->result();
    const sdg::Positions shown = window.scene()->shownPositions();
    const Eigen::MatrixXd& W = result.decomposition->solution.weights;
    double direction[3];
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
    const Eigen::Vector3d n(direction[0], direction[1], direction[2]);
    const QRectF inside = QRectF(view->rect()).adjusted(20, 20, -20, -20);
    struct Candidate {
        double depthShare;
        DragPlan plan;
    };
    std::vector<Candidate> candidates;
    for (int f = 0; f < W.rows(); ++f) {
        if (f == excludedFrame || (onlyFrame >= 0 && f != onlyFrame) || W.row(f).minCoeff() < kMinWeight || W.row(f).maxCoeff() > kMaxWeight)
            continue;
        const sdg::Positions goal = result.poses->pose(W.row(f).transpose());
        for (int v = 0; v < shown.rows(); ++v) {
            const Eigen::Vector3d a = shown.row(v).transpose(), b = goal.row(v).transpose();
            const QPointF from = view->project(a), to = view->project(b);
            if (pixelDistance(from, to) < minimumPixels || !inside.contains(from) || !inside.contains(to)) continue;
            // Far from what must stay clear (other handles): 80 px from both ends of the drag.
            if (std::any_of(avoid.begin(), avoid.end(),
                            [&](const QPointF& p) { return pixelDistance(p, from) < 80 || pixelDistance(p, to) < 80; }))
                continue;
            candidates.push_back({std::abs(n.dot(b - a)) / (b - a).norm(), DragPlan{v, f, from.toPoint(), to.toPoint()}});
        }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.depthShare < y.depthShare; });
    for (size_t i = 0; i < std::min<size_t>(candidates.size(), 400); ++i) {
        if (view->pickVertex(QPointF(candidates[i].plan.from)) == candidates[i].plan.vertex) {
            qInfo("drag plan: vertex %d towards its place in frame %d's pose, (%d, %d) -> (%d, %d), depth share of the motion %.3f",
                  candidates[i].plan.vertex, candidates[i].plan.frame, candidates[i].plan.from.x(), candidates[i].plan.from.y(),
                  candidates[i].plan.to.x(), candidates[i].plan.to.y(), candidates[i].depthShare);
            return candidates[i].plan;
        }
    }
    return {};
}

// With SPARSEDG_SCREENSHOT_DIR set, the window as shown now, to DIR/<name>.png (to look at).
void saveScreenshot(MainWindow& window, const QString& name) {
    const QString dir = qEnvironmentVariable("SPARSEDG_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    viewImage(window);
    window.grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

// Presses at `from`, moves to `to` in `steps` mouse moves (events processed in between, so that
// solves land while the drag goes on), releases at `to`.
void mouseDrag(QWidget* widget, QPoint from, QPoint to, int steps, Qt::MouseButton button) {
    QTest::mousePress(widget, button, {}, from);
    for (int i = 1; i <= steps; ++i) {
        const QPoint p = from + (to - from) * i / steps;
        QTest::mouseMove(widget, p);
        QTest::qWait(15);
    }
    QTest::mouseRelease(widget, button, {}, to);
}

// The pixel of vertex v in the edited pose shown now.
QPointF shownVertexPixel(MainWindow& window, int v) {
    return window.view()->project(window.scene()->shownPositions().row(v).transpose());
}

QRect sliderHandleRect(QSlider* slider) {
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = slider->orientation();
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    option.singleStep = slider->singleStep();
    option.pageStep = slider->pageStep();
    option.tickPosition = slider->tickPosition();
    option.tickInterval = slider->tickInterval();
    option.upsideDown = slider->invertedAppearance();
    option.subControls = QStyle::SC_All;
    return slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider);
}

// The bundled example decomposed with K components (3 iterations, the settings dock's method
// `methodIndex`: 0 deformation gradients, 1 vertex SPLOCS), the weights of `frame`, the Drag tool
// on with `falloff` (0: weights only) and the view rendered once; null if a step fails.
std::unique_ptr<MainWindow> exampleReadyToDrag(int components, int frame, double falloff, int methodIndex) {
    auto window = newWindow();
    if (!openFolder(*window, kExample) || !decompose(*window, components, 3, methodIndex)) return nullptr;
    window->dragFalloffBox()->setValue(falloff);
    window->setFrame(frame);
    window->weightsFromFrameAction()->trigger();
    window->dragToolAction()->trigger();
    if (!window->dragTool()->isActive()) return nullptr;
    viewImage(*window);
    return window;
}

// A vertex of the shown pose, inside the view and at least 80 px from both ends of the drag,
// that the view picks at its own pixel (returned in `pixel`); -1 if there is none.
int vertexAwayFromDrag(MainWindow& window, const DragPlan& plan, QPoint* pixel) {
    VtkViewWidget* view = window.view();
    const sdg::Positions shown = window.scene()->shownPositions();
    const QRectF inside = QRectF(view->rect()).adjusted(20, 20, -20, -20);
    for (int v = 0; v < shown.rows(); v += 7) {
        const QPointF p = view->project(shown.row(v).transpose());
        if (!inside.contains(p) || pixelDistance(p, plan.from) < 80 || pixelDistance(p, plan.to) < 80) continue;
        if (view->pickVertex(QPointF(p.toPoint())) == v) {
            *pixel = p.toPoint();
            return v;
        }
    }
    return -1;
}

}  // namespace guitest
