// GUI tests of SparseDG Studio: they drive the real main window (menus' slots, docks' widgets,
// the VTK view) on an X display. Run one with `test_studio_gui <function>`.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFileSystemModel>
#include <QInputDialog>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLineSeries>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QWheelEvent>
#include <QToolBar>
#include <QTimer>
#include <QScrollBar>
#include <QScrollArea>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QChart>
#include <QChartView>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vtkRenderer.h>
#include <vtkCamera.h>

#include "jobs/background_job.h"
#include "window/compare_window.h"
#include "window/file_actions.h"
#include "docks/component_dock.h"
#include "docks/component_model.h"
#include "jobs/decomposition_job.h"
#include "document/document.h"
#include "editing/drag_tool.h"
#include "editing/edit_history.h"
#include "window/evaluation_window.h"
#include "document/file_controller.h"
#include "jobs/job_progress_widget.h"
#include "window/main_window.h"
#include "docks/pose_library_dock.h"
#include "session/session_file.h"
#include "session/session_keeper.h"
#include "startup/gui_thread_setup.h"
#include "startup/opengl_setup.h"
#include "window/sequence_folder_dialog.h"
#include "docks/settings_dock.h"
#include "scripted/slider_benchmark.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/pose_library_export.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/fit/local_drag.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/pipeline/decompose.h"
#include "startup/startup_options.h"
#include "docks/timeline_dock.h"
#include "view/vtk_view_widget.h"

using namespace studio;

namespace {

const QString kExample = QStringLiteral(SPARSEDG_EXAMPLE_DIR);
constexpr int kLong = 300000;  // ms: generous limits for a shared, loaded machine

// Pixels that differ from the view's background colour.
int meshPixels(const QImage& image, const QColor& background) {
    const QRgb bg = background.rgb() & 0xffffff;
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if ((image.pixel(x, y) & 0xffffff) != bg) ++count;
    return count;
}

int differingPixels(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return a.width() * a.height();
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if ((a.pixel(x, y) & 0xffffff) != (b.pixel(x, y) & 0xffffff)) ++count;
    return count;
}

std::unique_ptr<MainWindow> newWindow() {
    auto window = std::make_unique<MainWindow>();
    window->setErrorDialogsEnabled(false);
    window->resize(1200, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) qWarning("window not exposed");
    return window;
}

bool openFolder(MainWindow& window, const QString& folder) {
    QSignalSpy opened(&window, &MainWindow::sequenceOpened);
    window.openSequenceFolder(folder);
    return opened.wait(kLong);
}

// Drags `path` onto the window and drops it, as a file manager does; false if the drag is refused.
bool dropOnWindow(MainWindow& window, const QString& path) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    if (!enter.isAccepted()) return false;
    QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    return true;
}

// Decomposes the open sequence through the settings dock and its Decompose button.
bool decompose(MainWindow& window, int components, int iterations, int methodIndex = 0) {
    SettingsDock* settings = window.settingsDock();
    settings->methodBox()->setCurrentIndex(methodIndex);
    settings->componentsBox()->setValue(components);
    settings->iterationsBox()->setValue(iterations);
    QSignalSpy done(window.decompositionJob(), &BackgroundJob::succeeded);
    QTest::mouseClick(settings->decomposeButton(), Qt::LeftButton);
    return done.wait(kLong);
}

// Runs the held-out evaluation of the open sequence for the K list `ks` in the evaluation window;
// the window when it succeeded, null otherwise.
EvaluationWindow* evaluate(MainWindow& window, const QString& ks) {
    window.showEvaluationWindow();
    EvaluationWindow* evaluation = window.evaluationWindow();
    if (!evaluation) return nullptr;
    evaluation->componentList()->setText(ks);
    QSignalSpy done(evaluation->job(), &BackgroundJob::succeeded);
    evaluation->run();
    return done.wait(kLong) ? evaluation : nullptr;
}

std::unique_ptr<MainWindow> decomposedExample(int components = 4, int iterations = 3) {
    auto window = newWindow();
    if (!openFolder(*window, kExample)) return nullptr;
    if (!decompose(*window, components, iterations)) return nullptr;
    return window;
}

// Renders the view now and returns its image.
QImage viewImage(MainWindow& window) {
    QCoreApplication::processEvents();
    return window.view()->grabFramebuffer();
}

// Pixels clearly warm (red well above blue): the log scale's yellow-to-red end; the linear
// grey-to-blue scale and the grey mesh have none.
int warmPixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > c.blue() + 60) ++count;
        }
    return count;
}

// Bit-for-bit equality (undo must restore exactly what was there, -0.0 included).
bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

// Bit-for-bit equality of edited poses (weights, and every edit's numbers).
bool sameBits(const sdg::EditedPose& a, const sdg::EditedPose& b) {
    if (!sameBits(a.weights, b.weights) || a.edits.size() != b.edits.size()) return false;
    for (size_t i = 0; i < a.edits.size(); ++i) {
        const sdg::LocalEdit& x = a.edits[i];
        const sdg::LocalEdit& y = b.edits[i];
        if (x.centres != y.centres || std::memcmp(&x.radius, &y.radius, sizeof(double)) != 0 || !sameBits(x.change, y.change) ||
            x.offsets.rows() != y.offsets.rows() ||
            std::memcmp(x.offsets.data(), y.offsets.data(), sizeof(double) * static_cast<size_t>(x.offsets.size())) != 0)
            return false;
    }
    return true;
}

