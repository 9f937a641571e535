// GUI tests of SparseDG Studio: the 3D view and its bar: the mesh, its colourings, playback (app/studio/view).
// They drive the real main window on an X display; run one with `test_view <function>`.
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <cmath>

#include "docks/component_dock.h"
#include "document/document.h"
#include "view/scene_controller.h"
#include "view/vtk_view_widget.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

namespace {

int differingPixels(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return a.width() * a.height();
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if ((a.pixel(x, y) & 0xffffff) != (b.pixel(x, y) & 0xffffff)) ++count;
    return count;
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

}  // namespace

class TestView : public StudioGuiTest {
    Q_OBJECT
private slots:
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

    // The legend and the caption sit beside the mesh: inside the view, apart from each other and
    // from the mesh's screen box, at a wide and at a narrow view; the caption is wrapped to the
    // view's width.
    void legendAndCaptionBesideTheMesh() {
        auto window = decomposedExample(4, 2);
        QVERIFY(window);
        window->componentDock()->selectComponent(0);
        QCOMPARE(window->scene()->mode(), ViewMode::Component);
        for (const QSize& size : {QSize(1280, 800), QSize(900, 700)}) {
            window->resize(size);
            QTest::qWait(100);
            viewImage(*window);
            VtkViewWidget* view = window->view();
            view->resetCamera();
            viewImage(*window);
            const QRect legend = view->legendRect(), caption = view->captionRect();
            QRectF mesh;
            const sdg::Positions shown = window->scene()->shownPositions();
            for (Eigen::Index v = 0; v < shown.rows(); ++v) {
                const QPointF p = view->project(shown.row(v).transpose());
                mesh = mesh.isNull() ? QRectF(p, QSizeF(1, 1)) : mesh.united(QRectF(p, QSizeF(1, 1)));
            }
            qInfo("view %dx%d: legend %d,%d %dx%d, caption %d,%d %dx%d, mesh %.0f,%.0f %.0fx%.0f", view->width(), view->height(),
                  legend.x(), legend.y(), legend.width(), legend.height(), caption.x(), caption.y(), caption.width(), caption.height(),
                  mesh.x(), mesh.y(), mesh.width(), mesh.height());
            QVERIFY(!legend.isEmpty() && !caption.isEmpty());
            QVERIFY(view->rect().contains(legend));
            QVERIFY(view->rect().contains(caption));
            QVERIFY(!legend.intersects(caption));
            QVERIFY(!mesh.intersects(legend));
            QVERIFY(!mesh.intersects(caption));
            QVERIFY(view->rect().contains(mesh.toAlignedRect()));
            // What is drawn there: the colour bar in the legend's rectangle, text in the caption's.
            const QImage image = viewImage(*window);
            QVERIFY(meshPixels(image.copy(legend), view->backgroundColor()) > legend.width() * legend.height() / 10);
            QVERIFY(meshPixels(image.copy(caption), view->backgroundColor()) > 0);
        }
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
            lines.prepend(QStringLiteral("mtllib dressed.mtl"));
            QFile out(QDir(frames).filePath(name));
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(lines.join(QLatin1Char('\n')).toUtf8());
        }
        {  // skin has a diffuse colour, cloth none (it gets the palette's first)
            QFile mtl(QDir(frames).filePath(QStringLiteral("dressed.mtl")));
            QVERIFY(mtl.open(QIODevice::WriteOnly));
            mtl.write("newmtl skin\nKd 0.9 0.6 0.5\n\nnewmtl cloth\nNs 10\n");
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
        // Discrete colours with a categorical legend: its entries are the groups, in order.
        QCOMPARE(window->view()->colourScale(), VtkViewWidget::ColourScale::Categorical);
        QCOMPARE(window->view()->legendEntries(), (QStringList{QStringLiteral("skin"), QStringLiteral("cloth")}));
        QCOMPARE(window->view()->legendColours().size(), 2);
        QCOMPARE(window->view()->legendColours()[0].rgb(), QColor::fromRgbF(0.9f, 0.6f, 0.5f).rgb());  // the Kd
        QVERIFY(window->view()->legendColours()[1] != window->view()->legendColours()[0]);
        QVERIFY(window->view()->caption().contains(QStringLiteral("Kd")));
        QVERIFY(window->view()->legendRect().isValid());
        QVERIFY(decompose(*window, 2, 1));
        window->setViewMode(ViewMode::EditedPose);
        QVERIFY(window->view()->hasScalars());
        window->materialsAction()->trigger();
        QVERIFY(!window->view()->hasScalars());

        // One colouring at a time, the caption naming the one shown: Show what moved before
        // Colour by Material before the selected component's magnitude.
        using Colouring = SceneController::Colouring;
        window->materialsAction()->trigger();
        window->componentDock()->selectComponent(1);
        window->setViewMode(ViewMode::EditedPose);
        QCOMPARE(window->scene()->colouring(), Colouring::Materials);
        QVERIFY(window->view()->caption().contains(QStringLiteral("colour: material groups")));
        QVERIFY(!window->view()->caption().contains(QStringLiteral("of component 1")));
        window->componentDock()->showMotionBox()->setChecked(true);
        QCOMPARE(window->scene()->colouring(), Colouring::Motion);
        QVERIFY(window->view()->caption().contains(QStringLiteral("colour: distance moved")));
        QVERIFY(!window->view()->caption().contains(QStringLiteral("material groups")));
        QCOMPARE(window->view()->caption().count(QStringLiteral("colour:")), 1);
        window->componentDock()->showMotionBox()->setChecked(false);
        window->materialsAction()->trigger();
        QCOMPARE(window->scene()->colouring(), Colouring::Magnitude);
        QVERIFY(window->view()->caption().contains(QStringLiteral("| of component 1")));
        QCOMPARE(window->view()->caption().count(QStringLiteral("colour:")), 1);
    }
};

STUDIO_GUI_TEST_MAIN(TestView)

#include "test_view.moc"
