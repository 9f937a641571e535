// GUI tests of SparseDG Studio: Editing: the Drag tool, local edits, undo and redo (app/studio/editing).
// They drive the real main window on an X display; run one with `test_editing <function>`.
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

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

namespace {

double pixelDistance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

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

DragPlan planDrag(MainWindow& window, int excludedFrame, int onlyFrame = -1, double minimumPixels = 40,
                  const std::vector<QPointF>& avoid = {}) {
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
void mouseDrag(QWidget* widget, QPoint from, QPoint to, int steps, Qt::MouseButton button = Qt::LeftButton) {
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
std::unique_ptr<MainWindow> exampleReadyToDrag(int components, int frame, double falloff = 0.0, int methodIndex = 0) {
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

}  // namespace

class TestEditing : public StudioGuiTest {
    Q_OBJECT
private slots:
    // Drag tool with real mouse events on the render widget: press on a rendered vertex, move,
    // release; the handle's vertex ends under the cursor; undo and redo restore exactly.
    void dragHandleFollowsCursorAndUndoes() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        const int startFrame = 5;
        window->setFrame(startFrame);
        window->weightsFromFrameAction()->trigger();
        const Eigen::VectorXd before = window->document()->weights();
        QVERIFY(sameBits(before, window->document()->result()->decomposition->solution.weights.row(startFrame).transpose()));
        QUndoStack* stack = window->history()->stack();
        QCOMPARE(stack->count(), 1);  // weights from frame: one step

        window->dragFalloffBox()->setValue(0.0);  // weights only: the drag changes the weights
        QCOMPARE(window->dragTool()->falloff(), 0.0);
        window->dragToolAction()->trigger();
        QVERIFY(window->dragTool()->isActive());
        QCOMPARE(window->scene()->mode(), ViewMode::EditedPose);
        VtkViewWidget* view = window->view();
        viewImage(*window);  // rendered once: the camera matches the view's size
        const DragPlan plan = planDrag(*window, startFrame);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");

        window->dragTool()->resetStatistics();
        mouseDrag(view, plan.from, plan.to, 12);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        const DragStatistics& stats = window->dragTool()->statistics();
        qInfo("example, K = 4, 1 handle: %d updates applied, %d positions dropped, update solve mean %.2f ms (max %.2f), "
              "mouse move to weights mean %.2f ms (max %.2f); solve at the release %.2f ms",
              stats.solves, stats.dropped, stats.solveMeanMs, stats.solveMaxMs, stats.latencyMeanMs, stats.latencyMaxMs, stats.finalMeanMs);
        QVERIFY(stats.solves >= 1);
        QCOMPARE(stats.finalSolves, 1);

        // One handle, on the dragged vertex; marker and vertex under the cursor.
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        const PinnedHandle handle = window->document()->handles()[0];
        QCOMPARE(handle.vertex, plan.vertex);
        QCOMPARE(view->handleMarkerCount(), 1);
        const double markerOff = pixelDistance(view->project(handle.target), QPointF(plan.to));
        const double vertexOff = pixelDistance(shownVertexPixel(*window, plan.vertex), QPointF(plan.to));
        qInfo("after the release: handle marker %.2f px, its vertex %.2f px from the cursor", markerOff, vertexOff);
        QVERIFY(markerOff <= 3.0);
        QVERIFY(vertexOff <= 3.0);
        const Eigen::VectorXd after = window->document()->weights();
        QVERIFY(!sameBits(after, before));
        QVERIFY((after - before).norm() > 1e-3);
        // The component list and the timeline show the new weights.
        window->componentDock()->selectComponent(0);
        for (int k = 0; k < after.size(); ++k)
            QCOMPARE(window->componentModel()->index(k, ComponentModel::WeightColumn).data(Qt::EditRole).toDouble(), after[k]);
        QTRY_COMPARE(window->timelineDock()->editedWeightLine(0), after[0]);
        QCOMPARE(window->componentDock()->weightSpin()->value(), std::round(after[0] * 100) / 100);

        // The whole press-move-release is one step; undo restores the weights bit for bit.
        QCOMPARE(stack->count(), 2);
        QVERIFY(window->undoAction()->isEnabled());
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), before));
        QVERIFY(window->document()->handles().empty());
        QCOMPARE(view->handleMarkerCount(), 0);
        QTRY_COMPARE(window->timelineDock()->editedWeightLine(0), before[0]);
        window->redoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), after));
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QVERIFY(window->document()->handles()[0] == handle);

        // Right-click on the handle removes it (one step, the weights stay); undo brings it back.
        QTest::mouseClick(view, Qt::RightButton, {}, view->project(handle.target).toPoint());
        QVERIFY(window->document()->handles().empty());
        QVERIFY(sameBits(window->document()->weights(), after));
        QCOMPARE(stack->count(), 3);
        window->undoAction()->trigger();
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        // Ctrl+Z twice: back to frame 5's weights, then to the rest pose.
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), before));
        window->undoAction()->trigger();
        QVERIFY(window->document()->weights().isZero(0.0));
        QVERIFY(!window->undoAction()->isEnabled());
    }

    // Two handles: one pinned (a click without a move) holds while the other is dragged. Both
    // targets are reachable with frame f's weights: the pin is placed in frame f's pose, the
    // weights go back to another frame's, and the other vertex is dragged to its place in f's pose.
    void pinnedHandleHoldsWhileAnotherIsDragged() {
        const int startFrame = 5;
        auto window = exampleReadyToDrag(4, startFrame);
        QVERIFY(window);
        VtkViewWidget* view = window->view();
        const DragPlan plan = planDrag(*window, startFrame);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");

        // In frame f's pose: pin a vertex far from the drag.
        window->setFrame(plan.frame);
        window->weightsFromFrameAction()->trigger();
        QCOMPARE(window->scene()->mode(), ViewMode::EditedPose);
        viewImage(*window);
        QPoint stillPixel;
        const int still = vertexAwayFromDrag(*window, plan, &stillPixel);
        QVERIFY(still >= 0);
        const Eigen::VectorXd frameWeights = window->document()->weights();
        QTest::mouseClick(view, Qt::LeftButton, {}, stillPixel);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QVERIFY(sameBits(window->document()->weights(), frameWeights));  // a pin alone moves nothing
        const PinnedHandle pinned = window->document()->handles()[0];
        QCOMPARE(pinned.vertex, still);

        // Back to the start frame's weights: the pinned vertex is off its handle now.
        window->setFrame(startFrame);
        window->weightsFromFrameAction()->trigger();
        viewImage(*window);
        const double offBefore = pixelDistance(shownVertexPixel(*window, still), view->project(pinned.target));
        QVERIFY(pixelDistance(shownVertexPixel(*window, plan.vertex), QPointF(plan.from)) < 1.0);
        const int steps = window->history()->stack()->count();

        mouseDrag(view, plan.from, plan.to, 12);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 2);
        QVERIFY(window->document()->handles()[0] == pinned);
        QCOMPARE(window->history()->stack()->count(), steps + 1);
        QCOMPARE(view->handleMarkerCount(), 2);
        const double stillOff = pixelDistance(shownVertexPixel(*window, still), view->project(pinned.target));
        const double draggedOff = pixelDistance(shownVertexPixel(*window, plan.vertex), QPointF(plan.to));
        qInfo("pinned vertex %d: %.2f px from its handle before the drag, %.2f px after; dragged vertex %.2f px from the cursor",
              still, offBefore, stillOff, draggedOff);
        QVERIFY(stillOff <= 3.0);
        QVERIFY(draggedOff <= 3.0);
    }

    // Several handles at once: a drag leaves its handle at its target, a second drag of another
    // vertex moves that one while the first holds its target (read from the Document: the edited
    // pose posed by the result's LocalEditor); the markers say which is a dragged target, which a
    // pin and which is held; undo of the second drag restores the state after the first bit for bit.
    void secondDragKeepsTheFirstHandleAtItsTarget() { checkTwoDrags(sdg::kDragFalloff); }

    // The same with falloff 0 (the weights alone): both handles keep their targets and undo
    // restores the first state; the weights reach both only as far as K weights can (printed).
    void secondDragKeepsTheFirstTargetWeightsOnly() { checkTwoDrags(0.0); }

