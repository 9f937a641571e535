// GUI tests of SparseDG Studio: Editing: the Drag tool, local edits, undo and redo (app/studio/editing;
// handles and fits are in test_handles). They drive the real main window on an X display; run one with `test_editing <function>`.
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

#include "drag_test_support.h"
#include "gui_test_support.h"

using namespace studio;
using namespace guitest;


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
