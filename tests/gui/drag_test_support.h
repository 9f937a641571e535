#pragma once
// Drag helpers of the GUI tests of app/studio/editing (test_editing, test_handles).
#include <QPoint>
#include <QPointF>
#include <QRect>
#include <QString>
#include <memory>
#include <vector>

#include "gui_test_support.h"

class QSlider;
class QWidget;
namespace studio {
class MainWindow;
}

namespace guitest {

double pixelDistance(const QPointF& a, const QPointF& b);

// A drag the weights can follow by construction: vertex `vertex`, shown at `from` (a pixel where
// the view picks that very vertex), goes to `to`, its projection in the pose of a training
// frame's weights (frame `frame`), which the solver can reach with those weights. Among the
// vertices that move far enough on screen, the one whose motion is most parallel to the view
// plane (the drag moves the handle in that plane).
struct DragPlan {
    int vertex = -1;
    int frame = -1;
    QPoint from, to;
};

DragPlan planDrag(studio::MainWindow& window, int excludedFrame, int onlyFrame = -1, double minimumPixels = 40,
                  const std::vector<QPointF>& avoid = {});

// With SPARSEDG_SCREENSHOT_DIR set, the window as shown now, to DIR/<name>.png (to look at).
void saveScreenshot(studio::MainWindow& window, const QString& name);

// Presses at `from`, moves to `to` in `steps` mouse moves (events processed in between, so that
// solves land while the drag goes on), releases at `to`.
void mouseDrag(QWidget* widget, QPoint from, QPoint to, int steps, Qt::MouseButton button = Qt::LeftButton);

// The pixel of vertex v in the edited pose shown now.
QPointF shownVertexPixel(studio::MainWindow& window, int v);

QRect sliderHandleRect(QSlider* slider);

// The bundled example decomposed with K components (3 iterations, the settings dock's method
// `methodIndex`: 0 deformation gradients, 1 vertex SPLOCS), the weights of `frame`, the Drag tool
// on with `falloff` (0: weights only) and the view rendered once; null if a step fails.
std::unique_ptr<studio::MainWindow> exampleReadyToDrag(int components, int frame, double falloff = 0.0, int methodIndex = 0);

// A vertex of the shown pose, inside the view and at least 80 px from both ends of the drag,
// that the view picks at its own pixel (returned in `pixel`); -1 if there is none.
int vertexAwayFromDrag(studio::MainWindow& window, const DragPlan& plan, QPoint* pixel);

}  // namespace guitest