private:
    void checkTwoDrags(double falloff) {
        const bool local = falloff > 0;
        const int startFrame = 5;
        auto window = exampleReadyToDrag(4, startFrame, falloff);
        QVERIFY(window);
        VtkViewWidget* view = window->view();
        Document* document = window->document();
        QUndoStack* stack = window->history()->stack();
        const auto posed = [&]() { return document->result()->editor->pose(document->editedPose()); };
        const double diagonal = diagonalOf(document->result()->decomposition->reference);
        const DragPlan first = planDrag(*window, startFrame);
        QVERIFY2(first.vertex >= 0, "no vertex to drag");
        mouseDrag(view, first.from, first.to, 12);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(document->handles().size()), 1);
        const PinnedHandle firstHandle = document->handles()[0];
        QCOMPARE(firstHandle.vertex, first.vertex);
        QVERIFY(!firstHandle.pin);  // a target a drag set
        const double firstOff = (posed().row(first.vertex).transpose() - firstHandle.target).norm() / diagonal;
        const sdg::EditedPose afterFirst = document->editedPose();
        const int steps = stack->count();

        // A Shift+click pin, drawn apart from the dragged target.
        viewImage(*window);
        const DragPlan second = planDrag(*window, -1, -1, 40, {view->project(firstHandle.target)});
        QVERIFY2(second.vertex >= 0 && second.vertex != first.vertex, "no second vertex to drag");
        if (qEnvironmentVariableIsEmpty("SPARSEDG_SCREENSHOT_DIR")) {
            mouseDrag(view, second.from, second.to, 12);
        } else {  // the same drag, with a look half way (the held handle in red)
            QTest::mousePress(view, Qt::LeftButton, {}, second.from);
            for (int i = 1; i <= 12; ++i) {
                QTest::mouseMove(view, second.from + (second.to - second.from) * i / 12);
                QTest::qWait(15);
                if (i == 6) {
                    QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isSolving(), kLong);
                    if (local) saveScreenshot(*window, QStringLiteral("dragging-second-handle"));
                }
            }
            QTest::mouseRelease(view, Qt::LeftButton, {}, second.to);
        }
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(static_cast<int>(document->handles().size()), 2);
        QVERIFY(document->handles()[0] == firstHandle);  // its target kept
        const sdg::Positions pose = posed();
        const double firstStays = (pose.row(first.vertex).transpose() - firstHandle.target).norm() / diagonal;
        const double secondOff = (pose.row(second.vertex).transpose() - document->handles()[1].target).norm() / diagonal;
        qInfo("first handle (vertex %d): %.2e of the diagonal from its target after its drag, %.2e after the second drag "
              "(vertex %d, %.2e from its target)", first.vertex, firstOff, firstStays, second.vertex, secondOff);
        if (local) {  // a local edit lands its handles and holds the others exactly
            QVERIFY(firstOff < 1e-4);
            QVERIFY(firstStays < 1e-4);
            QVERIFY(secondOff < 1e-4);
        }
        QCOMPARE(view->handleMarkerCount(), 2);
        QVERIFY(view->handleMarkerColour(0) == view->handleMarkerColour(1));  // both dragged targets
        if (local) saveScreenshot(*window, QStringLiteral("two-handles"));

        stack->undo();
        QVERIFY(sameBits(document->editedPose(), afterFirst));
        QCOMPARE(static_cast<int>(document->handles().size()), 1);
        QVERIFY(document->handles()[0] == firstHandle);
        QVERIFY((posed().row(first.vertex).transpose() - firstHandle.target).norm() / diagonal < (local ? 1e-4 : 1.0));
        if (!local) return;

        // A pin is drawn in its own colour; Edit > Remove All Handles clears both in one step.
        viewImage(*window);
        QPoint stillPixel;
        const int still = vertexAwayFromDrag(*window, DragPlan{first.vertex, -1, view->project(firstHandle.target).toPoint(),
                                                               view->project(firstHandle.target).toPoint()}, &stillPixel);
        QVERIFY(still >= 0);
        QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, stillPixel);
        QCOMPARE(static_cast<int>(document->handles().size()), 2);
        QVERIFY(document->handles()[1].pin);
        QVERIFY(view->handleMarkerColour(1) != view->handleMarkerColour(0));
        saveScreenshot(*window, QStringLiteral("handle-and-pin"));
        window->editActions()->clearHandles()->trigger();
        QVERIFY(document->handles().empty());
        QCOMPARE(view->handleMarkerCount(), 0);
    }

