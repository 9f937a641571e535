// GUI tests of SparseDG Studio: the 3D view and its bar: the mesh, its colourings, playback (app/studio/view).
// They drive the real main window on an X display; run one with `test_view <function>`.
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QVector3D>
#include <algorithm>
#include <vector>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <cmath>

#include "docks/component_dock.h"
#include "document/document.h"
#include "view/scene_controller.h"
#include "view/view_annotations.h"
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
            // The caption is measured as it is drawn: its text reaches the right quarter of its
            // rectangle (measured at another DPI than the text actor's, it wrapped at three
            // quarters of the view's width and left the rest empty).
            const QRect rightQuarter(caption.x() + 3 * caption.width() / 4, caption.y(), caption.width() / 4, caption.height());
            QVERIFY2(meshPixels(image.copy(rightQuarter), view->backgroundColor()) > 0, "the caption's right quarter is empty");
        }
    }

    // A caption that changes within its three lines leaves the mesh's viewport as it is (the mesh
    // must not jump under a drag's cursor when the caption changes); a longer one takes more room.
    void captionChangesKeepTheMeshViewport() {
        ViewAnnotations annotations;
        annotations.setCaption(QStringLiteral("Edited pose"));
        const std::array<double, 4> one = annotations.layout(900, 700);
        annotations.setCaption(QStringLiteral("Component 3 alone (support 40.0 %)\nat weight 1: moves 20.0 % of the vertices"));
        const std::array<double, 4> two = annotations.layout(900, 700);
        QCOMPARE(two, one);
        QVERIFY(one[3] < 1.0);
        annotations.setCaption(QStringLiteral("a\nb\nc\nd\ne\nf"));
        QVERIFY(annotations.layout(900, 700)[3] < one[3]);
    }

    // The camera fitted on opening stays fitted when the legend takes its column (no Home needed),
    // a camera the user moved stays where it is; the legend's title stands apart from its top label.
    void legendColumnKeepsTheMeshWhole() {
        auto window = decomposedExample(4, 2);
        QVERIFY(window);
        window->resize(1280, 800);
        QTest::qWait(100);
        VtkViewWidget* view = window->view();
        window->setViewMode(ViewMode::Reconstruction);
        viewImage(*window);
        QVERIFY(!view->hasScalars());
        QVERIFY(view->cameraFitted());
        window->componentDock()->selectComponent(0);  // the component view: a legend at the right
        QCOMPARE(window->scene()->mode(), ViewMode::Component);
        QImage image = viewImage(*window);
        const QRect legend = view->legendRect();
        QVERIFY(!legend.isEmpty());
        QRectF mesh;
        const sdg::Positions shown = window->scene()->shownPositions();
        for (Eigen::Index v = 0; v < shown.rows(); ++v) {
            const QPointF p = view->project(shown.row(v).transpose());
            mesh = mesh.isNull() ? QRectF(p, QSizeF(1, 1)) : mesh.united(QRectF(p, QSizeF(1, 1)));
        }
        qInfo("legend %d,%d %dx%d, mesh %.0f,%.0f %.0fx%.0f", legend.x(), legend.y(), legend.width(), legend.height(), mesh.x(), mesh.y(),
              mesh.width(), mesh.height());
        QVERIFY(mesh.right() < legend.left());
        QVERIFY(mesh.left() >= 0);
        QVERIFY(view->rect().contains(mesh.toAlignedRect()));
        // The camera is the one Home gives for this narrower viewport (its distance depends on the
        // viewport's aspect when it is taller than wide, as here).
        double fitted[3], home[3];
        view->renderer()->GetActiveCamera()->GetPosition(fitted);
        view->resetCamera();
        viewImage(*window);
        view->renderer()->GetActiveCamera()->GetPosition(home);
        for (int k = 0; k < 3; ++k) QVERIFY2(std::abs(fitted[k] - home[k]) <= 1e-9 * (1 + std::abs(home[k])), qPrintable(QString::number(fitted[k] - home[k])));
        // The fit holds every frame (the animation plays inside the view): each frame's
        // vertices project left of the legend and inside the view.
        const std::vector<sdg::Positions>& frames = window->document()->result()->reconstruction;
        for (size_t f = 0; f < frames.size(); ++f)
            for (Eigen::Index v = 0; v < frames[f].rows(); ++v) {
                const QPointF p = view->project(frames[f].row(v).transpose());
                if (p.x() < 0 || p.x() >= legend.left() || p.y() < 0 || p.y() >= view->height())
                    QFAIL(qPrintable(QStringLiteral("frame %1, vertex %2 at %3, %4: outside the mesh's part of the view").arg(f).arg(v).arg(p.x()).arg(p.y())));
            }

        // The title's last line, a gap of at least 5 blank rows, then the top label (at the bar's top).
        const QImage column = image.copy(QRect(legend.topLeft() * image.devicePixelRatio(), legend.size() * image.devicePixelRatio()));
        int barTop = -1;
        for (int y = 0; y < column.height() && barTop < 0; ++y) {
            int blue = 0;
            for (int x = 0; x < column.width(); ++x) {
                const QColor c = column.pixelColor(x, y);
                if (c.blue() - c.red() > 60) ++blue;
            }
            if (blue >= 5) barTop = y;
        }
        QVERIFY(barTop > 0);
        std::vector<bool> text(static_cast<size_t>(barTop), false);
        for (int y = 0; y < barTop; ++y)
            for (int x = 0; x < column.width(); ++x)
                if (std::max({column.pixelColor(x, y).red(), column.pixelColor(x, y).green(), column.pixelColor(x, y).blue()}) < 140) text[static_cast<size_t>(y)] = true;
        // Blocks of text rows, bottom up: the label's (touching the bar's top), then the title's.
        int y = barTop - 1;
        while (y >= 0 && !text[static_cast<size_t>(y)]) --y;
        while (y >= 0 && text[static_cast<size_t>(y)]) --y;  // the top label
        const int labelTop = y + 1;
        while (y >= 0 && !text[static_cast<size_t>(y)]) --y;
        QVERIFY2(y >= 0, "no title above the top label");
        qInfo("title ends at row %d, the top label starts at row %d, the bar at %d", y, labelTop, barTop);
        QVERIFY(labelTop - y - 1 >= 5);

        // The user's camera is kept: a drag in the view, then the legend goes away.
        const QPoint centre = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, centre);
        QTest::mouseMove(view, centre + QPoint(60, 10));
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, centre + QPoint(60, 10));
        QVERIFY(!view->cameraFitted());
        double before[3], after[3];
        view->renderer()->GetActiveCamera()->GetPosition(before);
        window->setViewMode(ViewMode::Reconstruction);
        viewImage(*window);
        QVERIFY(!view->hasScalars());
        view->renderer()->GetActiveCamera()->GetPosition(after);
        QCOMPARE(QVector3D(float(after[0]), float(after[1]), float(after[2])), QVector3D(float(before[0]), float(before[1]), float(before[2])));
        view->resetCamera();
        QVERIFY(view->cameraFitted());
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

    // A textured quad made here: two frames of a square with vt corners, an .mtl whose map_Kd
    // is a red and blue checker written with QImage. Shown textured, the view has both colours
    // where the mesh is; Show Texture off, or any colouring, shows neither. A missing and an
    // unreadable image: the status bar names the file, the mesh is shown untextured.
    void textureShowsOnTheMesh() {
        QTemporaryDir dir;
        const QColor red(220, 30, 30), blue(30, 60, 220);
        const auto writeQuad = [&](const QString& folder, const QString& image) {
            QVERIFY(QDir().mkpath(folder));
            for (int f = 0; f < 2; ++f) {
                QFile obj(QDir(folder).filePath(QStringLiteral("frame_%1.obj").arg(f)));
                QVERIFY(obj.open(QIODevice::WriteOnly));
                const QByteArray lift = QByteArray::number(0.05 * f);
                obj.write("mtllib quad.mtl\no Quad\nv -1 -1 0\nv 1 -1 0\nv 1 1 " + lift + "\nv -1 1 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl checker\nf 1/1 2/2 3/3 4/4\n");
            }
            QFile mtl(QDir(folder).filePath(QStringLiteral("quad.mtl")));
            QVERIFY(mtl.open(QIODevice::WriteOnly));
            mtl.write("newmtl checker\nKd 1 1 1\nmap_Kd " + image.toUtf8() + "\n");
        };
        const QString textured = dir.filePath(QStringLiteral("textured"));
        writeQuad(textured, QStringLiteral("checker.png"));
        QImage checker(64, 64, QImage::Format_RGB32);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) checker.setPixelColor(x, y, ((x / 16) + (y / 16)) % 2 ? red : blue);
        QVERIFY(checker.save(QDir(textured).filePath(QStringLiteral("checker.png"))));
        // Pixels of one of the two colours, lit: its strong channel well above the others.
        const auto count = [](const QImage& image, bool wantRed) {
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    if (wantRed ? c.red() > 3 * c.blue() + 20 && c.red() > 3 * c.green() : c.blue() > 3 * c.red() + 20 && c.blue() > 2 * c.green())
                        ++n;
                }
            return n;
        };

        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        QVERIFY(!window->textureAction()->isEnabled());  // the example has no texture
        QVERIFY(openFolder(*window, textured));
        QTRY_VERIFY(window->textureAction()->isEnabled());  // the images are read in a worker
        QVERIFY(window->textureAction()->isChecked());  // on by default
        QVERIFY(window->view()->textureShown());
        QVERIFY(window->view()->caption().contains(QStringLiteral("colour: the texture image")));
        QImage image = viewImage(*window);
        const int mesh = meshPixels(image, window->view()->backgroundColor());
        QVERIFY2(count(image, true) > mesh / 8, qPrintable(QStringLiteral("red %1 of %2").arg(count(image, true)).arg(mesh)));
        QVERIFY2(count(image, false) > mesh / 8, qPrintable(QStringLiteral("blue %1 of %2").arg(count(image, false)).arg(mesh)));
        // Both colours lie inside the mesh's screen box (the quad's projected corners).
        const QPointF a = window->view()->project(Eigen::Vector3d(-1, -1, 0)), b = window->view()->project(Eigen::Vector3d(1, 1, 0));
        const QRect quad = QRectF(a, b).normalized().toAlignedRect().adjusted(-2, -2, 2, 2);
        const QRect inPixels(quad.topLeft() * image.devicePixelRatio(), quad.size() * image.devicePixelRatio());
        QCOMPARE(count(image, true), count(image.copy(inPixels), true));
        // The drag tool still picks the textured mesh.
        QVERIFY(window->view()->pickVertex(window->view()->project(Eigen::Vector3d(0.9, 0.9, 0))) == 2);

        window->textureAction()->trigger();
        QVERIFY(!window->view()->textureShown());
        image = viewImage(*window);
        QCOMPARE(count(image, true), 0);
        QCOMPARE(count(image, false), 0);
        QVERIFY(meshPixels(image, window->view()->backgroundColor()) > mesh / 2);  // the grey mesh
        window->textureAction()->trigger();
        QVERIFY(window->view()->textureShown());
        // A colouring takes precedence, and the caption says the texture is hidden.
        window->materialsAction()->trigger();
        QVERIFY(window->view()->hasScalars());
        QVERIFY(!window->view()->textureShown());
        QVERIFY(window->view()->caption().contains(QStringLiteral("(the texture hidden)")));
        QCOMPARE(count(viewImage(*window), true), 0);
        window->materialsAction()->trigger();
        QVERIFY(window->view()->textureShown());

        // A missing image and an unreadable one: named in the status bar, the mesh untextured.
        for (const QString& name : {QStringLiteral("missing.png"), QStringLiteral("broken.png")}) {
            const QString folder = dir.filePath(name.section(QLatin1Char('.'), 0, 0));
            writeQuad(folder, name);
            if (name == QStringLiteral("broken.png")) {
                QFile broken(QDir(folder).filePath(name));
                QVERIFY(broken.open(QIODevice::WriteOnly));
                broken.write("\x89PNG not really");
            }
            QVERIFY(openFolder(*window, folder));
            QTRY_VERIFY2(window->statusBar()->currentMessage().contains(name), qPrintable(window->statusBar()->currentMessage()));
            QVERIFY(!window->textureAction()->isEnabled());
            QVERIFY(!window->view()->textureShown());
            QVERIFY(window->view()->hasMesh());
            QVERIFY(meshPixels(viewImage(*window), window->view()->backgroundColor()) > mesh / 2);
        }
    }
};

STUDIO_GUI_TEST_MAIN(TestView)

#include "test_view.moc"
