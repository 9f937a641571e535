// GUI tests of SparseDG Studio: handles (pins, several handles at once, the Auto reach) and File >
// Fit to Markers... (app/studio/editing). They drive the real main window on an X display; run one
// with `test_handles <function>`.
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
#include "sparsedg/fit/handle_plate.h"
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

class TestHandles : public StudioGuiTest {
    Q_OBJECT
private slots:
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
    // example (12 vertices where that frame's pose has them) is fitted on the pool by mesh IK and a
    // thin plate (the default of sparsedg fit --handles); the handle vertices land within 1e-4 of
    // the diagonal, the file's handles become handles with their targets, one undo step restores
    // the pose before. A cancelled fit changes nothing; a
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
        // The pose `sparsedg fit --handles` gives for the same file.
        sdg::VertexTargets targets;
        targets.vertices = vertices;
        targets.positions.resize(12, 3);
        for (int i = 0; i < 12; ++i) targets.positions.row(i) = frame.row(vertices[static_cast<size_t>(i)]);
        const sdg::Positions cliPose = sdg::fitHandlesThinPlate(*result.poses, targets).pose;
        // Over the rest pose's diagonal in input units, as the status line's shares (the
        // `diagonal` above is the normalised reference's).
        const double inputDiagonal = diagonalOf(result.poses->pose(Eigen::VectorXd::Zero(6)));
        const double fromCli = std::sqrt((pose - cliPose).rowwise().squaredNorm().mean()) / inputDiagonal;
        qInfo("mesh IK and a thin plate from 12 markers of frame 7: worst handle %.2e of the diagonal, rms to the frame %.4f%% "
              "(rest %.4f%%), edited pose against the default fit's own %.4f%%; status: %s", worst, 100 * rms, 100 * restRms,
              100 * fromCli, qPrintable(window->statusBar()->currentMessage()));
        QVERIFY(worst < 1e-4);
        QVERIFY(rms < 0.5 * restRms);
        // The edited pose stands for `sparsedg fit --handles`' pose: 0.061% of the diagonal from it
        // here (its rigid lay of the blend and its turned one-rings are what an edited pose cannot
        // hold: 0.031% before the turns; with the local edit of radius 0.2 it stood for before,
        // 0.10% from mesh IK's own pose).
        QVERIFY(fromCli < 1e-3);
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

};

STUDIO_GUI_TEST_MAIN(TestHandles)

#include "test_handles.moc"