private slots:
    // Auto reach (the default): once the result's DataReach is made on the pool, a drag's local
    // edit has the radius DataReach gives at the pressed vertex, and the status bar says so; an
    // override in the Falloff box is used as it is.
    void autoReachComesFromTheData() {
        auto window = exampleReadyToDrag(4, 5, DragTool::kAutoFalloff);
        QVERIFY(window);
        QVERIFY(window->dragTool()->isAutoFalloff());
        QTRY_VERIFY_WITH_TIMEOUT(window->dragTool()->hasDataReach(), kLong);
        const DragPlan plan = planDrag(*window, 5);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");
        const sdg::DataReach reach(*window->document()->result()->poses);
        const double expected = reach.radius(plan.vertex);
        QVERIFY(std::isfinite(expected) && expected > 0);
        mouseDrag(window->view(), plan.from, plan.to, 8);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->localEdits().size()), 1);
        const double used = window->document()->localEdits().back().radius;
        qInfo("vertex %d: Auto reach %.4f of the diagonal (the default falloff is %.2f); status: %s", plan.vertex, used,
              sdg::kDragFalloff, qPrintable(window->statusBar()->currentMessage()));
        QCOMPARE(used, std::min(expected, DragTool::kMaxFalloff));
        saveScreenshot(*window, QStringLiteral("auto-reach-drag"));
        QVERIFY(window->dragTool()->lastReach().source == DragReach::Source::Data);
        QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("Auto")));
        QVERIFY(window->dragTool()->statistics().presses >= 1);

        window->undoAction()->trigger();
        window->dragFalloffBox()->setValue(0.3);
        viewImage(*window);
        mouseDrag(window->view(), plan.from, plan.to, 8);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->localEdits().size()), 1);
        QCOMPARE(window->document()->localEdits().back().radius, 0.3);
        QVERIFY(window->dragTool()->lastReach().source == DragReach::Source::Override);
    }

    // File > Fit to Markers... with the dialog injected: a handles file made from a frame of the
    // example (12 vertices where that frame's pose has them) is fitted on the pool by mesh IK; the
    // handle vertices land within 1e-4 of the diagonal, the file's handles become handles with
    // their targets, one undo step restores the pose before. A cancelled fit changes nothing; a
    // file with a bad line reports the file and the line and changes nothing; the rigid choice
    // fits the weights alone.
    void fitToMarkersLandsTheHandles() {
        auto window = decomposedExample(6, 3);
        QVERIFY(window);
        Document* document = window->document();
        MarkerFit* markers = window->markerFit();
        QUndoStack* stack = window->history()->stack();
        QVERIFY(markers->action()->isEnabled());
        const ResultBundle& result = *document->result();
        const sdg::Positions frame = result.poses->pose(result.decomposition->solution.weights.row(7).transpose());
        const double diagonal = diagonalOf(result.decomposition->reference);
        const int V = static_cast<int>(frame.rows());
        QTemporaryDir dir;
        const QString good = dir.filePath(QStringLiteral("markers.txt"));
        std::vector<int> vertices;
        {
            QFile file(good);
            QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
            QTextStream out(&file);
            out.setRealNumberPrecision(17);
            out << "# 12 markers of frame 7\n";
            for (int i = 0; i < 12; ++i) {
                const int v = (i * V) / 12 + 3;
                vertices.push_back(v);
                out << v << ' ' << frame(v, 0) << ' ' << frame(v, 1) << ' ' << frame(v, 2) << '\n';
            }
        }
        if (!qEnvironmentVariableIsEmpty("SPARSEDG_SCREENSHOT_DIR")) {  // the real dialog, looked at and cancelled
            QTimer::singleShot(500, [dir = qEnvironmentVariable("SPARSEDG_SCREENSHOT_DIR")]() {
                if (QWidget* dialog = QApplication::activeModalWidget()) {
                    dialog->grab().save(QDir(dir).filePath(QStringLiteral("fit-to-markers-dialog.png")));
                    dialog->close();
                }
            });
            QVERIFY(!MarkerFit::askWithDialog(window.get(), dir.path()));
        }
        MarkerFitChoice choice{good, false};
        markers->setChooser([&choice](QWidget*, const QString&) { return std::optional<MarkerFitChoice>(choice); });
        const sdg::EditedPose before = document->editedPose();
        const int steps = stack->count();

        // Cancelled at once: the pose and the handles stay, no undo step.
        QSignalSpy cancelled(markers->job(), &BackgroundJob::cancelled);
        markers->action()->trigger();
        QVERIFY(markers->job()->isRunning());
        markers->job()->cancel();
        QVERIFY(cancelled.count() == 1 || cancelled.wait(kLong));
        QTRY_VERIFY_WITH_TIMEOUT(BackgroundJob::activeWorkers() == 0, kLong);
        QVERIFY(sameBits(document->editedPose(), before));
        QVERIFY(document->handles().empty());
        QCOMPARE(stack->count(), steps);

        // Mesh IK.
        QSignalSpy fitted(markers, &MarkerFit::fitted);
        markers->action()->trigger();
        QVERIFY(fitted.wait(kLong));
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(static_cast<int>(document->handles().size()), 12);
        const sdg::Positions pose = result.editor->pose(document->editedPose());
        double worst = 0;
        for (int i = 0; i < 12; ++i) {
            QCOMPARE(document->handles()[static_cast<size_t>(i)].vertex, vertices[static_cast<size_t>(i)]);
            QVERIFY((document->handles()[static_cast<size_t>(i)].target - frame.row(vertices[static_cast<size_t>(i)]).transpose()).norm() < 1e-9 * diagonal);
            worst = std::max(worst, (pose.row(vertices[static_cast<size_t>(i)]) - frame.row(vertices[static_cast<size_t>(i)])).norm() / diagonal);
        }
        const double rms = std::sqrt((pose - frame).rowwise().squaredNorm().mean()) / diagonal;
        const double restRms = std::sqrt((result.poses->pose(Eigen::VectorXd::Zero(6)) - frame).rowwise().squaredNorm().mean()) / diagonal;
        qInfo("mesh IK from 12 markers of frame 7: worst handle %.2e of the diagonal, rms to the frame %.4f%% (rest %.4f%%), "
              "edited pose against mesh IK's own %.4f%%; status: %s", worst, 100 * rms, 100 * restRms,
              100 * markers->lastOutcome().carryRms, qPrintable(window->statusBar()->currentMessage()));
        QVERIFY(worst < 1e-4);
        QVERIFY(rms < 0.5 * restRms);
        QCOMPARE(static_cast<int>(document->localEdits().size()), 1);  // the carry
        if (!qEnvironmentVariableIsEmpty("SPARSEDG_SCREENSHOT_DIR")) window->setViewMode(ViewMode::EditedPose);
        saveScreenshot(*window, QStringLiteral("fit-to-markers"));
        const sdg::EditedPose fittedPose = document->editedPose();
        stack->undo();
        QVERIFY(sameBits(document->editedPose(), before));
        QVERIFY(document->handles().empty());
        stack->redo();
        QVERIFY(sameBits(document->editedPose(), fittedPose));

        // A bad line: the file and the line named, nothing changed.
        const QString bad = dir.filePath(QStringLiteral("bad.txt"));
        {
            QFile file(bad);
            QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
            file.write("0 0 0 0\n1 0.1 0.2 0.3\n" + QByteArray::number(V + 5) + " 0 0 0\n");
        }
        choice = MarkerFitChoice{bad, false};
        QSignalSpy errors(markers, &MarkerFit::errorReported);
        markers->action()->trigger();
        QVERIFY(errors.wait(kLong));
        const QString message = errors.at(0).at(1).toString();
        qInfo("bad file: %s", qPrintable(message));
        QVERIFY(message.contains(bad + QStringLiteral(":3")));
        QVERIFY(sameBits(document->editedPose(), fittedPose));
        QCOMPARE(stack->count(), steps + 1);

        // Rigid: the weights alone.
        choice = MarkerFitChoice{good, true};
        markers->action()->trigger();
        QVERIFY(fitted.wait(kLong));
        QCOMPARE(stack->count(), steps + 2);
        QVERIFY(document->localEdits().empty());
        QCOMPARE(static_cast<int>(document->handles().size()), 12);
        QVERIFY(!sameBits(document->weights(), before.weights));
    }

    // A plain click pins a vertex (a pin, drawn as one) and prepares no local drag: only a press
    // that outlasts a click, or moves, builds one (a click's would hold up the next press).
    void clickPinsWithoutPreparingADrag() {
        auto window = exampleReadyToDrag(4, 5, sdg::kDragFalloff);
        QVERIFY(window);
        const DragPlan plan = planDrag(*window, 5);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");
        window->dragTool()->resetStatistics();
        QTest::mouseClick(window->view(), Qt::LeftButton, {}, plan.from);
        QTest::qWait(3 * DragTool::kClickMs);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QVERIFY(window->document()->handles()[0].pin);
        QCOMPARE(window->dragTool()->statistics().presses, 0);
        // A press held still past a click prepares the drag before any move.
        window->undoAction()->trigger();
        QTest::mousePress(window->view(), Qt::LeftButton, {}, plan.from);
        QTRY_VERIFY_WITH_TIMEOUT(window->dragTool()->statistics().presses == 1, kLong);
        QTest::mouseRelease(window->view(), Qt::LeftButton, {}, plan.from);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
    }

    // Shift+click pins a vertex where it is (no drag, no weight change, one undo step); a drag of
    // another vertex then leaves it within a pixel, changes weights, and undo restores the weights
    // bit for bit, then removes the pin. (How many weights change depends on how far the plan's
    // pixels reach in the mesh: with the camera fitted to every frame, 7 or 8 of 8.)
    void shiftClickPinHoldsWhileAnotherIsDragged() {
        const int startFrame = 5;
        auto window = exampleReadyToDrag(8, startFrame);
        QVERIFY(window);
        VtkViewWidget* view = window->view();
        const DragPlan plan = planDrag(*window, startFrame);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");
        viewImage(*window);
        QPoint stillPixel;
        const int still = vertexAwayFromDrag(*window, plan, &stillPixel);
        QVERIFY(still >= 0);
        const Eigen::VectorXd before = window->document()->weights();
        QUndoStack* stack = window->history()->stack();
        const int steps = stack->count();
        QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, stillPixel);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QCOMPARE(window->document()->handles()[0].vertex, still);
        QVERIFY(sameBits(window->document()->weights(), before));
        QCOMPARE(stack->count(), steps + 1);
        const PinnedHandle pinned = window->document()->handles()[0];
        const QPointF pinPixel = view->project(pinned.target);

        mouseDrag(view, plan.from, plan.to, 12);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 2);
        QCOMPARE(stack->count(), steps + 2);
        const Eigen::VectorXd after = window->document()->weights();
        const int changed = static_cast<int>(((after - before).array().abs() > 0.05).count());
        const double stillOff = pixelDistance(shownVertexPixel(*window, still), pinPixel);
        const double draggedOff = pixelDistance(shownVertexPixel(*window, plan.vertex), QPointF(plan.to));
        qInfo("Shift+click pin of vertex %d: %.2f px from its place after the drag; dragged vertex %.2f px from the cursor; "
              "%d of %d weights changed by > 0.05", still, stillOff, draggedOff, changed, static_cast<int>(after.size()));
        QVERIFY(stillOff <= 1.0);
        QVERIFY(draggedOff <= 3.0);
        QVERIFY(changed >= 1);

        stack->undo();
        QVERIFY(sameBits(window->document()->weights(), before));
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        stack->undo();
        QVERIFY(window->document()->handles().empty());
        QVERIFY(sameBits(window->document()->weights(), before));
    }

