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
#include <QImage>
#include <QLineEdit>
#include <QLineSeries>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QChart>
#include <QChartView>
#include <memory>
#include <vtkRenderer.h>
#include <vtkCamera.h>

#include "background_job.h"
#include "compare_window.h"
#include "component_dock.h"
#include "component_model.h"
#include "decomposition_job.h"
#include "document.h"
#include "evaluation_window.h"
#include "file_controller.h"
#include "job_progress_widget.h"
#include "main_window.h"
#include "gui_thread_setup.h"
#include "opengl_setup.h"
#include "sequence_folder_dialog.h"
#include "settings_dock.h"
#include "slider_benchmark.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/model/pose_model.h"
#include "startup_options.h"
#include "timeline_dock.h"
#include "vtk_view_widget.h"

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

}  // namespace

class StudioGuiTest : public QObject {
    Q_OBJECT
private slots:
    void init() { QSettings().clear(); }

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
        const int k = largestSupport(result);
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
        window->showEvaluationWindow();
        EvaluationWindow* evaluation = window->evaluationWindow();
        QVERIFY(evaluation);
        evaluation->componentList()->setText(QStringLiteral("2, 3"));
        QSignalSpy done(evaluation->job(), &BackgroundJob::succeeded);
        evaluation->run();
        QVERIFY(done.wait(kLong));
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
