// GUI tests of SparseDG Studio: the document and its file jobs: open, save, out of date, errors, exports (app/studio/document).
// They drive the real main window on an X display; run one with `test_document <function>`.
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <cmath>

#include "docks/component_model.h"
#include "docks/settings_dock.h"
#include "docks/timeline_dock.h"
#include "document/document.h"
#include "document/file_controller.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/obj_file.h"
#include "window/evaluation_window.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

class TestDocument : public StudioGuiTest {
    Q_OBJECT
private slots:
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
            cli.start(cliProgram(), {QStringLiteral("export"), result, QStringLiteral("-o"),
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
            cli.start(cliProgram(), arguments);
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
            cli.start(cliProgram(), {QStringLiteral("export"), result, QStringLiteral("-o"),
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
        const QString file = dataDir() + QStringLiteral("/splocs-cyl5k/reference-tool-files/animation_input.h5");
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
};

STUDIO_GUI_TEST_MAIN(TestDocument)

#include "test_document.moc"
