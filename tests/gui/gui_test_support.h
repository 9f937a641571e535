#pragma once
// What the GUI tests of SparseDG Studio share: the fixture (each test starts with cleared settings
// and a session folder of its own), the helpers that drive the main window (open, decompose,
// evaluate, save, drop, render the view) and the test executables' main(). Each test file covers
// one folder of app/studio; run one test with `test_<folder> <function>`.
#include <Eigen/Core>
#include <QApplication>
#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/edited_pose.h"
#include "sparsedg/fit/local_editor.h"
#include "window/unsaved_work_guard.h"

namespace studio {
class EvaluationWindow;
class MainWindow;
struct ResultBundle;
}  // namespace studio

namespace guitest {

using studio::EvaluationWindow;
using studio::MainWindow;
using studio::ResultBundle;

// The checkout's and the build's paths (defined for gui_test_support.cpp alone: a path of the
// checkout on every test's compile line makes ccache miss from a clone elsewhere).
QString exampleDir();     // resources/example
QString dataDir();        // data/
QString docsDir();        // docs/
QString cliProgram();     // the build's sparsedg
QString studioProgram();  // the build's sparsedg-studio
QString projectVersion();
const QString kExample = exampleDir();
constexpr int kLong = 300000;  // ms: generous limits for a shared, loaded machine

// A shown main window (1200 x 800) that reports errors without dialogs and answers the
// unsaved-work question with Cancel (with a warning: a test that expects it sets its own answer).
std::unique_ptr<MainWindow> newWindow();
// From now on `window`'s unsaved-work question is answered with `answer`; each text asked is
// appended to `asked` (which must outlive the window's questions).
void answerUnsavedWork(MainWindow& window, studio::UnsavedWorkGuard::Answer answer, QStringList* asked);
// Opens a sequence folder in `window` and waits until it is open.
bool openFolder(MainWindow& window, const QString& folder);
// Drags `path` onto the window and drops it, as a file manager does; false if the drag is refused.
bool dropOnWindow(MainWindow& window, const QString& path);
// Decomposes the open sequence through the settings dock and its Decompose button.
bool decompose(MainWindow& window, int components, int iterations, int methodIndex = 0);
// The bundled example open and decomposed in a new window; null if a step fails.
std::unique_ptr<MainWindow> decomposedExample(int components = 4, int iterations = 3);
// Runs the held-out evaluation of the open sequence for the K list `ks` in the evaluation window;
// the window when it succeeded, null otherwise.
EvaluationWindow* evaluate(MainWindow& window, const QString& ks);
// Opens a result file in `window` and waits until it is open.
bool openResult(MainWindow& window, const QString& path);
// Decomposes the example (K components) in a window of its own and saves it to `path`.
bool saveExampleResult(const QString& path, int components);

// Renders the view now and returns its image.
QImage viewImage(MainWindow& window);
// Pixels that differ from the view's background colour.
int meshPixels(const QImage& image, const QColor& background);

// Bit-for-bit equality (undo must restore exactly what was there, -0.0 included).
bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
// Bit-for-bit equality of edited poses (weights, and every edit's numbers).
bool sameBits(const sdg::EditedPose& a, const sdg::EditedPose& b);
double diagonalOf(const sdg::Positions& x);
// The edited pose of `window` with one local edit more: vertex `vertex` moved by `share` of the
// diagonal along x, fitted by the result's LocalEditor as a drag would (falloff `radius`).
sdg::EditedPose withLocalEdit(MainWindow& window, int vertex, double share, double radius = sdg::kDragFalloff);
// The component with the largest support.
int largestSupport(const ResultBundle& result);

// The fixture: every test function starts with cleared settings and a session folder of its own
// (SPARSEDG_STUDIO_SESSION_DIR). Test classes derive from it.
class StudioGuiTest : public QObject {
    Q_OBJECT
protected:
    std::unique_ptr<QTemporaryDir> sessions_;  // this test's session folder (tests run in parallel)

private slots:
    void init();
};

// What a test executable's main() sets up before and after QApplication: OpenGL for VTK, the GUI
// thread's compute, the application's identity, and QSettings in a folder of this process's own.
class GuiTestApplication {
public:
    GuiTestApplication(int& argc, char** argv);

private:
    struct BeforeApplication {
        BeforeApplication();
    } before_;
    QApplication app_;
    QTemporaryDir settingsDir_;
};

}  // namespace guitest

// The main() of a GUI test executable running the test class `TestClass`.
#define STUDIO_GUI_TEST_MAIN(TestClass)                      \
    int main(int argc, char** argv) {                        \
        guitest::GuiTestApplication application(argc, argv); \
        TestClass test;                                      \
        return QTest::qExec(&test, argc, argv);              \
    }