private:
    // A drag with the default falloff on the example (method `methodIndex`): a Shift+click pin far
    // from it, then a drag. The gesture is one local edit (centres: the handles in order, pin
    // included), appended to the edited pose; the weights stay; vertices the edit's falloff does
    // not reach do not move (within `stillShare` of the diagonal); the dragged vertex reaches its
    // target, the pin stays within a pixel; undo restores the edited pose bit for bit, redo
    // brings the edit back.
    void checkLocalDrag(int methodIndex, double stillShare) {
        const int startFrame = 5;
        auto window = exampleReadyToDrag(4, startFrame, sdg::kDragFalloff, methodIndex);
        QVERIFY(window);
        QCOMPARE(window->dragTool()->falloff(), sdg::kDragFalloff);
        VtkViewWidget* view = window->view();
        const DragPlan plan = planDrag(*window, startFrame);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");
        QPoint stillPixel;
        const int still = vertexAwayFromDrag(*window, plan, &stillPixel);
        QVERIFY(still >= 0);
        QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, stillPixel);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        const QPointF pinPixel = view->project(window->document()->handles()[0].target);
        const sdg::EditedPose before = window->document()->editedPose();
        QVERIFY(before.edits.empty());
        const sdg::Positions shownBefore = window->scene()->shownPositions();
        QUndoStack* stack = window->history()->stack();
        const int steps = stack->count();

        mouseDrag(view, plan.from, plan.to, 12);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QVERIFY(!window->scene()->interacting());
        const std::vector<PinnedHandle> handles = window->document()->handles();
        QCOMPARE(static_cast<int>(handles.size()), 2);
        const sdg::EditedPose after = window->document()->editedPose();
        QCOMPARE(static_cast<int>(after.edits.size()), 1);
        QVERIFY(sameBits(after.weights, before.weights));  // the edit is on top of the weights
        const sdg::LocalEdit& edit = after.edits[0];
        QCOMPARE(edit.centres, (std::vector<int>{handles[1].vertex}));  // the dragged handle
        QCOMPARE(edit.holds, (std::vector<int>{handles[0].vertex}));    // the pin holds
        QCOMPARE(edit.radius, sdg::kDragFalloff);
        QCOMPARE(stack->count(), steps + 1);

        // What the view shows is the settled edited pose.
        const ResultBundle& result = *window->document()->result();
        const sdg::Positions shown = window->scene()->shownPositions();
        QVERIFY((shown - result.editor->pose(after)).cwiseAbs().maxCoeff() < 1e-12);
        const double diagonal = diagonalOf(shownBefore);
        const Eigen::MatrixXd falloffs = result.editor->vertexFalloffs(edit.centres, edit.radius);
        double stillMoved = 0;
        int outside = 0;
        for (Eigen::Index v = 0; v < shown.rows(); ++v) {
            if (falloffs.row(v).maxCoeff() > 0) continue;
            ++outside;
            stillMoved = std::max(stillMoved, (shown.row(v) - shownBefore.row(v)).norm() / diagonal);
        }
        const double reached = (shown.row(plan.vertex) - handles[1].target.transpose()).norm() / diagonal;
        const double pinOff = pixelDistance(shownVertexPixel(*window, still), pinPixel);
        const double draggedOff = pixelDistance(shownVertexPixel(*window, plan.vertex), QPointF(plan.to));
        qInfo("local drag (%s): %d of %d vertices beyond the falloff, moved at most %.2e of the diagonal; dragged vertex "
              "%.2e of the diagonal from its target (%.2f px from the cursor), pin %.2f px from its place",
              methodIndex == 1 ? "vertex SPLOCS" : "deformation gradients", outside, static_cast<int>(shown.rows()), stillMoved,
              reached, draggedOff, pinOff);
        QVERIFY(outside > shown.rows() / 4);  // the falloff leaves much of the mesh alone
        QVERIFY(stillMoved <= stillShare);
        QVERIFY(reached <= 0.005);
        QVERIFY(pinOff <= 1.0);
        QVERIFY((shown - shownBefore).rowwise().norm().maxCoeff() > 0.01 * diagonal);  // it did move something

        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), before));
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QVERIFY((window->scene()->shownPositions() - shownBefore).cwiseAbs().maxCoeff() < 1e-12);
        window->redoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), after));
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 2);
        QVERIFY((window->scene()->shownPositions() - shown).cwiseAbs().maxCoeff() < 1e-12);
    }

