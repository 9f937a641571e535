// GUI tests of SparseDG Studio: the scripted slider benchmark (app/studio/scripted).
// They drive the real main window on an X display; run one with `test_scripted <function>`.
#include <QDir>
#include <QTemporaryDir>

#include "docks/component_dock.h"
#include "document/document.h"
#include "scripted/slider_benchmark.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/pose/pose_model.h"
#include "view/vtk_view_widget.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

namespace {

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

class TestScripted : public StudioGuiTest {
    Q_OBJECT
private slots:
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
        const sdg::MeshSequence face = sdg::loadSplocsAnimation((dataDir() + QStringLiteral("/ict-facehead/ict-facehead.h5")).toStdString());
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

STUDIO_GUI_TEST_MAIN(TestScripted)

#include "test_scripted.moc"
