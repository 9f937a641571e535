#include "gui_test_support.h"

#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QUrl>
#include <algorithm>
#include <cstring>
#include <memory>

#include "docks/settings_dock.h"
#include "document/document.h"
#include "jobs/background_job.h"
#include "jobs/decomposition_job.h"
#include "sparsedg/fit/local_editor.h"
#include "startup/gui_thread_setup.h"
#include "startup/opengl_setup.h"
#include "startup/startup_options.h"
#include "view/vtk_view_widget.h"
#include "window/evaluation_window.h"
#include "window/main_window.h"

using namespace studio;

namespace guitest {

QString exampleDir() { return QStringLiteral(SPARSEDG_EXAMPLE_DIR); }
QString dataDir() { return QStringLiteral(SPARSEDG_DATA_DIR); }
QString docsDir() { return QStringLiteral(SPARSEDG_DOCS_DIR_FOR_TESTS); }
QString cliProgram() { return QStringLiteral(SPARSEDG_CLI); }
QString studioProgram() { return QStringLiteral(SPARSEDG_STUDIO); }
QString projectVersion() { return QStringLiteral(SPARSEDG_PROJECT_VERSION); }

// Pixels that differ from the view's background colour.
int meshPixels(const QImage& image, const QColor& background) {
    const QRgb bg = background.rgb() & 0xffffff;
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if ((image.pixel(x, y) & 0xffffff) != bg) ++count;
    return count;
}

std::unique_ptr<MainWindow> newWindow() {
    auto window = std::make_unique<MainWindow>();
    window->setErrorDialogsEnabled(false);
    window->unsavedWork()->setQuestion([](const QString&, const QString& text) {
        qWarning("unexpected unsaved-work question, answered Cancel: %s", qPrintable(text));
        return UnsavedWorkGuard::Answer::Cancel;
    });
    window->resize(1200, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) qWarning("window not exposed");
    return window;
}

void answerUnsavedWork(MainWindow& window, UnsavedWorkGuard::Answer answer, QStringList* asked) {
    window.unsavedWork()->setQuestion([answer, asked](const QString&, const QString& text) {
        asked->append(text);
        return answer;
    });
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
bool decompose(MainWindow& window, int components, int iterations, int methodIndex) {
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

std::unique_ptr<MainWindow> decomposedExample(int components, int iterations) {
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
sdg::EditedPose withLocalEdit(MainWindow& window, int vertex, double share, double radius) {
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

int largestSupport(const ResultBundle& result) {
    return static_cast<int>(std::max_element(result.supportShare.begin(), result.supportShare.end()) - result.supportShare.begin());
}

void StudioGuiTest::init() {
    QSettings().clear();
    sessions_ = std::make_unique<QTemporaryDir>();
    qputenv("SPARSEDG_STUDIO_SESSION_DIR", sessions_->path().toUtf8());
}

GuiTestApplication::BeforeApplication::BeforeApplication() {
    configureOpenGLBeforeApplication();
    configureGuiThreadCompute();
}

GuiTestApplication::GuiTestApplication(int& argc, char** argv) : app_(argc, argv) {
    setApplicationIdentity();
    QStandardPaths::setTestModeEnabled(true);
    // QSettings go to a folder of this process's own: the test mode's ~/.qttest is shared by the
    // GUI tests that ctest -j runs at once, and each test's init() clears the settings.
    if (!settingsDir_.isValid()) qFatal("cannot create a temporary folder for the settings");
    for (const QSettings::Format format : {QSettings::NativeFormat, QSettings::IniFormat})
        QSettings::setPath(format, QSettings::UserScope, settingsDir_.path());
}

}  // namespace guitest