private slots:
    void localDragStaysWithinFalloffVertex() { checkLocalDrag(1, 1e-9); }

    void localDragStaysWithinFalloffDeformationGradient() { checkLocalDrag(0, 1e-9); }

    // Ctrl+1..4 keep the tool the user chose: with the Drag tool on, Ctrl+1 (Original) leaves it
    // on but idle (a press moves the camera, pins nothing), Ctrl+4 (Edited pose) finds it acting.
    void viewShortcutsKeepTheDragTool() {
        auto window = exampleReadyToDrag(3, 5);
        QVERIFY(window);
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
        QVERIFY(window->dragToolAction()->isChecked());
        QCOMPARE(window->scene()->mode(), ViewMode::EditedPose);
        QTest::keyClick(window->view(), Qt::Key_1, Qt::ControlModifier);
        QCOMPARE(window->scene()->mode(), ViewMode::Original);
        QVERIFY(window->dragTool()->isActive());
        QVERIFY(window->dragToolAction()->isChecked());
        QCOMPARE(window->view()->cursor().shape(), Qt::ArrowCursor);
        const QPoint centre = window->view()->rect().center();
        QTest::mouseClick(window->view(), Qt::LeftButton, Qt::ShiftModifier, centre);
        QTest::qWait(100);
        QVERIFY(window->document()->handles().empty());
        QTest::keyClick(window->view(), Qt::Key_4, Qt::ControlModifier);
        QCOMPARE(window->scene()->mode(), ViewMode::EditedPose);
        QVERIFY(window->dragTool()->isActive());
        QVERIFY(window->dragToolAction()->isChecked());
        QCOMPARE(window->view()->cursor().shape(), Qt::CrossCursor);
        // Off is off in every view.
        window->dragToolAction()->trigger();
        QVERIFY(!window->dragTool()->isActive());
        QTest::keyClick(window->view(), Qt::Key_3, Qt::ControlModifier);
        QTest::keyClick(window->view(), Qt::Key_4, Qt::ControlModifier);
        QVERIFY(!window->dragTool()->isActive());
    }

    // The falloff control: 0 shows "weights only" and the drag changes the weights alone; the
    // value persists in the settings.
    void dragFalloffPersistsAndZeroIsWeightsOnly() {
        {
            auto window = newWindow();
            // The default: the fixed radius the CLI's drags use; Auto is the box's minimum.
            QCOMPARE(window->dragTool()->falloff(), sdg::kDragFalloff);
            QVERIFY(!window->dragTool()->isAutoFalloff());
            window->dragFalloffBox()->setValue(window->dragFalloffBox()->minimum());
            QCOMPARE(window->dragFalloffBox()->text(), QStringLiteral("Auto"));
            QVERIFY(window->dragTool()->isAutoFalloff());
            window->dragFalloffBox()->stepUp();  // one step up from Auto: weights only
            QCOMPARE(window->dragTool()->falloff(), 0.0);
            window->dragFalloffBox()->setValue(0.35);
            QCOMPARE(window->dragTool()->falloff(), 0.35);
        }
        {
            auto window = newWindow();
            QCOMPARE(window->dragTool()->falloff(), 0.35);
            window->dragFalloffBox()->setValue(0.0);
            QCOMPARE(window->dragFalloffBox()->text(), QStringLiteral("weights only"));
        }
        auto window = exampleReadyToDrag(4, 5, 0.0);
        QVERIFY(window);
        QCOMPARE(window->dragTool()->falloff(), 0.0);
        const DragPlan plan = planDrag(*window, 5);
        QVERIFY2(plan.vertex >= 0, "no vertex to drag");
        const Eigen::VectorXd before = window->document()->weights();
        mouseDrag(window->view(), plan.from, plan.to, 8);
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
        QVERIFY(window->document()->localEdits().empty());
        QVERIFY(!sameBits(window->document()->weights(), before));
    }

    // Edit > Clear Local Edits (and the component dock's button) removes the edits and keeps the
    // weights, as one undo step; Reset Pose goes to the rest pose, edits cleared too; undo
    // restores the edits bit for bit.
    void clearLocalEditsIsUndoable() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        window->setViewMode(ViewMode::EditedPose);
        window->setFrame(5);
        window->weightsFromFrameAction()->trigger();
        QVERIFY(!window->clearLocalEditsAction()->isEnabled());
        QVERIFY(!window->componentDock()->clearLocalEditsButton()->isEnabled());
        const sdg::EditedPose edited = withLocalEdit(*window, 100, 0.05);
        QUndoStack* stack = window->history()->stack();
        const int steps = stack->count();
        window->history()->perform(QStringLiteral("edit"), [&]() { QVERIFY(window->document()->setEditedPose(edited)); });
        QCOMPARE(stack->count(), steps + 1);
        QVERIFY(window->clearLocalEditsAction()->isEnabled());
        QVERIFY(window->componentDock()->clearLocalEditsButton()->isEnabled());
        const ResultBundle& result = *window->document()->result();
        QVERIFY((window->scene()->shownPositions() - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-12);

        window->clearLocalEditsAction()->trigger();
        QVERIFY(window->document()->localEdits().empty());
        QVERIFY(sameBits(window->document()->weights(), edited.weights));
        QCOMPARE(stack->count(), steps + 2);
        QVERIFY(!window->clearLocalEditsAction()->isEnabled());
        QVERIFY((window->scene()->shownPositions() - result.poses->pose(edited.weights)).cwiseAbs().maxCoeff() < 1e-12);
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));
        QVERIFY((window->scene()->shownPositions() - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-12);

        QTest::mouseClick(window->componentDock()->clearLocalEditsButton(), Qt::LeftButton);
        QVERIFY(window->document()->localEdits().empty());
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));

        window->resetPoseAction()->trigger();  // the rest pose: no weights, no edits
        QVERIFY(window->document()->weights().isZero(0.0));
        QVERIFY(window->document()->localEdits().empty());
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));
        // Sliders change the weights under the edits.
        window->document()->setWeight(0, 0.5);
        QCOMPARE(static_cast<int>(window->document()->localEdits().size()), 1);
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));
    }

    // A whole slider drag is one undo step, and so are a typed value, Reset weights and Weights
    // from frame; undoing them in turn restores each previous state bit for bit.
    void sliderDragIsOneUndoStep() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        ComponentDock* dock = window->componentDock();
        QUndoStack* stack = window->history()->stack();
        window->setViewMode(ViewMode::EditedPose);
        dock->selectComponent(1);
        QSlider* slider = dock->weightSlider();
        QCOMPARE(slider->value(), 0);
        const Eigen::VectorXd rest = window->document()->weights();
        QSignalSpy ticks(slider, &QSlider::valueChanged);
        const QPoint grab = sliderHandleRect(slider).center();
        QTest::mousePress(slider, Qt::LeftButton, {}, grab);
        QVERIFY(slider->isSliderDown());
        for (int i = 1; i <= 8; ++i) {
            QTest::mouseMove(slider, grab + QPoint(6 * i, 0));
            QTest::qWait(10);
        }
        // While the slider is held the view follows with the plain solve (PoseModel::previewPose);
        // on release it shows the settled pose (PoseModel::pose), and the two differ.
        const sdg::PoseModel& poses = *window->document()->result()->poses;
        const Eigen::VectorXd held = window->document()->weights();
        const double previewGap = (window->scene()->shownPositions() - poses.previewPose(held)).cwiseAbs().maxCoeff();
        const double settledGap = (poses.pose(held) - poses.previewPose(held)).cwiseAbs().maxCoeff();
        QTest::mouseRelease(slider, Qt::LeftButton, {}, grab + QPoint(48, 0));
        qInfo("slider drag: %d value changes, weight 1 = %.2f; shown - preview while held %g, settled - preview %g",
              static_cast<int>(ticks.count()), window->document()->weights()[1], previewGap, settledGap);
        QVERIFY(previewGap < 1e-12);
        QVERIFY(settledGap > 1e-9);
        QVERIFY(sameBits(window->document()->weights(), held));
        QVERIFY((window->scene()->shownPositions() - poses.pose(held)).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY(ticks.count() >= 3);  // several ticks ...
        QVERIFY(window->document()->weights()[1] > 0);
        QCOMPARE(stack->count(), 1);  // ... one step
        const Eigen::VectorXd dragged = window->document()->weights();

        // A typed value: one step (not one per key).
        QDoubleSpinBox* spin = dock->weightSpin();
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, QStringLiteral("1.25"));
        QTest::keyClick(spin, Qt::Key_Return);
        QCOMPARE(window->document()->weights()[1], 1.25);
        QCOMPARE(stack->count(), 2);
        const Eigen::VectorXd typed = window->document()->weights();

        window->setFrame(9);
        QTest::mouseClick(dock->fromFrameButton(), Qt::LeftButton);
        QCOMPARE(stack->count(), 3);
        const Eigen::VectorXd fromFrame = window->document()->weights();
        QTest::mouseClick(dock->resetButton(), Qt::LeftButton);
        QCOMPARE(stack->count(), 4);
        QVERIFY(window->document()->weights().isZero(0.0));

        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), fromFrame));
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), typed));
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), dragged));
        QCOMPARE(slider->value(), static_cast<int>(std::lround(dragged[1] * ComponentDock::kSliderScale)));
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), rest));
        QVERIFY(!window->undoAction()->isEnabled());
        // Redo all the way: the reset's zeros again.
        for (int i = 0; i < 4; ++i) window->redoAction()->trigger();
        QVERIFY(window->document()->weights().isZero(0.0));
        window->undoAction()->trigger();
        QVERIFY(sameBits(window->document()->weights(), fromFrame));
    }

    // Not a CTest test (it needs a result file): the drag update times on a real-size result,
    // SPARSEDG_DRAG_RESULT=RESULT.h5 [SPARSEDG_DRAG_FALLOFF=R] test_editing dragUpdateTimeOnResult. Drags the vertex
    // that the middle frame's pose moves most half way there with 1, then 3, then up to 10
    // handles (the others pinned by clicks), 30 mouse moves each, undoing each drag.
    void dragUpdateTimeOnResult() {
        const QString path = qEnvironmentVariable("SPARSEDG_DRAG_RESULT");
        if (path.isEmpty()) QSKIP("set SPARSEDG_DRAG_RESULT to a result file");
        auto window = newWindow();
        QSignalSpy opened(window.get(), &MainWindow::resultOpened);
        window->openResultFile(path);
        QVERIFY(opened.wait(kLong));
        QTRY_VERIFY_WITH_TIMEOUT(window->document()->hasResult(), kLong);
        // SPARSEDG_DRAG_FALLOFF=R: the falloff (-1: Auto; else the default, sdg::kDragFalloff).
        if (qEnvironmentVariableIsSet("SPARSEDG_DRAG_FALLOFF"))
            window->dragFalloffBox()->setValue(qEnvironmentVariable("SPARSEDG_DRAG_FALLOFF").toDouble());
        window->dragToolAction()->trigger();
        QVERIFY(window->dragTool()->isActive());
        // With Auto: the result's data reach first, so that it does not share the
        // cores with the presses measured.
        QElapsedTimer reachClock;
        reachClock.start();
        QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isAutoFalloff() || window->dragTool()->hasDataReach(), kLong);
        qInfo("data reach ready after %lld ms", static_cast<long long>(reachClock.elapsed()));
        VtkViewWidget* view = window->view();
        viewImage(*window);
        const ResultBundle& result = *window->document()->result();
        qInfo("%s: %d vertices, K = %d", qPrintable(path), static_cast<int>(result.decomposition->reference.rows()), result.componentCount());
        const Eigen::MatrixXd& W = result.decomposition->solution.weights;
        const int f = static_cast<int>(W.rows()) / 2;
        const sdg::Positions shown = window->scene()->shownPositions();
        const sdg::Positions goal = result.poses->pose(W.row(f).transpose());
        int best = -1; double most = 0; QPointF from, to;
        const QRectF inside = QRectF(view->rect()).adjusted(30, 30, -30, -30);
        for (int v = 0; v < shown.rows(); v += 3) {
            const QPointF a = view->project(shown.row(v).transpose()), b = view->project(goal.row(v).transpose());
            if (!inside.contains(a) || !inside.contains(b)) continue;
            const double d = pixelDistance(a, b);
            if (d > most && view->pickVertex(QPointF(a.toPoint())) == v) best = v, most = d, from = a, to = b;
        }
        QVERIFY(best >= 0);
        qInfo("vertex %d moves %.1f px", best, most);
        std::vector<QPoint> pins;
        for (int v = 1; v < shown.rows() && pins.size() < 9; v += 997) {
            const QPointF a = view->project(shown.row(v).transpose());
            if (inside.contains(a) && pixelDistance(a, from) > 40 && view->pickVertex(QPointF(a.toPoint())) == v) pins.push_back(a.toPoint());
        }
        for (int handles : {1, 3, 10}) {
            while (static_cast<int>(window->document()->handles().size()) < handles - 1 && !pins.empty()) {
                QTest::mouseClick(view, Qt::LeftButton, {}, pins.back());
                pins.pop_back();
            }
            window->dragTool()->resetStatistics();
            const QPoint a = from.toPoint(), b = (from + 0.5 * (to - from)).toPoint();
            mouseDrag(view, a, b, 30);
            QTRY_VERIFY_WITH_TIMEOUT(!window->dragTool()->isBusy(), kLong);
            const DragStatistics& s = window->dragTool()->statistics();
            qInfo("%d handles: %d updates, %d positions dropped, update solve mean %.2f ms (max %.2f), move to weights mean %.2f ms "
                  "(max %.2f); release solve %.2f ms; vertex %.2f px from the cursor",
                  static_cast<int>(window->document()->handles().size()), s.solves, s.dropped, s.solveMeanMs, s.solveMaxMs,
                  s.latencyMeanMs, s.latencyMaxMs, s.finalMeanMs, pixelDistance(shownVertexPixel(*window, best), QPointF(b)));
            qInfo("  press (%d): GUI handler mean %.2f ms (max %.2f), worker preparation %.2f ms (max %.2f; of which the "
                  "reach %.2f), press to prepared %.2f ms (max %.2f), %d stale preparations left; reach: %s",
                  s.presses, s.pressGuiMeanMs, s.pressGuiMaxMs, s.pressPrepareMeanMs, s.pressPrepareMaxMs, s.pressReachMeanMs,
                  s.pressLatencyMeanMs, s.pressLatencyMaxMs, s.stalePreparations, qPrintable(window->statusBar()->currentMessage()));
            if (handles == 1) QVERIFY(pixelDistance(shownVertexPixel(*window, best), QPointF(b)) <= 3.0);
            window->undoAction()->trigger();  // the drag (the pins stay)
            from = shownVertexPixel(*window, best);
        }
    }
};

STUDIO_GUI_TEST_MAIN(TestEditing)

#include "test_editing.moc"