double diagonalOf(const sdg::Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// The edited pose of `window` with one local edit more: vertex `vertex` moved by `share` of the
// diagonal along x, fitted by the result's LocalEditor as a drag would (falloff `radius`).
sdg::EditedPose withLocalEdit(MainWindow& window, int vertex, double share, double radius = sdg::kDragFalloff) {
    const ResultBundle& result = *window.document()->result();
    const sdg::EditedPose before = window.document()->editedPose();
    const sdg::Positions x = result.editor->pose(before);
    sdg::VertexTargets targets;
    targets.vertices = {vertex};
    targets.positions = x.row(vertex) + Eigen::RowVector3d(share * diagonalOf(x), 0, 0);
    sdg::EditedPose after = before;
    after.edits.push_back(result.editor->fit(targets, before, radius, sdg::handleFitOptions()).edit);
    return after;
}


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

DragPlan planDrag(MainWindow& window, int excludedFrame, int onlyFrame = -1, double minimumPixels = 40) {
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
        if (f == excludedFrame || (onlyFrame >= 0 && f != onlyFrame) || W.row(f).minCoeff() < ComponentModel::kMinWeight || W.row(f).maxCoeff() > ComponentModel::kMaxWeight)
            continue;
        const sdg::Positions goal = result.poses->pose(W.row(f).transpose());
        for (int v = 0; v < shown.rows(); ++v) {
            const Eigen::Vector3d a = shown.row(v).transpose(), b = goal.row(v).transpose();
            const QPointF from = view->project(a), to = view->project(b);
            if (pixelDistance(from, to) < minimumPixels || !inside.contains(from) || !inside.contains(to)) continue;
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
// Opens a result file in `window` and waits until it is open.
bool openResult(MainWindow& window, const QString& path) {
    QSignalSpy opened(&window, &MainWindow::resultOpened);
    window.openResultFile(path);
    return opened.wait(kLong);
}

// Decomposes the example (K components) in a window of its own and saves it to `path`.
bool saveExampleResult(const QString& path, int components) {
    auto window = decomposedExample(components, 2);
    if (!window) return false;
    QSignalSpy saved(window.get(), &MainWindow::resultSaved);
    window->saveResultFile(path);
    return saved.wait(kLong);
}

// The session kept for `resultPath` (null while there is none).
std::shared_ptr<const SessionState> keptSession(const QString& resultPath) { return readSessionFile(resultPath); }

int largestSupport(const ResultBundle& result) {
    return static_cast<int>(std::max_element(result.supportShare.begin(), result.supportShare.end()) - result.supportShare.begin());
}

// After SliderBenchmark::drag: every step was taken, the dragged component (the largest support)
// carries the slider's last weight, each step computed a pose and the view was repainted.
void sliderDragReachedDocument(MainWindow& window, const SliderBenchmarkResult& r, int steps, int paintsBefore) {
    QCOMPARE(r.updates, steps);
    const int k = largestSupport(*window.document()->result());
    QCOMPARE(window.componentDock()->currentComponent(), k);
    const int slider = window.componentDock()->weightSlider()->value();
    QVERIFY(slider != 0);
    QCOMPARE(window.document()->weights()[static_cast<size_t>(k)], static_cast<double>(slider) / ComponentDock::kSliderScale);
    QVERIFY(r.poseMeanMs > 0);
    QVERIFY(window.view()->paintCount() > paintsBefore);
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

// What the first file dialog that `open` shows starts with; the dialog is cancelled.
struct FileDialogSeen {
    bool shown = false;
    QString directory, selected;
};

FileDialogSeen whileFileDialogOpens(const std::function<void()>& open) {
    FileDialogSeen seen;
    QTimer poll;
    poll.setInterval(50);
    QElapsedTimer waited;
    waited.start();
    QObject::connect(&poll, &QTimer::timeout, [&]() {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (dialog && dialog->isVisible()) {
            seen.shown = true;
            seen.directory = dialog->directory().absolutePath();
            seen.selected = dialog->selectedFiles().value(0);
            dialog->reject();
        } else if (waited.elapsed() > 20000 && QApplication::activeModalWidget()) {
            QApplication::activeModalWidget()->close();  // not a Qt file dialog: do not hang
        }
    });
    poll.start();
    open();
    return seen;
}

}  // namespace

class StudioGuiTest : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<QTemporaryDir> sessions_;  // this test's session folder (tests run in parallel)

private slots:
    void init() {
        QSettings().clear();
        sessions_ = std::make_unique<QTemporaryDir>();
        qputenv("SPARSEDG_STUDIO_SESSION_DIR", sessions_->path().toUtf8());
    }

    void openSequenceAndDecompose() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        QVERIFY(window->document()->hasSequence());
        QCOMPARE(window->document()->sequence()->frameCount(), 40);
        QCOMPARE(window->document()->sequence()->vertexCount(), 754);
        QCOMPARE(window->scene()->mode(), ViewMode::Original);
        QVERIFY(window->settingsDock()->decomposeButton()->isEnabled());

        QVERIFY(decompose(*window, 5, 3));
        QCOMPARE(window->componentModel()->rowCount(), 5);
        QCOMPARE(window->document()->result()->componentCount(), 5);
        QCOMPARE(window->document()->result()->decomposition->solution.iterationsRun, 3);
        QVERIFY(!window->document()->isOutOfDate());
        QVERIFY(window->settingsDock()->status().contains(QStringLiteral("up to date")));
        QCOMPARE(window->scene()->mode(), ViewMode::Reconstruction);
        // Per-frame errors exist and the reconstruction of frame 0 is (nearly) exact.
        QCOMPARE(static_cast<int>(window->document()->result()->ermsPerFrame.size()), 40);
        QVERIFY(window->document()->result()->ermsPerFrame[0] < 1e-3);
        // Model contents: support shares in (0, 1], positive peaks, weights 0.
        for (int k = 0; k < 5; ++k) {
            const double support = window->componentModel()->index(k, ComponentModel::SupportColumn).data(Qt::UserRole).toDouble();
            QVERIFY(support > 0.0 && support <= 1.0);
            QVERIFY(window->componentModel()->index(k, ComponentModel::PeakColumn).data(Qt::UserRole).toDouble() > 0.0);
            QCOMPARE(window->componentModel()->index(k, ComponentModel::WeightColumn).data(Qt::EditRole).toDouble(), 0.0);
        }
    }

    void selectComponentSetWeightsExportPose() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        ComponentDock* dock = window->componentDock();
        QTableView* table = dock->table();
        // Click the row of component 2 in the list.
        const QRect cell = table->visualRect(window->componentModel()->index(2, ComponentModel::IndexColumn));
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
        QCOMPARE(dock->currentComponent(), 2);
        QCOMPARE(window->scene()->selectedComponent(), 2);
        QCOMPARE(window->scene()->mode(), ViewMode::Component);

        // Drag its slider, then set two more weights through the spin box and the model.
        dock->weightSlider()->setValue(75);
        QCOMPARE(window->document()->weights()[2], 0.75);
        dock->selectComponent(0);
        dock->weightSpin()->setValue(-0.4);
        QCOMPARE(window->document()->weights()[0], -0.4);
        QVERIFY(window->componentModel()->setData(window->componentModel()->index(3, ComponentModel::WeightColumn), 1.3));
        QCOMPARE(window->document()->weights()[3], 1.3);
        QCOMPARE(window->componentModel()->index(3, ComponentModel::WeightColumn).data(Qt::EditRole).toDouble(), 1.3);

        window->setViewMode(ViewMode::EditedPose);
        QCOMPARE(window->scene()->mode(), ViewMode::EditedPose);

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("pose.obj"));
        QVERIFY(window->exportPoseObj(path));
        const sdg::PolygonMesh written = sdg::readMeshFile(path.toStdString());

        // The core library's reconstruction of the same weights, from a PoseModel of our own.
        const sdg::Decomposition& decomposition = *window->document()->result()->decomposition;
        const sdg::PoseModel poses(decomposition);
        Eigen::VectorXd weights = Eigen::VectorXd::Zero(4);
        weights << -0.4, 0.0, 0.75, 1.3;
        const sdg::Positions expected = poses.pose(weights);
        QCOMPARE(written.vertices.rows(), expected.rows());
        QCOMPARE(static_cast<Eigen::Index>(written.polygons.size()), decomposition.faces.rows());
        const double difference = (written.vertices - expected).cwiseAbs().maxCoeff();
        qInfo("max |exported - PoseModel::pose| = %g (input units)", difference);
        QVERIFY(difference < 1e-9);
        // What the view shows is that pose too.
        QVERIFY((window->scene()->shownPositions() - expected).cwiseAbs().maxCoeff() < 1e-12);
        // And it is not the rest pose: the weights did something.
        QVERIFY((expected - poses.pose(Eigen::VectorXd::Zero(4))).cwiseAbs().maxCoeff() > 1e-3);

        // Reset weights, and weights from a frame.
        QTest::mouseClick(dock->resetButton(), Qt::LeftButton);
        QVERIFY(window->document()->weights().isZero());
        window->setFrame(17);
        QTest::mouseClick(dock->fromFrameButton(), Qt::LeftButton);
        QVERIFY(window->document()->weights().isApprox(decomposition.solution.weights.row(17).transpose()));
    }

    void viewShowsMeshAndChangesWithWeight() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        window->setViewMode(ViewMode::EditedPose);
        const QImage before = viewImage(*window);
        const int pixels = before.width() * before.height();
        const int mesh = meshPixels(before, window->view()->backgroundColor());
        qInfo("view %dx%d: %d pixels differ from the background", before.width(), before.height(), mesh);
        QVERIFY(mesh > pixels / 50);   // the mesh covers a visible part of the view
        QVERIFY(mesh < pixels * 9 / 10);

        const int k = largestSupport(*window->document()->result());
        window->componentDock()->selectComponent(k);
        window->setViewMode(ViewMode::EditedPose);
        const int paints = window->view()->paintCount();
        window->componentDock()->weightSlider()->setValue(100);
        QTRY_VERIFY(window->view()->paintCount() > paints);  // an update was scheduled and painted
        const QImage after = viewImage(*window);
        const int changed = differingPixels(before, after);
        qInfo("weight %d: 0 -> 1 changed %d pixels", k, changed);
        QVERIFY(changed > pixels / 200);

        // The component view is coloured: blue-ish pixels (blue clearly above red) exist.
        window->setViewMode(ViewMode::Component);
        const QImage coloured = viewImage(*window);
        int blue = 0;
        for (int y = 0; y < coloured.height(); ++y)
            for (int x = 0; x < coloured.width(); ++x) {
                const QColor c = coloured.pixelColor(x, y);
                if (c.blue() > c.red() + 60) ++blue;
            }
        QVERIFY(blue > pixels / 200);
    }

    void componentListShowsLocality() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        const ResultBundle& result = *window->document()->result();
        const sdg::LocalityMeasures expected = sdg::measureLocality(sdg::PoseModel(*result.decomposition));
        ComponentModel* model = window->componentModel();
        QCOMPARE(model->headerData(ComponentModel::Support1pctColumn, Qt::Horizontal).toString(), QStringLiteral("Support 1%"));
        QCOMPARE(model->headerData(ComponentModel::MovingShareColumn, Qt::Horizontal).toString(), QStringLiteral("Moving"));
        for (int k = 0; k < result.componentCount(); ++k) {
            const size_t i = static_cast<size_t>(k);
            const double support = model->index(k, ComponentModel::SupportColumn).data(Qt::UserRole).toDouble();
            const double support1pct = model->index(k, ComponentModel::Support1pctColumn).data(Qt::UserRole).toDouble();
            const double moving = model->index(k, ComponentModel::MovingShareColumn).data(Qt::UserRole).toDouble();
            qInfo("component %d: support %.3f, support_1pct %.3f, moving %.3f%s", k, support, support1pct, moving,
                  expected.dead[i] ? " (dead)" : "");
            QCOMPARE(support1pct, expected.support1pct[i]);
            QCOMPARE(moving, expected.movingShare[i]);
            QVERIFY(support1pct > 0 && support1pct <= support);
            const QString shown = model->index(k, ComponentModel::MovingShareColumn).data().toString();
            QCOMPARE(shown == QStringLiteral("dead"), static_cast<bool>(expected.dead[i]));
        }
    }

    void logColoursShowSmallMagnitudes() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        const ResultBundle& result = *window->document()->result();
        // The component with the most elements between 1/1000 and 1/20 of its peak: what the
        // linear scale shows as grey and the log scale must show.
        const auto smallCount = [&](int c) {
            const Eigen::VectorXd& m = result.magnitudes[static_cast<size_t>(c)];
            const double p = result.peakMagnitude[static_cast<size_t>(c)];
            return static_cast<int>((m.array() >= 1e-3 * p && m.array() < 0.05 * p).count());
        };
        int k = 0;
        for (int c = 1; c < result.componentCount(); ++c)
            if (smallCount(c) > smallCount(k)) k = c;
        window->componentDock()->selectComponent(k);
        window->setViewMode(ViewMode::Component);
        VtkViewWidget* view = window->view();
        QVERIFY(view->hasScalars());
        QCOMPARE(view->colourScale(), VtkViewWidget::ColourScale::Linear);
        QCOMPARE(view->legendMinimum(), 0.0);
        const int linearWarm = warmPixels(viewImage(*window));

        // The dock's toggle: the log scale, its legend from 1/1000 of the peak, warm colours where
        // the component is small but not zero.
        QCheckBox* toggle = window->componentDock()->logColoursBox();
        QTest::mouseClick(toggle, Qt::LeftButton, {}, QPoint(8, toggle->height() / 2));
        QVERIFY(toggle->isChecked());
        QVERIFY(window->scene()->logColours());
        QCOMPARE(view->colourScale(), VtkViewWidget::ColourScale::Logarithmic);
        const double peak = result.peakMagnitude[static_cast<size_t>(k)];
        QVERIFY(std::abs(view->legendMinimum() - 1e-3 * peak) < 1e-12 * peak);
        QVERIFY(std::abs(view->legendMaximum() - peak) < 1e-12 * peak);
        QVERIFY(view->legendTitle().contains(QStringLiteral("log")));
        const QImage logImage = viewImage(*window);
        const int logWarm = warmPixels(logImage);
        const Eigen::VectorXd& m = result.magnitudes[static_cast<size_t>(k)];
        const int small = static_cast<int>((m.array() >= 1e-3 * peak && m.array() < 0.05 * peak).count());
        qInfo("component %d: %d of %d elements in [1e-3, 5e-2] of the peak; warm pixels linear %d, log %d", k, small,
              static_cast<int>(m.size()), linearWarm, logWarm);
        QVERIFY(small > 0);  // there is something small to show
        QCOMPARE(linearWarm, 0);
        QVERIFY(logWarm > 0);
        // The setting stays when another component is selected, and the edited pose uses it too.
        window->componentDock()->selectComponent((k + 1) % result.componentCount());
        QCOMPARE(view->colourScale(), VtkViewWidget::ColourScale::Logarithmic);
        window->setViewMode(ViewMode::EditedPose);
        QCOMPARE(view->colourScale(), VtkViewWidget::ColourScale::Logarithmic);

        toggle->setChecked(false);
        QCOMPARE(view->colourScale(), VtkViewWidget::ColourScale::Linear);
        QCOMPARE(view->legendMinimum(), 0.0);
        QVERIFY(!view->legendTitle().contains(QStringLiteral("log")));
        QCOMPARE(warmPixels(viewImage(*window)), 0);
    }

    void cancelKeepsPreviousResult() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        const std::shared_ptr<const ResultBundle> previous = window->document()->result();
        window->document()->setWeight(1, 0.5);

        // A long run: many components and iterations.
        SettingsDock* settings = window->settingsDock();
        settings->componentsBox()->setValue(40);
        settings->iterationsBox()->setValue(5000);
        QSignalSpy progress(window->decompositionJob(), &BackgroundJob::progress);
        QSignalSpy cancelled(window->decompositionJob(), &BackgroundJob::cancelled);
        QSignalSpy succeeded(window->decompositionJob(), &BackgroundJob::succeeded);
        QTest::mouseClick(settings->decomposeButton(), Qt::LeftButton);
        QVERIFY(window->decompositionJob()->isRunning());
        QVERIFY(!settings->decomposeButton()->isEnabled());
        // Wait until the solver iterates, so that the cancel hits the real work.
        QTRY_VERIFY_WITH_TIMEOUT(std::any_of(progress.begin(), progress.end(),
                                             [](const QList<QVariant>& args) { return args.value(0).toString() == QLatin1String("iteration"); }),
                                 kLong);
        // The GUI thread is free meanwhile: it has just delivered the progress while the job runs.
        QVERIFY(window->decompositionJob()->isRunning());

        // Latencies are printed, not asserted (a loaded machine decides them); that the cancel
        // stops the work is shown by no result: 5000 iterations of K = 40 would take minutes.
        QElapsedTimer timer;
        timer.start();
        QTest::mouseClick(settings->progress()->cancelButton(), Qt::LeftButton);
        QVERIFY(cancelled.wait(kLong));
        qInfo("cancelled %lld ms after the click", static_cast<long long>(timer.elapsed()));
        QCOMPARE(succeeded.count(), 0);
        QVERIFY(!window->decompositionJob()->isRunning());
        QVERIFY(settings->decomposeButton()->isEnabled());
        // The core's computation itself ends at its next progress report or cancellation poll
        // (a sixteenth of a component step at most).
        QTRY_VERIFY_WITH_TIMEOUT(BackgroundJob::activeWorkers() == 0, kLong);
        qInfo("the worker stopped %lld ms after the click", static_cast<long long>(timer.elapsed()));
        QCOMPARE(succeeded.count(), 0);
        QTest::qWait(200);  // anything it might still post arrives now, and must be dropped

        // The previous result and the edit are intact.
        QCOMPARE(window->document()->result(), previous);
        QCOMPARE(window->componentModel()->rowCount(), 3);
        QCOMPARE(window->document()->weights()[1], 0.5);
        QVERIFY(window->document()->isOutOfDate());  // the settings now differ from the result's
    }

    // The mouse wheel over a spin box the user has not clicked scrolls the dock and leaves the
    // setting; once the box has focus the wheel changes it (what a user means by clicking it).
    // "lambda from: chosen by validation" greys the lambda box, the decomposition tries every
    // candidate, the result line says what was chosen, and the result is up to date afterwards
    // (its lambda is the chosen one, the dock's is ignored).
    void lambdaChosenByValidationIsReportedAndUpToDate() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        SettingsDock* dock = window->settingsDock();
        auto* choice = dock->findChild<QComboBox*>(QStringLiteral("lambdaChoiceBox"));
        auto* lambda = dock->findChild<QDoubleSpinBox*>(QStringLiteral("lambdaBox"));
        QVERIFY(choice && lambda);
        QVERIFY(lambda->isEnabled());
        choice->setCurrentIndex(choice->findData(QStringLiteral("validation")));
        QVERIFY(!lambda->isEnabled());
        QVERIFY(decompose(*window, 3, 3));
        const sdg::Decomposition& d = *window->document()->result()->decomposition;
        QCOMPARE(static_cast<int>(d.lambdaChoice.candidates.size()), 5);
        QCOMPARE(d.settings.solver.lambda, d.lambdaChoice.chosenLambda());
        QVERIFY(!window->document()->isOutOfDate());
        QVERIFY(dock->status().contains(QStringLiteral("up to date")));
        QVERIFY2(dock->status().contains(QStringLiteral("chosen by validation")), qPrintable(dock->status()));
        choice->setCurrentIndex(choice->findData(QStringLiteral("fixed")));
        QVERIFY(lambda->isEnabled());
        QVERIFY(window->document()->isOutOfDate());  // now the dock asks for lambda as given
    }

    void wheelOverUnfocusedSpinBoxScrollsDock() {
        auto window = newWindow();
        window->resize(1280, 700);
        QVERIFY(openFolder(*window, kExample));
        SettingsDock* dock = window->settingsDock();
        auto* area = dock->findChild<QScrollArea*>(QStringLiteral("settingsScrollArea"));
        QVERIFY(area);
        QTRY_VERIFY(area->verticalScrollBar()->maximum() > 0);  // the settings are taller than the dock
        // The Decompose button is outside the scrolled part: always visible.
        QVERIFY(!area->widget()->isAncestorOf(dock->decomposeButton()));
        QVERIFY(dock->decomposeButton()->isVisible());
        auto* spin = dock->findChild<QSpinBox*>(QStringLiteral("admmIterationsBox"));
        QVERIFY(spin);
        area->ensureWidgetVisible(spin);
        area->verticalScrollBar()->setValue(0);
        const int value = spin->value();
        const auto wheel = [spin](int steps) {
            const QPointF centre(spin->width() / 2.0, spin->height() / 2.0);
            QWheelEvent event(centre, spin->mapToGlobal(centre), QPoint(), QPoint(0, -120 * steps), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(spin, &event);
        };
        QVERIFY(!spin->hasFocus());
        wheel(3);
        QCOMPARE(spin->value(), value);
        QVERIFY(area->verticalScrollBar()->value() > 0);

        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
        spin->setFocus();
        QTRY_VERIFY(spin->hasFocus());
        wheel(1);
        QVERIFY(spin->value() != value);
    }

    // Decompose is in the Decomposition menu and the toolbar with Ctrl+Return; Cancel likewise.
    void ctrlReturnStartsDecomposition() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        QVERIFY(window->decomposeAction()->isEnabled());
        QVERIFY(!window->cancelDecompositionAction()->isEnabled());
        QVERIFY(window->mainToolBar()->actions().contains(window->decomposeAction()));
        QVERIFY(window->mainToolBar()->actions().contains(window->cancelDecompositionAction()));
        window->settingsDock()->componentsBox()->setValue(3);
        window->settingsDock()->iterationsBox()->setValue(2);
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
        QSignalSpy started(window->decompositionJob(), &BackgroundJob::started);
        QSignalSpy done(window->decompositionJob(), &BackgroundJob::succeeded);
        QTest::keyClick(window.get(), Qt::Key_Return, Qt::ControlModifier);
        QTRY_COMPARE(started.count(), 1);
        QVERIFY(!window->decomposeAction()->isEnabled());
        QVERIFY(done.wait(kLong));
        QCOMPARE(window->document()->result()->componentCount(), 3);
        QVERIFY(window->decomposeAction()->isEnabled());
        QVERIFY(!window->cancelDecompositionAction()->isEnabled());
    }

    // Export Pose as OBJ opens next to the input, named after it; then in the folder last used.
    void exportDialogStartsNextToInput() {
        QTemporaryDir dir;
        const QString frames = dir.filePath(QStringLiteral("walk"));
        QVERIFY(QDir().mkpath(frames));
        for (int f = 0; f < 3; ++f) {
            const QString name = QStringLiteral("frame_%1.obj").arg(f * 10, 3, 10, QLatin1Char('0'));
            QVERIFY(QFile::copy(QDir(kExample).filePath(name), QDir(frames).filePath(name)));
        }
        auto window = newWindow();
        QVERIFY(openFolder(*window, frames));
        QVERIFY(decompose(*window, 2, 1));
        FileDialogSeen seen = whileFileDialogOpens([&]() { window->fileActions()->exportPoseAction()->trigger(); });
        QVERIFY(seen.shown);
        QCOMPARE(QDir::cleanPath(seen.directory), QDir::cleanPath(dir.path()));
        QCOMPARE(QFileInfo(seen.selected).fileName(), QStringLiteral("walk-pose.obj"));
        seen = whileFileDialogOpens([&]() { window->fileActions()->exportGltfComponentsAction()->trigger(); });
        QVERIFY(seen.shown);
        QCOMPARE(QFileInfo(seen.selected).fileName(), QStringLiteral("walk-components.glb"));

        // A folder used for an export is where the next dialog starts.
        const QString elsewhere = dir.filePath(QStringLiteral("exports"));
        QVERIFY(QDir().mkpath(elsewhere));
        window->fileActions()->exportPaths().used(QDir(elsewhere).filePath(QStringLiteral("x.obj")));
        seen = whileFileDialogOpens([&]() { window->fileActions()->exportPoseAction()->trigger(); });
        QVERIFY(seen.shown);
        QCOMPARE(QDir::cleanPath(seen.directory), QDir::cleanPath(elsewhere));
    }

    void parameterChangeMarksOutOfDate() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        QVERIFY(!window->document()->isOutOfDate());
        auto* dMax = window->settingsDock()->findChild<QDoubleSpinBox*>(QStringLiteral("dMaxBox"));
        QVERIFY(dMax);
        dMax->setValue(0.5);
        QVERIFY(window->document()->isOutOfDate());
        QVERIFY(window->settingsDock()->status().contains(QStringLiteral("Out of date")));
        dMax->setValue(0.7);
        QVERIFY(!window->document()->isOutOfDate());
        window->settingsDock()->methodBox()->setCurrentIndex(1);
        QVERIFY(window->document()->isOutOfDate());
    }

    void errorsNameTheFile() {
        auto window = newWindow();
        QSignalSpy errors(window.get(), &MainWindow::errorReported);
        const QString missing = QStringLiteral("/nonexistent/sparsedg-frames");
        window->openSequenceFolder(missing);
        QVERIFY(errors.wait(kLong));
        QVERIFY2(errors.last().value(1).toString().contains(missing), qPrintable(errors.last().value(1).toString()));

        // A folder whose second frame has another vertex count: the message names that file.
        QTemporaryDir dir;
        QFile::copy(kExample + QStringLiteral("/frame_000.obj"), dir.filePath(QStringLiteral("frame_000.obj")));
        QFile bad(dir.filePath(QStringLiteral("frame_001.obj")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        bad.close();
        window->openSequenceFolder(dir.path());
        QVERIFY(errors.wait(kLong));
        const QString message = errors.last().value(1).toString();
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("frame_001.obj")), qPrintable(message));
        QVERIFY(!window->document()->hasSequence());

        // A result file that is not one.
        QFile fake(dir.filePath(QStringLiteral("result.h5")));
        QVERIFY(fake.open(QIODevice::WriteOnly));
        fake.write("not hdf5");
        fake.close();
        window->openResultFile(fake.fileName());
        QVERIFY(errors.wait(kLong));
        QVERIFY(errors.last().value(1).toString().contains(QStringLiteral("result.h5")));
    }

    void errorDialogIsNotModal() {
        auto window = newWindow();
        window->setErrorDialogsEnabled(true);
        QSignalSpy errors(window.get(), &MainWindow::errorReported);
        window->openSequenceFolder(QStringLiteral("/nonexistent/again"));
        QVERIFY(errors.wait(kLong));
        auto* box = window->findChild<QMessageBox*>(QStringLiteral("errorBox"));
        QVERIFY(box);
        QTRY_VERIFY(box->isVisible());
        QVERIFY(!box->isModal());
        QVERIFY(box->text().contains(QStringLiteral("/nonexistent/again")));
        box->close();  // deletes itself
        QTRY_VERIFY(!window->findChild<QMessageBox*>(QStringLiteral("errorBox")));
    }

    void saveAndOpenResult() {
        auto window = decomposedExample(4, 2);
        QVERIFY(window);
        QVERIFY(window->document()->isUnsaved());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bone.h5"));
        QSignalSpy saved(window.get(), &MainWindow::resultSaved);
        window->saveResultFile(path);
        QVERIFY(saved.wait(kLong));
        QVERIFY(QFileInfo::exists(path));
        QVERIFY(!window->document()->isUnsaved());
        const Eigen::MatrixXd weights = window->document()->result()->decomposition->solution.weights;

        auto other = newWindow();
        QSignalSpy opened(other.get(), &MainWindow::resultOpened);
        other->openResultFile(path);
        QVERIFY(opened.wait(kLong));
        QCOMPARE(other->componentModel()->rowCount(), 4);
        QVERIFY(other->document()->result()->decomposition->solution.weights.isApprox(weights));
        QCOMPARE(other->settingsDock()->settings().solver.components, 4);
        QVERIFY(!other->document()->isOutOfDate());
        QCOMPARE(other->scene()->mode(), ViewMode::Reconstruction);
        QVERIFY(other->recentFiles().contains(QDir::cleanPath(path)));
    }

    void exportAnimation() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        QTemporaryDir dir;
        QSignalSpy exported(window.get(), &MainWindow::animationExported);
        window->exportAnimationObj(dir.filePath(QStringLiteral("frames")));
        QVERIFY(exported.wait(kLong));
        QCOMPARE(exported.last().value(1).toInt(), 40);
        const sdg::PolygonMesh frame = sdg::readMeshFile(dir.filePath(QStringLiteral("frames/frame_0017.obj")).toStdString());
        const sdg::Positions& expected = window->document()->result()->reconstruction[17];
        QVERIFY((frame.vertices - expected).cwiseAbs().maxCoeff() < 1e-9);
    }

    // The studio's Export Animation and `sparsedg export --animation` of the saved result write the
    // same bytes, for a result with rigid alignment (global motion off) and one with global motion.
    void exportAnimationMatchesCli() {
        for (const bool align : {true, false}) {
            auto window = newWindow();
            QVERIFY(openFolder(*window, kExample));
            SettingsDock* settings = window->settingsDock();
            auto* alignBox = settings->findChild<QCheckBox*>(QStringLiteral("alignBox"));
            QVERIFY(alignBox);
            sdg::DecompositionSettings chosen = settings->settings();
            chosen.align = align;
            chosen.globalMotion = align ? sdg::Toggle::Off : sdg::Toggle::On;
            settings->setSettings(chosen);
            QCOMPARE(alignBox->isChecked(), align);
            QVERIFY(decompose(*window, 10, 3));
            const sdg::Decomposition& d = *window->document()->result()->decomposition;
            QCOMPARE(d.frameMotions.size(), size_t(40));
            QCOMPARE(d.globalMotionApplied, !align);

            QTemporaryDir dir;
            const QString result = dir.filePath(QStringLiteral("result.h5"));
            QSignalSpy saved(window.get(), &MainWindow::resultSaved);
            window->saveResultFile(result);
            QVERIFY(saved.wait(kLong));
            QSignalSpy exported(window.get(), &MainWindow::animationExported);
            window->exportAnimationObj(dir.filePath(QStringLiteral("studio")));
            QVERIFY(exported.wait(kLong));

            QProcess cli;
            cli.start(QStringLiteral(SPARSEDG_CLI), {QStringLiteral("export"), result, QStringLiteral("-o"),
                                                     dir.filePath(QStringLiteral("cli")), QStringLiteral("--animation")});
            QVERIFY(cli.waitForFinished(kLong));
            QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());

            const QStringList names = QDir(dir.filePath(QStringLiteral("studio"))).entryList(QDir::Files, QDir::Name);
            QCOMPARE(names.size(), 40);
            QCOMPARE(QDir(dir.filePath(QStringLiteral("cli"))).entryList(QDir::Files, QDir::Name), names);
            for (const QString& name : names) {
                QFile a(dir.filePath(QStringLiteral("studio/") + name)), b(dir.filePath(QStringLiteral("cli/") + name));
                QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
                QVERIFY2(a.readAll() == b.readAll(), qPrintable(name));
            }
            // And they follow the input frames (input placement), frame 17 for one.
            const sdg::PolygonMesh frame = sdg::readMeshFile(dir.filePath(QStringLiteral("cli/frame_0017.obj")).toStdString());
            const sdg::Positions& input = window->document()->sequence()->frames[17];
            const double rms = std::sqrt((frame.vertices - input).rowwise().squaredNorm().mean());
            const double diagonal = (input.colwise().maxCoeff() - input.colwise().minCoeff()).norm();
            QVERIFY2(rms < 0.05 * diagonal, qPrintable(QString::number(rms / diagonal)));
        }
    }

    // File > Export Pose as OBJ and Export Animation keep a textured input's surface: the same
    // lines as `sparsedg reconstruct` and `export --animation` write (vt, v/vt/vn corners, the
    // input's quads, usemtl, mtllib), the .mtl beside the files (core io/obj_surface.h).
    void exportsKeepTheInputSurface() {
        QTemporaryDir dir;
        const QString frames = dir.filePath(QStringLiteral("frames"));
        QVERIFY(QDir().mkpath(frames));
        const auto write = [](const QString& path, const QByteArray& text) {
            QFile f(path);
            return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
        };
        const int nx = 5, ny = 4;
        for (int f = 0; f < 4; ++f) {
            QByteArray obj = "mtllib grid.mtl\n";
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    obj += QByteArray("v ") + QByteArray::number(0.25 * i) + " " + QByteArray::number(0.25 * j) + " " +
                           QByteArray::number(0.1 * f * std::sin(0.75 * i) * (i > 2 ? 1.0 : 0.2), 'g', 17) + "\n";
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    obj += QByteArray("vt ") + QByteArray::number(i / 4.0) + " " + QByteArray::number(j / 3.0, 'g', 17) + "\n";
            obj += "vn 0 0 1\n";
            for (int j = 0; j + 1 < ny; ++j) {
                obj += j == 0 ? "usemtl Low\n" : j == 1 ? "usemtl High\n" : "";
                for (int i = 0; i + 1 < nx; ++i) {
                    const int a = j * nx + i + 1;
                    const QByteArray c[4] = {QByteArray::number(a), QByteArray::number(a + 1), QByteArray::number(a + nx + 1),
                                             QByteArray::number(a + nx)};
                    obj += "f " + c[0] + "/" + c[0] + "/1 " + c[1] + "/" + c[1] + "/1 " + c[2] + "/" + c[2] + "/1 " + c[3] + "/" + c[3] + "/1\n";
                }
            }
            QVERIFY(write(frames + QStringLiteral("/frame_%1.obj").arg(f), obj));
        }
        const QByteArray mtl = "newmtl Low\nKd 1 0 0\nnewmtl High\nKd 0 0 1\n";
        QVERIFY(write(frames + QStringLiteral("/grid.mtl"), mtl));
        const QString result = dir.filePath(QStringLiteral("result.h5"));
        const auto runCli = [](const QStringList& arguments) {
            QProcess cli;
            cli.start(QStringLiteral(SPARSEDG_CLI), arguments);
            return cli.waitForFinished(kLong) && cli.exitCode() == 0;
        };
        QVERIFY(runCli({QStringLiteral("decompose"), frames, QStringLiteral("-o"), result, QStringLiteral("-K"), QStringLiteral("2"),
                        QStringLiteral("--iterations"), QStringLiteral("5"), QStringLiteral("-q")}));
        auto window = newWindow();
        QVERIFY(openResult(*window, result));
        QVERIFY(window->document()->result()->decomposition->surface.hasTexcoords());

        // The pose the studio shows, and the CLI's reconstruction at the same weights.
        QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("studio"))) && QDir().mkpath(dir.filePath(QStringLiteral("cli"))));
        QVERIFY(window->exportPoseObj(dir.filePath(QStringLiteral("studio/pose.obj"))));
        QStringList weights;
        const Eigen::VectorXd& w = window->document()->weights();
        for (Eigen::Index k = 0; k < w.size(); ++k) weights << QStringLiteral("%1=%2").arg(k).arg(w[k], 0, 'g', 17);
        QVERIFY(runCli({QStringLiteral("reconstruct"), result, QStringLiteral("-o"), dir.filePath(QStringLiteral("cli/pose.obj")),
                        QStringLiteral("--weights"), weights.join(QLatin1Char(','))}));
        // The same lines after each file's own comment.
        const auto body = [](const QString& path) {
            QFile f(path);
            if (!f.open(QIODevice::ReadOnly)) return QByteArrayList();
            QByteArrayList lines = f.readAll().split('\n');
            lines.removeIf([](const QByteArray& line) { return line.startsWith('#'); });
            return lines;
        };
        const QByteArrayList studioPose = body(dir.filePath(QStringLiteral("studio/pose.obj")));
        QCOMPARE(studioPose, body(dir.filePath(QStringLiteral("cli/pose.obj"))));
        QVERIFY(studioPose.contains("usemtl High"));
        QVERIFY(studioPose.contains("f 6/6/1 7/7/1 12/12/1 11/11/1"));
        QVERIFY(studioPose.contains("vt 0.25 0"));
        QFile copied(dir.filePath(QStringLiteral("studio/grid.mtl")));
        QVERIFY(copied.open(QIODevice::ReadOnly));
        QCOMPARE(copied.readAll(), mtl);

        // Export Animation: the same files as the CLI's (textured, with the .mtl).
        QSignalSpy exported(window.get(), &MainWindow::animationExported);
        window->exportAnimationObj(dir.filePath(QStringLiteral("studio-animation")));
        QVERIFY(exported.wait(kLong));
        QVERIFY(runCli({QStringLiteral("export"), result, QStringLiteral("-o"), dir.filePath(QStringLiteral("cli-animation")),
                        QStringLiteral("--animation")}));
        const QStringList names = QDir(dir.filePath(QStringLiteral("studio-animation"))).entryList(QDir::Files, QDir::Name);
        QCOMPARE(names, QDir(dir.filePath(QStringLiteral("cli-animation"))).entryList(QDir::Files, QDir::Name));
        QVERIFY(names.contains(QStringLiteral("grid.mtl")));
        QCOMPARE(names.size(), 5);
        for (const QString& name : names)
            QCOMPARE(body(dir.filePath(QStringLiteral("studio-animation/") + name)), body(dir.filePath(QStringLiteral("cli-animation/") + name)));
    }

    // File > Export as glTF writes what `sparsedg export -o OUT.glb --components / --animation`
    // writes from the saved result, byte for byte, in the background; the menu has its entries.
    void exportGltfMatchesCli() {
        auto window = decomposedExample(4, 2);
        QVERIFY(window);
        QMenu* gltfMenu = nullptr;
        for (QMenu* menu : window->findChildren<QMenu*>())
            if (menu->title().remove(QLatin1Char('&')) == QStringLiteral("Export as glTF")) gltfMenu = menu;
        QVERIFY(gltfMenu);
        QCOMPARE(gltfMenu->actions().size(), 3);
        QVERIFY(gltfMenu->actions()[0]->isEnabled());
        QTemporaryDir dir;
        const QString result = dir.filePath(QStringLiteral("result.h5"));
        QSignalSpy saved(window.get(), &MainWindow::resultSaved);
        window->saveResultFile(result);
        QVERIFY(saved.wait(kLong));
        const struct {
            GltfContent content;
            const char* name;
            const char* option;
        } cases[] = {{GltfContent::Components, "components.glb", "--components"},
                     {GltfContent::Animation, "animation.glb", "--animation"}};
        for (const auto& c : cases) {
            QSignalSpy exported(window.get(), &MainWindow::gltfExported);
            window->exportGltf(dir.filePath(QStringLiteral("studio-") + QLatin1String(c.name)), c.content);
            QVERIFY(exported.wait(kLong));
            // Components: K targets and one more per component whose weights go below 0 (its negation).
            const Eigen::MatrixXd& W = window->document()->result()->decomposition->solution.weights;
            int negative = 0;
            for (Eigen::Index k = 0; k < W.cols(); ++k) negative += W.col(k).minCoeff() < 0;
            QCOMPARE(exported.last().value(1).toInt(), c.content == GltfContent::Components ? 4 + negative : 40);
            QCOMPARE(exported.last().value(2).toBool(), c.content == GltfContent::Animation);
            QProcess cli;
            cli.start(QStringLiteral(SPARSEDG_CLI), {QStringLiteral("export"), result, QStringLiteral("-o"),
                                                     dir.filePath(QStringLiteral("cli-") + QLatin1String(c.name)),
                                                     QLatin1String(c.option)});
            QVERIFY(cli.waitForFinished(kLong));
            QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
            if (c.content == GltfContent::Components) {
                // The E_rms the studio reports is the one the CLI prints.
                const QString printed = QString::fromUtf8(cli.readAllStandardOutput());
                QVERIFY2(printed.contains(QString::number(exported.last().value(3).toDouble(), 'f', 6)), qPrintable(printed));
            }
            QFile a(dir.filePath(QStringLiteral("studio-") + QLatin1String(c.name)));
            QFile b(dir.filePath(QStringLiteral("cli-") + QLatin1String(c.name)));
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            const QByteArray bytes = a.readAll();
            QVERIFY(bytes.startsWith("glTF"));
            QVERIFY2(bytes == b.readAll(), c.name);
        }
    }

    // The reference SPLOCS tool's animation .h5 opens as a sequence (File > Open's path, the
    // open-sequence path and drag and drop), not as a result.
    void openReferenceToolAnimation() {
        const QString file = QStringLiteral(SPARSEDG_DATA_DIR "/splocs-cyl5k/reference-tool-files/animation_input.h5");
        QVERIFY2(QFileInfo::exists(file), qPrintable(file));
        QVERIFY(FileController::openFileFilter().contains(QStringLiteral("*.h5")));
        QVERIFY(FileController::openFileFilter().contains(QStringLiteral("*.ply")));
        {
            auto window = newWindow();
            QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);
            QSignalSpy errors(window.get(), &MainWindow::errorReported);
            window->openPath(file);  // what File > Open calls
            QVERIFY(opened.wait(kLong));
            QCOMPARE(errors.count(), 0);
            QCOMPARE(QFileInfo(opened.last().value(0).toString()), QFileInfo(file));
            QCOMPARE(window->document()->sequence()->frameCount(), 40);
            QCOMPARE(window->document()->sequence()->vertexCount(), 5120);
            QVERIFY(!window->document()->hasResult());
            QCOMPARE(window->scene()->mode(), ViewMode::Original);
            QVERIFY(window->settingsDock()->decomposeButton()->isEnabled());
        }
        {
            auto window = newWindow();
            QVERIFY(openFolder(*window, file));  // the open-sequence path
            QCOMPARE(window->document()->sequence()->frameCount(), 40);
        }
        auto window = newWindow();
        QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);
        QVERIFY(dropOnWindow(*window, file));
        QVERIFY(opened.wait(kLong));
        QCOMPARE(window->document()->sequence()->vertexCount(), 5120);
    }

    // A scene file with two animated meshes (Collada: two quads moving up): the studio asks which
    // one, from File > Open and from a drop, and opens the one chosen.
    void openSceneAsksWhichMesh() {
        QVERIFY(FileController::openFileFilter().contains(QStringLiteral("*.fbx")));
        QVERIFY(FileController::openFileFilter().contains(QStringLiteral("*.glb")));
        QVERIFY(FileController::openFileFilter().contains(QStringLiteral("*.dae")));
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("two.dae"));
        QString collada = QStringLiteral(
            "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
            "<asset><up_axis>Y_UP</up_axis></asset><library_geometries>");
        QString animations, nodes;
        for (int i = 0; i < 2; ++i) {
            const QString id = i ? QStringLiteral("Right") : QStringLiteral("Left");
            const int x = 3 * i;
            collada += QStringLiteral(
                           "<geometry id=\"%1-mesh\"><mesh><source id=\"%1-p\"><float_array id=\"%1-a\" count=\"12\">%2 0 0 %3 0 0 %3 1 0 %2 1 0"
                           "</float_array><technique_common><accessor source=\"#%1-a\" count=\"4\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
                           "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
                           "<vertices id=\"%1-v\"><input semantic=\"POSITION\" source=\"#%1-p\"/></vertices><triangles count=\"2\">"
                           "<input semantic=\"VERTEX\" source=\"#%1-v\" offset=\"0\"/><p>0 1 2 0 2 3</p></triangles></mesh></geometry>")
                           .arg(id).arg(x).arg(x + 1);
            animations += QStringLiteral(
                              "<animation id=\"%1-move\"><source id=\"%1-i\"><float_array id=\"%1-ia\" count=\"2\">0 1</float_array><technique_common>"
                              "<accessor source=\"#%1-ia\" count=\"2\" stride=\"1\"><param name=\"TIME\" type=\"float\"/></accessor></technique_common>"
                              "</source><source id=\"%1-o\"><float_array id=\"%1-oa\" count=\"6\">0 0 0 0 1 0</float_array><technique_common>"
                              "<accessor source=\"#%1-oa\" count=\"2\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
                              "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source><sampler id=\"%1-s\"><input semantic=\"INPUT\" "
                              "source=\"#%1-i\"/><input semantic=\"OUTPUT\" source=\"#%1-o\"/></sampler><channel source=\"#%1-s\" target=\"%1/location\"/>"
                              "</animation>")
                              .arg(id);
            nodes += QStringLiteral("<node id=\"%1\" name=\"%1\"><translate sid=\"location\">0 0 0</translate>"
                                    "<instance_geometry url=\"#%1-mesh\"/></node>")
                         .arg(id);
        }
        collada += QStringLiteral("</library_geometries><library_animations>") + animations +
                   QStringLiteral("</library_animations><library_visual_scenes><visual_scene id=\"Scene\">") + nodes +
                   QStringLiteral("</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#Scene\"/></scene></COLLADA>");
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(collada.toUtf8());
        out.close();

        auto window = newWindow();
        QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);
        QSignalSpy errors(window.get(), &MainWindow::errorReported);
        window->openPath(file);  // what File > Open calls
        QInputDialog* chooser = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT((chooser = window->findChild<QInputDialog*>(QStringLiteral("importChoiceDialog"))) != nullptr, kLong);
        QCOMPARE(chooser->comboBoxItems(), QStringList({QStringLiteral("Left"), QStringLiteral("Right")}));
        QCOMPARE(errors.count(), 0);
        QCOMPARE(opened.count(), 0);
        chooser->setTextValue(QStringLiteral("Right"));
        chooser->accept();
        QVERIFY(opened.wait(kLong));
        QCOMPARE(errors.count(), 0);
        const sdg::MeshSequence& sequence = *window->document()->sequence();
        QCOMPARE(sequence.vertexCount(), 4);  // two triangles' six corners, welded
        QCOMPARE(sequence.frames[0].col(0).minCoeff(), 3.0);  // the right quad
        QCOMPARE(sequence.frames.back().col(1).maxCoeff(), 2.0);

        auto dropped = newWindow();
        QVERIFY(dropOnWindow(*dropped, file));
        QTRY_VERIFY_WITH_TIMEOUT(dropped->findChild<QInputDialog*>(QStringLiteral("importChoiceDialog")) != nullptr, kLong);
    }

    void timelineClickMovesFrame() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        window->componentDock()->selectComponent(1);
        QCOMPARE(window->timelineDock()->plottedComponentCount(), 1);
        QChartView* view = window->timelineDock()->errorsView();
        QChart* chart = view->chart();
        // Where frame 23 is on the chart (any series attached to the frame axis will do).
        QAbstractSeries* series = chart->series().value(0);
        QVERIFY(series);
        const QPointF inChart = chart->mapToPosition(QPointF(23.0, 0.0), series) + QPointF(0, -5);
        const QPoint inView = view->mapFromScene(chart->mapToScene(inChart));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, inView);
        QCOMPARE(window->scene()->frame(), 23);
        QCOMPARE(window->frameSlider()->value(), 23);
    }

    void playbackAdvancesFrames() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        window->setPlaying(true);
        QVERIFY(window->isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(window->scene()->frame() >= 3, kLong);
        window->setPlaying(false);
        const int frame = window->scene()->frame();
        QTest::qWait(300);
        QCOMPARE(window->scene()->frame(), frame);
    }

    void dragAndDropFolder() {
        auto window = newWindow();
        QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);
        QVERIFY(dropOnWindow(*window, kExample));
        QVERIFY(opened.wait(kLong));
        QCOMPARE(QDir(opened.last().value(0).toString()), QDir(kExample));

        // Something that is neither a folder nor a result is refused.
        QTemporaryDir dir;
        QFile text(dir.filePath(QStringLiteral("notes.txt")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.close();
        QMimeData other;
        other.setUrls({QUrl::fromLocalFile(text.fileName())});
        QDragEnterEvent refused(QPoint(100, 100), Qt::CopyAction, &other, Qt::LeftButton, Qt::NoModifier);
        refused.setAccepted(false);
        QApplication::sendEvent(window.get(), &refused);
        QVERIFY(!refused.isAccepted());
    }

    void addSequenceFolder() {
        // A second sequence: every fourth frame of the example, copied into its own folder.
        QTemporaryDir dir;
        const QString second = dir.filePath(QStringLiteral("second"));
        QVERIFY(QDir().mkpath(second));
        const QStringList frames = QDir(kExample).entryList({QStringLiteral("*.obj")}, QDir::Files, QDir::Name);
        int copied = 0;
        for (int i = 0; i < frames.size(); i += 4, ++copied)
            QVERIFY(QFile::copy(QDir(kExample).filePath(frames[i]), QDir(second).filePath(frames[i])));
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        const int first = window->document()->sequence()->frameCount();
        QCOMPARE(first, frames.size());
        QSignalSpy added(window.get(), &MainWindow::sequenceAdded);
        window->addSequenceFolder(second);
        QVERIFY(added.wait(kLong));
        const sdg::MeshSequence& set = *window->document()->sequence();
        QCOMPARE(set.frameCount(), first + copied);
        QCOMPARE(static_cast<int>(set.sequences.size()), 2);
        QCOMPARE(QString::fromStdString(set.sequences[1].name), QStringLiteral("second"));
        QCOMPARE(set.sequences[1].firstFrame, first);

        // The boundary on the scrubber and the timeline; the status line names the frame's sequence.
        QCOMPARE(window->sequenceSlider()->boundaries(), QList<int>{first});
        QCOMPARE(window->timelineDock()->sequenceBoundaries(), QList<int>{first});
        auto* status = window->findChild<QLabel*>(QStringLiteral("statusLabel"));
        QVERIFY(status);
        window->setFrame(first + 2);
        QVERIFY2(status->text().contains(QStringLiteral("frame 2 of second")), qPrintable(status->text()));
        window->setFrame(1);
        QVERIFY2(status->text().contains(QStringLiteral("frame 1 of ") + QFileInfo(kExample).fileName()), qPrintable(status->text()));

        // The decomposition runs on every frame of both, and the result knows the sequences.
        QVERIFY(decompose(*window, 3, 2));
        const sdg::Decomposition& d = *window->document()->result()->decomposition;
        QCOMPARE(d.frameCount(), first + copied);
        QCOMPARE(static_cast<int>(d.sequences.size()), 2);
        QCOMPARE(window->timelineDock()->boundaryLineCount(window->timelineDock()->errorsView()->chart()), 1);
        QCOMPARE(window->timelineDock()->boundaryLineCount(window->timelineDock()->weightsView()->chart()), 1);

        // The evaluation window shows each sequence's errors under the row of the set.
        EvaluationWindow* evaluation = evaluate(*window, QStringLiteral("2"));
        QVERIFY(evaluation);
        QCOMPARE(static_cast<int>(evaluation->rows().size()), 2);  // both methods
        auto* table = evaluation->findChild<QTableWidget*>(QStringLiteral("evaluationTable"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 6);  // per method: the set, then its two sequences
        for (int m = 0; m < 2; ++m) {
            const sdg::EvaluationRow& row = evaluation->rows()[static_cast<size_t>(m)];
            QCOMPARE(static_cast<int>(row.sequences.size()), 2);
            for (int s = 0; s < 2; ++s) {
                const QTableWidgetItem* name = table->item(3 * m + 1 + s, 0);
                QVERIFY(name);
                QVERIFY2(name->text().contains(QString::fromStdString(row.sequences[static_cast<size_t>(s)].name)), qPrintable(name->text()));
                // Shown to 4 decimals.
                QVERIFY(std::abs(table->item(3 * m + 1 + s, 2)->text().toDouble() - row.sequences[static_cast<size_t>(s)].erms) < 6e-5);
            }
            QVERIFY(table->item(3 * m + 1, 0)->text().contains(QStringLiteral("second")) ||
                    table->item(3 * m + 2, 0)->text().contains(QStringLiteral("second")));
        }

        // Another mesh is refused with an error naming the folder; the set stays as it was.
        const QString other = dir.filePath(QStringLiteral("tetrahedron"));
        QVERIFY(QDir().mkpath(other));
        for (const char* name : {"a.obj", "b.obj"}) {
            QFile obj(QDir(other).filePath(QString::fromLatin1(name)));
            QVERIFY(obj.open(QIODevice::WriteOnly));
            obj.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
        }
        QSignalSpy failed(window.get(), &MainWindow::errorReported);
        window->addSequenceFolder(other);
        QVERIFY(failed.wait(kLong));
        QVERIFY2(window->lastError().contains(other), qPrintable(window->lastError()));
        QCOMPARE(window->document()->sequence()->frameCount(), first + copied);
    }

    void settingsAndRecentFilesPersist() {
        {
            auto window = newWindow();
            QVERIFY(openFolder(*window, kExample));
            window->settingsDock()->componentsBox()->setValue(7);
            window->settingsDock()->methodBox()->setCurrentIndex(1);
            auto* threads = window->settingsDock()->findChild<QSpinBox*>(QStringLiteral("threadsBox"));
            QVERIFY(threads);
            threads->setValue(1);
            QCOMPARE(window->settingsDock()->settings().threads, 1);
            window->resize(1111, 777);
            window->close();
        }
        auto window = std::make_unique<MainWindow>();
        QCOMPARE(window->settingsDock()->settings().solver.components, 7);
        QCOMPARE(window->settingsDock()->settings().method, sdg::Method::Vertex);
        QCOMPARE(window->settingsDock()->settings().threads, 1);
        QCOMPARE(window->size(), QSize(1111, 777));
        QVERIFY(window->recentFiles().value(0) == QDir::cleanPath(kExample));
    }

    void compareRunsBothMethods() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        window->settingsDock()->componentsBox()->setValue(3);
        window->settingsDock()->iterationsBox()->setValue(2);
        window->showCompareWindow();
        CompareWindow* compare = window->compareWindow();
        QVERIFY(compare);
        QSignalSpy ready(compare, &CompareWindow::resultsReady);
        QVERIFY(ready.wait(kLong));
        QCOMPARE(compare->result(0)->decomposition->method(), sdg::Method::DeformationGradient);
        QCOMPARE(compare->result(1)->decomposition->method(), sdg::Method::Vertex);
        QCOMPARE(compare->result(0)->componentCount(), 3);
        QCOMPARE(compare->result(1)->componentCount(), 3);
        QCOMPARE(compare->scene(0)->mode(), ViewMode::Component);
        // One camera: interacting with one view moves the other.
        QCOMPARE(compare->view(0)->renderer()->GetActiveCamera(), compare->view(1)->renderer()->GetActiveCamera());
        QCoreApplication::processEvents();
        for (int side = 0; side < 2; ++side) {
            const QImage image = compare->view(side)->grabFramebuffer();
            QVERIFY(meshPixels(image, compare->view(side)->backgroundColor()) > image.width() * image.height() / 100);
        }
    }

    void evaluationPlotsBothMethods() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        window->settingsDock()->iterationsBox()->setValue(2);
        EvaluationWindow* evaluation = evaluate(*window, QStringLiteral("2, 3"));
        QVERIFY(evaluation);
        QCOMPARE(static_cast<int>(evaluation->rows().size()), 4);
        for (const sdg::EvaluationRow& row : evaluation->rows()) {
            QVERIFY(row.erms > 0);
            QVERIFY(row.sted > 0);
            QVERIFY(row.support1pct > 0 && row.support1pct <= row.support);
            QVERIFY(row.dead >= 0 && row.dead <= row.components);
            QVERIFY(row.seconds > 0);
        }
        // The table shows the locality columns, and seconds that are not rounded to 0.0.
        auto* table = evaluation->findChild<QTableWidget*>(QStringLiteral("evaluationTable"));
        QVERIFY(table);
        QCOMPARE(table->columnCount(), 12);
        QCOMPARE(table->horizontalHeaderItem(8)->text(), QStringLiteral("Support 1%"));
        QCOMPARE(table->horizontalHeaderItem(9)->text(), QStringLiteral("Moving"));
        QCOMPARE(table->horizontalHeaderItem(10)->text(), QStringLiteral("Dead"));
        QCOMPARE(table->horizontalHeaderItem(11)->text(), QStringLiteral("Seconds"));
        for (int r = 0; r < table->rowCount(); ++r) {
            const QString seconds = table->item(r, 11)->text();
            qInfo("row %d: %s s (%.6f)", r, qPrintable(seconds), evaluation->rows()[static_cast<size_t>(r)].seconds);
            QVERIFY(seconds.toDouble() > 0);
            QCOMPARE(table->item(r, 10)->text().toInt(), evaluation->rows()[static_cast<size_t>(r)].dead);
        }
        QCOMPARE(parseComponentList(QStringLiteral("10, 5;5 20")), (std::vector<int>{5, 10, 20}));
        QVERIFY(parseComponentList(QStringLiteral("5, x")).empty());
    }

    void sequenceFolderDialogListsFrames() {
        // A folder of frames next to an empty one: the dialog must show the frames (but not the
        // other files) and still return a folder.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString frames = QDir(dir.path()).filePath(QStringLiteral("frames"));
        QVERIFY(QDir().mkpath(frames));
        QVERIFY(QDir().mkpath(QDir(dir.path()).filePath(QStringLiteral("empty"))));
        for (const char* name : {"frame_000.obj", "frame_001.OFF", "frame_002.ply", "notes.txt"}) {
            QFile file(QDir(frames).filePath(QString::fromLatin1(name)));
            QVERIFY(file.open(QIODevice::WriteOnly));
        }
        QFileDialog dialog(nullptr, QStringLiteral("test"), frames);
        configureSequenceFolderDialog(dialog);
        QCOMPARE(dialog.fileMode(), QFileDialog::Directory);
        QVERIFY(!dialog.testOption(QFileDialog::ShowDirsOnly));
        auto* model = dialog.findChild<QFileSystemModel*>();
        QVERIFY(model);
        const QModelIndex root = model->index(frames);
        QTRY_COMPARE_WITH_TIMEOUT(model->rowCount(root), 3, kLong);  // the three frames, not notes.txt
        QStringList shown;
        for (int r = 0; r < model->rowCount(root); ++r) shown << model->fileName(model->index(r, 0, root));
        shown.sort();
        QCOMPARE(shown, (QStringList{QStringLiteral("frame_000.obj"), QStringLiteral("frame_001.OFF"),
                                     QStringLiteral("frame_002.ply")}));
        dialog.setDirectory(dir.path());
        dialog.selectFile(frames);
        static_cast<QDialog&>(dialog).accept();  // QFileDialog::accept is protected; it still runs
        QCOMPARE(dialog.result(), static_cast<int>(QDialog::Accepted));
        QCOMPARE(dialog.selectedFiles(), QStringList{frames});
    }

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

    // Shift+click pins a vertex where it is (no drag, no weight change, one undo step); a drag of
    // another vertex then leaves it within a pixel, changes a few weights, and undo restores the
    // weights bit for bit, then removes the pin.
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
        QVERIFY(changed < after.size());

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

    // The falloff control: 0 shows "weights only" and the drag changes the weights alone; the
    // value persists in the settings.
    void dragFalloffPersistsAndZeroIsWeightsOnly() {
        {
            auto window = newWindow();
            QCOMPARE(window->dragTool()->falloff(), sdg::kDragFalloff);
            QCOMPARE(window->dragFalloffBox()->value(), sdg::kDragFalloff);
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

    // "Show what moved" colours the edited pose by the distance from the rest pose.
    void showWhatMovedColoursTheEditedPose() {
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        window->setViewMode(ViewMode::EditedPose);
        window->componentDock()->showMotionBox()->setChecked(true);
        QVERIFY(window->scene()->showMotion());
        QVERIFY(window->view()->hasScalars());
        QCOMPARE(window->scene()->shownMotionPeak(), 0.0);  // the rest pose: nothing moved
        window->document()->setWeight(1, 1.0);
        QVERIFY(window->scene()->shownMotionPeak() > 0.01);
        const QImage moved = viewImage(*window);
        window->componentDock()->showMotionBox()->setChecked(false);
        QVERIFY(!window->view()->hasScalars());
        QVERIFY(differingPixels(moved, viewImage(*window)) > 100);
    }

    // View > Colour by Material colours the mesh by the input's usemtl groups, in the original
    // and the edited pose, and says which group is which; an input without materials disables it.
    void materialGroupsColourTheView() {
        QTemporaryDir dir;
        const QString frames = dir.filePath(QStringLiteral("dressed"));
        QVERIFY(QDir().mkpath(frames));
        for (int f = 0; f < 4; ++f) {
            const QString name = QStringLiteral("frame_%1.obj").arg(f * 10, 3, 10, QLatin1Char('0'));
            QFile in(QDir(kExample).filePath(name));
            QVERIFY(in.open(QIODevice::ReadOnly));
            QStringList lines = QString::fromUtf8(in.readAll()).split(QLatin1Char('\n'));
            // The first half of the faces "skin", the rest "cloth".
            const int first = static_cast<int>(lines.indexOf(QRegularExpression(QStringLiteral("f .*"))));
            const int faces = static_cast<int>(lines.filter(QRegularExpression(QStringLiteral("^f "))).size());
            QVERIFY(first >= 0);
            lines.insert(first + faces / 2, QStringLiteral("usemtl cloth"));
            lines.insert(first, QStringLiteral("usemtl skin"));
            QFile out(QDir(frames).filePath(name));
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(lines.join(QLatin1Char('\n')).toUtf8());
        }
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        QVERIFY(!window->materialsAction()->isEnabled());  // the example has no materials
        QVERIFY(openFolder(*window, frames));
        QVERIFY(window->materialsAction()->isEnabled());
        const QImage plain = viewImage(*window);
        window->materialsAction()->trigger();
        QVERIFY(window->scene()->showMaterials());
        QVERIFY(window->view()->hasScalars());
        QVERIFY(differingPixels(plain, viewImage(*window)) > 100);
        QVERIFY(decompose(*window, 2, 1));
        window->setViewMode(ViewMode::EditedPose);
        QVERIFY(window->view()->hasScalars());
        window->materialsAction()->trigger();
        QVERIFY(!window->view()->hasScalars());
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
    // SPARSEDG_DRAG_RESULT=RESULT.h5 test_studio_gui dragUpdateTimeOnResult. Drags the vertex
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
        window->dragToolAction()->trigger();
        QVERIFY(window->dragTool()->isActive());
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
            if (handles == 1) QVERIFY(pixelDistance(shownVertexPixel(*window, best), QPointF(b)) <= 3.0);
            window->undoAction()->trigger();  // the drag (the pins stay)
            from = shownVertexPixel(*window, best);
        }
    }

    // The pose library dock: save, replace, rename, apply, delete, export all; the library reaches
    // the result file only when the result is saved, and comes back when it is reopened.
    void poseLibrarySavedWithResult() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("poses.h5"));
        QVERIFY(saveExampleResult(path, 4));
        auto window = newWindow();
        QVERIFY(openResult(*window, path));
        PoseLibraryDock* dock = window->poseLibraryDock();
        QVERIFY(!window->windowTitle().startsWith(QLatin1Char('*')));

        Eigen::VectorXd open(4), wide(4);
        open << 0.1234567890123456789, -0.75, 1.0 / 3.0, 0.0;
        wide << 1.5, std::sqrt(0.5), -1.0 / 7.0, 0.25;
        window->document()->setWeights(open);
        QTest::keyClicks(dock->nameEdit(), QStringLiteral("open"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        window->document()->setWeights(wide);
        dock->nameEdit()->setText(QStringLiteral("wide"));
        QTest::keyClick(dock->nameEdit(), Qt::Key_Return);
        dock->nameEdit()->setText(QStringLiteral("spare"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 3);
        QVERIFY(window->document()->posesUnsaved());
        QVERIFY(window->windowTitle().startsWith(QLatin1Char('*')));
        // The file is not touched behind the user's back.
        QVERIFY(sdg::loadDecomposition(path.toStdString()).poses.empty());

        // A taken or empty name is refused with a message; the library is unchanged.
        dock->nameEdit()->setText(QStringLiteral("   "));
        QVERIFY(!dock->saveButton()->isEnabled());
        QCOMPARE(window->document()->renamePose(2, QStringLiteral("open")).isEmpty(), false);
        // Rename by editing the list item, delete "spare", apply "open".
        dock->list()->item(1)->setText(QStringLiteral("wide open"));
        QTRY_COMPARE(QString::fromStdString(window->document()->poseLibrary().at(1).name), QStringLiteral("wide open"));
        dock->list()->item(0)->setText(QStringLiteral("wide open"));  // taken: refused, the old name comes back
        QTRY_COMPARE(dock->list()->item(0)->text(), QStringLiteral("open"));
        QVERIFY(dock->message().contains(QStringLiteral("already exists")));
        dock->list()->setCurrentRow(2);
        QTest::mouseClick(dock->deleteButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 2);
        window->document()->resetWeights();
        dock->list()->setCurrentRow(0);
        QTest::mouseClick(dock->applyButton(), Qt::LeftButton);
        QVERIFY(sameBits(window->document()->weights(), open));

        // Export all: one OBJ per pose, each the pose its weights give (the Edited pose rule).
        const QString folder = dir.filePath(QStringLiteral("exported"));
        QCOMPARE(window->exportPoseLibrary(folder), 2);
        const sdg::Decomposition& d = *window->document()->result()->decomposition;
        const sdg::PoseModel model(d);
        const sdg::Positions exportedWide = sdg::readMeshFile((folder + QStringLiteral("/wide open.obj")).toStdString()).vertices;
        const sdg::Positions exportedOpen = sdg::readMeshFile((folder + QStringLiteral("/open.obj")).toStdString()).vertices;
        QVERIFY((exportedWide - model.pose(wide)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exportedOpen - model.pose(open)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exportedWide - exportedOpen).cwiseAbs().maxCoeff() > 1e-3);  // two different poses

        // Save (File > Save Result writes to the open file), then reopen elsewhere.
        QSignalSpy saved(window.get(), &MainWindow::resultSaved);
        window->saveResult();
        QVERIFY(saved.wait(kLong));
        QVERIFY(!window->document()->isUnsaved());
        QVERIFY(!window->windowTitle().startsWith(QLatin1Char('*')));
        auto other = newWindow();
        QVERIFY(openResult(*other, path));
        const sdg::PoseLibrary& reopened = other->document()->poseLibrary();
        QCOMPARE(reopened.size(), 2);
        QCOMPARE(QString::fromStdString(reopened.at(0).name), QStringLiteral("open"));
        QCOMPARE(QString::fromStdString(reopened.at(1).name), QStringLiteral("wide open"));
        QVERIFY(sameBits(reopened.at(0).weights, open));
        QVERIFY(sameBits(reopened.at(1).weights, wide));
        QTRY_COMPARE(other->poseLibraryDock()->list()->count(), 2);
        QVERIFY(!other->document()->posesUnsaved());
    }

    // The pose library keeps a pose's local edits: saved with the edited pose, marked in the list,
    // applied back bit for bit (after Reset Pose cleared them); a replaced pose takes the new
    // edited pose; the OBJ export of the edited pose has the edits.
    void poseLibraryKeepsLocalEdits() {
        QTemporaryDir dir;
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        window->setViewMode(ViewMode::EditedPose);
        window->setFrame(5);
        window->weightsFromFrameAction()->trigger();
        const sdg::EditedPose edited = withLocalEdit(*window, 100, 0.05);
        QVERIFY(window->document()->setEditedPose(edited));
        const ResultBundle& result = *window->document()->result();

        const QString obj = dir.filePath(QStringLiteral("edited.obj"));
        QVERIFY(window->exportPoseObj(obj));
        const sdg::Positions exported = sdg::readMeshFile(obj.toStdString()).vertices;
        QVERIFY((exported - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exported - result.poses->pose(edited.weights)).cwiseAbs().maxCoeff() > 1e-4);  // the edit is in it

        PoseLibraryDock* dock = window->poseLibraryDock();
        dock->nameEdit()->setText(QStringLiteral("local"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 1);
        QVERIFY(sameBits(window->document()->poseLibrary().at(0).pose(), edited));
        QVERIFY(dock->list()->item(0)->toolTip().contains(QStringLiteral("1 local edit")));
        QVERIFY(!dock->list()->item(0)->icon().isNull());
        QCOMPARE(dock->list()->item(0)->text(), QStringLiteral("local"));  // the name stays editable as it is
        // Export all as OBJ: the pose with its edit.
        const QString folder = dir.filePath(QStringLiteral("library"));
        QCOMPARE(window->exportPoseLibrary(folder), 1);
        const sdg::Positions exportedPose = sdg::readMeshFile((folder + QStringLiteral("/local.obj")).toStdString()).vertices;
        QVERIFY((exportedPose - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-9);

        window->resetPoseAction()->trigger();
        QVERIFY(window->document()->localEdits().empty());
        dock->list()->setCurrentRow(0);
        QTest::mouseClick(dock->applyButton(), Qt::LeftButton);
        QVERIFY(sameBits(window->document()->editedPose(), edited));
        QVERIFY(dock->message().contains(QStringLiteral("1 local edit")));
        QVERIFY((window->scene()->shownPositions() - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-12);
        window->undoAction()->trigger();  // applying is one undo step
        QVERIFY(window->document()->localEdits().empty());
        window->redoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));

        // Replace: the weights changed under the edit; the pose keeps both.
        window->document()->setWeight(0, 0.25);
        dock->nameEdit()->setText(QStringLiteral("local"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(window->document()->poseLibrary().at(0).weights[0], 0.25);
        QVERIFY(sameBits(window->document()->poseLibrary().at(0).pose(), window->document()->editedPose()));
        QCOMPARE(static_cast<int>(window->document()->poseLibrary().at(0).edits.size()), 1);
        // A pose without edits has no marker.
        window->clearLocalEditsAction()->trigger();
        dock->nameEdit()->setText(QStringLiteral("plain"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 2);
        QVERIFY(dock->list()->item(1)->toolTip().isEmpty());
        QVERIFY(dock->list()->item(1)->icon().isNull());
    }

    // The session keeps the edited pose's local edits and the unsaved poses' edits, bit for bit;
    // a version 1 session (before local edits) is still read.
    void sessionKeepsLocalEdits() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("edits.h5"));
        QVERIFY(saveExampleResult(path, 3));
        sdg::EditedPose edited, saved;
        {
            auto crashed = newWindow();
            QVERIFY(openResult(*crashed, path));
            crashed->setViewMode(ViewMode::EditedPose);
            crashed->document()->setWeight(1, 0.5);
            saved = withLocalEdit(*crashed, 50, 0.04);
            QVERIFY(crashed->document()->setEditedPose(saved));
            QVERIFY(crashed->document()->savePose(QStringLiteral("with edit")).isEmpty());
            edited = withLocalEdit(*crashed, 300, -0.03, 0.3);  // two edits
            QVERIFY(crashed->document()->setEditedPose(edited));
            QCOMPARE(static_cast<int>(edited.edits.size()), 2);
            QTRY_VERIFY_WITH_TIMEOUT(keptSession(path) && keptSession(path)->edits.size() == 2, kLong);
        }  // destroyed without a clean close, as by a crash

        auto restoring = newWindow();
        restoring->setRestorePolicy(MainWindow::RestorePolicy::Accept);
        QSignalSpy restored(restoring.get(), &MainWindow::sessionRestored);
        QVERIFY(openResult(*restoring, path));
        QCOMPARE(restored.count(), 1);
        QVERIFY(sameBits(restoring->document()->editedPose(), edited));
        QCOMPARE(restoring->document()->poseLibrary().size(), 1);
        QVERIFY(sameBits(restoring->document()->poseLibrary().at(0).pose(), saved));
        restoring->setViewMode(ViewMode::EditedPose);
        const ResultBundle& result = *restoring->document()->result();
        QVERIFY((restoring->scene()->shownPositions() - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-12);

        // Version 1: no edits; read as the weights alone. A later version is refused.
        const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
        const int vertices = static_cast<int>(result.decomposition->reference.rows());
        const QByteArray v1 = QStringLiteral("{\"format\": \"sparsedg-studio-session\", \"version\": 1, \"result\": \"%1\", "
                                             "\"vertices\": %2, \"weights\": [0.5, -0.25, 0], "
                                             "\"handles\": [{\"vertex\": 3, \"target\": [1, 2, 3]}], "
                                             "\"poses\": [{\"name\": \"old\", \"weights\": [1, 0, 0]}]}")
                                  .arg(clean)
                                  .arg(vertices)
                                  .toUtf8();
        QString problem;
        const auto old = parseSessionFile(v1, path, QStringLiteral("v1.json"), &problem);
        QVERIFY2(old, qPrintable(problem));
        QVERIFY(old->edits.empty());
        QCOMPARE(old->weights[1], -0.25);
        QCOMPARE(static_cast<int>(old->handles.size()), 1);
        QCOMPARE(old->poses.size(), 1);
        QVERIFY(old->poses.at(0).edits.empty());
        QByteArray v3 = v1;
        v3.replace("\"version\": 1", "\"version\": 3");
        QVERIFY(!parseSessionFile(v3, path, QStringLiteral("v3.json"), &problem));
        // A damaged edit is refused with the file named.
        QByteArray bad = v1;
        bad.replace("\"version\": 1", "\"version\": 2");
        bad.replace("\"handles\"", "\"edits\": [{\"centres\": [0], \"radius\": -1, \"change\": [0, 0, 0], \"offsets\": []}], \"handles\"");
        QVERIFY(!parseSessionFile(bad, path, QStringLiteral("bad.json"), &problem));
        QVERIFY(problem.contains(QStringLiteral("bad.json")));
        QVERIFY(problem.contains(QStringLiteral("local edit 0")));
    }

    // A studio process killed during an edit leaves its session; the next start that opens the
    // result offers it, and Restore brings the weights back bit for bit.
    void sessionRestoredAfterKill() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("killed.h5"));
        QVERIFY(saveExampleResult(path, 3));
        const double weights[3] = {0.1234567890123456789, -0.987654321, 1.0 / 3.0};
        QStringList list;
        for (int k = 0; k < 3; ++k) list << QStringLiteral("%1=%2").arg(k).arg(weights[k], 0, 'g', 17);
        Eigen::VectorXd expected(3);
        expected << weights[0], weights[1], weights[2];

        QProcess studioProcess;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("SPARSEDG_STUDIO_SESSION_DIR"), sessions_->path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));  // not the user's settings
        env.insert(QStringLiteral("XDG_DATA_HOME"), dir.filePath(QStringLiteral("data")));
        studioProcess.setProcessEnvironment(env);
        studioProcess.setProcessChannelMode(QProcess::ForwardedChannels);
        studioProcess.start(QStringLiteral(SPARSEDG_STUDIO), {path, QStringLiteral("--set-weights"), list.join(QLatin1Char(','))});
        QVERIFY(studioProcess.waitForStarted(kLong));
        // The session write (within SessionKeeper::kWriteDelayMs of the edit) holds the weights.
        QTRY_VERIFY_WITH_TIMEOUT(keptSession(path) && sameBits(keptSession(path)->weights, expected), kLong);
        studioProcess.kill();  // SIGKILL: no clean close
        QVERIFY(studioProcess.waitForFinished(kLong));
        QCOMPARE(studioProcess.exitStatus(), QProcess::CrashExit);
        QVERIFY(keptSession(path));

        auto window = newWindow();
        QSignalSpy restored(window.get(), &MainWindow::sessionRestored);
        QVERIFY(openResult(*window, path));
        QVERIFY(window->document()->weights().isZero(0.0));  // nothing applied before the answer
        QMessageBox* box = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT((box = window->findChild<QMessageBox*>(QStringLiteral("restoreSessionBox"))), kLong);
        auto* restore = box->findChild<QPushButton*>(QStringLiteral("restoreSessionButton"));
        QVERIFY(restore);
        QTest::mouseClick(restore, Qt::LeftButton);
        QTRY_COMPARE(restored.count(), 1);
        QVERIFY(sameBits(window->document()->weights(), expected));
        // A clean close removes the session.
        window->close();
        QVERIFY(!keptSession(path));
    }

    // Handles and an unsaved pose library are kept too; Discard removes the session; a run
    // that skips the offer (--no-restore) leaves the session untouched.
    void sessionKeepsHandlesAndUnsavedPoses() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("session.h5"));
        QVERIFY(saveExampleResult(path, 3));
        Eigen::VectorXd weights(3), pose(3);
        weights << -0.3, 0.7071067811865476, 1e-17;
        pose << 0.5, std::acos(-1.0) / 4.0, -1.25;
        const std::vector<PinnedHandle> handles = {{17, Eigen::Vector3d(0.1, -2.0 / 3.0, 1e-3)},
                                                   {403, Eigen::Vector3d(std::sqrt(2.0), 0.0, -7.5)}};
        {
            auto crashed = newWindow();
            QVERIFY(openResult(*crashed, path));
            crashed->document()->setWeights(pose);
            QVERIFY(crashed->document()->savePose(QStringLiteral("kept")).isEmpty());
            crashed->document()->setWeights(weights);
            crashed->document()->setHandles(handles);
            QTRY_VERIFY_WITH_TIMEOUT(keptSession(path) && keptSession(path)->handles.size() == 2 &&
                                         sameBits(keptSession(path)->weights, weights),
                                     kLong);
        }  // destroyed without a clean close, as by a crash

        auto restoring = newWindow();
        restoring->setRestorePolicy(MainWindow::RestorePolicy::Accept);  // --restore
        QSignalSpy restored(restoring.get(), &MainWindow::sessionRestored);
        QVERIFY(openResult(*restoring, path));
        QCOMPARE(restored.count(), 1);
        QVERIFY(sameBits(restoring->document()->weights(), weights));
        QCOMPARE(restoring->document()->handles().size(), size_t(2));
        for (size_t h = 0; h < handles.size(); ++h) {
            QCOMPARE(restoring->document()->handles()[h].vertex, handles[h].vertex);
            QVERIFY(restoring->document()->handles()[h].target == handles[h].target);
        }
        QCOMPARE(restoring->document()->poseLibrary().size(), 1);
        QVERIFY(sameBits(restoring->document()->poseLibrary().at(0).weights, pose));
        QVERIFY(restoring->document()->posesUnsaved());  // still not in the file
        QVERIFY(restoring->windowTitle().startsWith(QLatin1Char('*')));
        QVERIFY(sdg::loadDecomposition(path.toStdString()).poses.empty());
        restoring.reset();  // a crash again: the restored session stays

        const QByteArray before = [&] {
            QFile f(sessionFilePath(path));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        QVERIFY(!before.isEmpty());
        {
            auto skipping = newWindow();
            skipping->setRestorePolicy(MainWindow::RestorePolicy::Skip);  // --no-restore
            QVERIFY(openResult(*skipping, path));
            QVERIFY(!skipping->findChild<QMessageBox*>(QStringLiteral("restoreSessionBox")));
            QVERIFY(skipping->document()->weights().isZero(0.0));
            skipping->document()->setWeight(0, 0.5);
            skipping->sessionKeeper()->flush();
            QFile f(sessionFilePath(path));
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), before);
        }

        auto discarding = newWindow();
        QVERIFY(openResult(*discarding, path));
        QMessageBox* box = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT((box = discarding->findChild<QMessageBox*>(QStringLiteral("restoreSessionBox"))), kLong);
        QVERIFY(box->text().contains(QStringLiteral("2 pinned handle")));
        auto* discard = box->findChild<QPushButton*>(QStringLiteral("discardSessionButton"));
        QVERIFY(discard);
        QTest::mouseClick(discard, Qt::LeftButton);
        QTRY_VERIFY(!QFileInfo::exists(sessionFilePath(path)));
        QVERIFY(discarding->document()->weights().isZero(0.0));
        QVERIFY(discarding->document()->handles().empty());
        QVERIFY(discarding->document()->poseLibrary().empty());
    }

    void sliderUpdateRateExample() {
        auto window = decomposedExample(8, 3);
        QVERIFY(window);
        const int paints = window->view()->paintCount();
        const SliderBenchmarkResult r = SliderBenchmark::drag(window.get(), 120);
        qInfo("example (754 vertices): %.1f updates/s, frame mean %.1f ms (p95 %.1f), pose mean %.2f ms", r.updatesPerSecond,
              r.frameMeanMs, r.frameP95Ms, r.poseMeanMs);
        // The rate is a figure, not asserted: the machine's load decides it (it is measured with
        // --benchmark-slider, docs/performance.md). What must hold: the drag drove the document.
        sliderDragReachedDocument(*window, r, 120, paints);
    }

    void sliderUpdateRateIctFacehead() {
        // The studio opens folders of frames: unpack the repository's HDF5 copy into one.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString folder = dir.path();
        const sdg::MeshSequence face = sdg::loadSplocsAnimation(SPARSEDG_DATA_DIR "/ict-facehead/ict-facehead.h5");
        for (int f = 0; f < face.frameCount(); ++f)
            sdg::writeObj(QDir(folder).filePath(QString::fromStdString(sdg::numberedObjName("frame", f, face.frameCount()))).toStdString(),
                          face.frames[f], face.faces);
        auto window = newWindow();
        QVERIFY(openFolder(*window, folder));
        QVERIFY(decompose(*window, 10, 2));
        const int paints = window->view()->paintCount();
        const SliderBenchmarkResult r = SliderBenchmark::drag(window.get(), 150);
        const ResultBundle& result = *window->document()->result();
        qInfo("ict-facehead (%d vertices, %d triangles, K = %d, view %dx%d): %.1f updates/s, slider to repainted view mean %.1f ms "
              "(p95 %.1f), PoseModel::pose mean %.2f ms (p95 %.2f)",
              static_cast<int>(result.decomposition->reference.rows()), static_cast<int>(result.decomposition->faces.rows()),
              result.componentCount(), window->view()->width(), window->view()->height(), r.updatesPerSecond, r.frameMeanMs,
              r.frameP95Ms, r.poseMeanMs, r.poseP95Ms);
        // 30 updates/s is the target; the load of the machine decides the rate, so it is only
        // asserted with SPARSEDG_GUI_REQUIRE_30FPS=1 (on an idle machine), never in CI.
        if (!qEnvironmentVariableIsEmpty("SPARSEDG_GUI_REQUIRE_30FPS"))
            QVERIFY2(r.updatesPerSecond >= 30.0, qPrintable(QStringLiteral("%1 updates/s").arg(r.updatesPerSecond)));
        sliderDragReachedDocument(*window, r, 150, paints);
    }
};

int main(int argc, char** argv) {
    configureOpenGLBeforeApplication();
    configureGuiThreadCompute();
    QApplication app(argc, argv);
    setApplicationIdentity();
    QStandardPaths::setTestModeEnabled(true);
    // QSettings go to a folder of this process's own: the test mode's ~/.qttest is shared by the
    // GUI tests that ctest -j runs at once, and each test's init() clears the settings.
    QTemporaryDir settingsDir;
    if (!settingsDir.isValid()) qFatal("cannot create a temporary folder for the settings");
    for (const QSettings::Format format : {QSettings::NativeFormat, QSettings::IniFormat})
        QSettings::setPath(format, QSettings::UserScope, settingsDir.path());
    StudioGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_studio_gui.moc"
