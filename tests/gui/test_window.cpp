// GUI tests of SparseDG Studio: Main window: opening, the Decompose action, errors, drag and drop, settings, the compare and evaluation windows, the file dialogs (app/studio/window).
// They drive the real main window on an X display; run one with `test_window <function>`.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFileSystemModel>
#include <QImage>
#include <QGuiApplication>
#include <QMenu>
#include <QProcess>
#include <QScreen>
#include <QStatusBar>
#include <QTableView>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QToolTip>
#include <QTextBrowser>
#include <QTextDocument>
#include <QMenuBar>
#include <QUrl>
#include <functional>
#include <memory>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "docks/component_model.h"
#include "docks/settings_dock.h"
#include "document/document.h"
#include "jobs/background_job.h"
#include "jobs/decomposition_job.h"
#include "view/vtk_view_widget.h"
#include "docks/component_dock.h"
#include "docks/timeline_dock.h"
#include "window/compare_window.h"
#include "window/evaluation_window.h"
#include "window/file_actions.h"
#include "window/help_menu.h"
#include "window/shortcut_table.h"
#include "window/main_window.h"
#include "window/sequence_folder_dialog.h"
#include "window/tooltip_wrapper.h"
#include "window/unsaved_work_guard.h"
#include "editing/pinned_handle.h"
#include "sparsedg/io/result_file.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

namespace {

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

// A folder of the example's first two frames: the example's mesh, but a result of the example
// (40 frames) does not fit it, so opening it replaces the result.
QString twoFrameFolder(const QTemporaryDir& dir) {
    const QString folder = dir.filePath(QStringLiteral("two-frames"));
    QDir().mkpath(folder);
    const QStringList frames = QDir(kExample).entryList({QStringLiteral("*.obj")}, QDir::Files, QDir::Name);
    for (int i = 0; i < 2; ++i) QFile::copy(QDir(kExample).filePath(frames[i]), QDir(folder).filePath(frames[i]));
    return folder;
}

bool starred(const MainWindow& window) { return window.windowTitle().startsWith(QLatin1Char('*')); }

// On a screen of the size in SPARSEDG_GUI_SMALL_SCREEN ("1280x800"): a first start with fresh
// settings shows the window inside the screen's available geometry, the status bar and the
// timeline in it, and at least 6 rows of the Components table (K = 8) fully in its viewport.
void checkFirstStartFits() {
    const QStringList size = qEnvironmentVariable("SPARSEDG_GUI_SMALL_SCREEN").split(QLatin1Char('x'));
    const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
    QCOMPARE(screen.size(), QSize(size.value(0).toInt(), size.value(1).toInt()));
    MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openFolder(window, kExample));
    QVERIFY(decompose(window, 8, 2));
    QTest::qWait(200);
    const auto onScreen = [&screen](const QWidget* w) {
        const QRect r(w->mapToGlobal(QPoint(0, 0)), w->size());
        qInfo("%s: %d,%d %dx%d on a screen of %dx%d", qPrintable(w->objectName()), r.x(), r.y(), r.width(), r.height(),
              screen.width(), screen.height());
        return w->isVisible() && screen.contains(r);
    };
    QVERIFY(onScreen(&window));
    QVERIFY(onScreen(window.statusBar()));
    // The status bar is one line of text (and its frame), not two (it was 47 px: the file
    // progress's two rows, text above the bar, had made it that high).
    const int line = window.statusBar()->fontMetrics().height();
    qInfo("status bar %d px high, a line of its font %d px", window.statusBar()->height(), line);
    QVERIFY(window.statusBar()->height() < 2 * line);
    QVERIFY(onScreen(window.timelineDock()));
    QVERIFY(onScreen(window.componentDock()));
    QTableView* table = window.componentDock()->table();
    int rows = 0;
    for (int r = 0; r < table->model()->rowCount(); ++r)
        if (table->viewport()->rect().contains(table->visualRect(table->model()->index(r, 0)))) ++rows;
    qInfo("%d component rows shown whole", rows);
    QVERIFY(rows >= 6);
}

}  // namespace

class TestWindow : public StudioGuiTest {
    Q_OBJECT
private slots:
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

    // The unsaved-work rule, pose library: with a saved result and an unsaved pose ("*" title), a
    // drop, Open Recent and New ask; Cancel keeps the result, the library and the "*"; Discard goes
    // on (the other folder replaces the result). Without unsaved work nothing asks.
    void openWithUnsavedPosesAsksAndCancelKeepsThem() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("poses.h5"));
        QVERIFY(saveExampleResult(path, 3));
        const QString other = twoFrameFolder(dir);
        QStringList asked;
        auto window = newWindow();
        QVERIFY(openResult(*window, path));
        QVERIFY(!starred(*window));
        QVERIFY(window->document()->savePose(QStringLiteral("kept")).isEmpty());
        QVERIFY(starred(*window));
        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Cancel, &asked);
        const auto result = window->document()->result();
        QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);

        QVERIFY(dropOnWindow(*window, other));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked[0].contains(QStringLiteral("pose library")), qPrintable(asked[0]));
        window->fileActions()->addRecentFile(other);
        QMenu* recent = window->fileActions()->recentMenu();
        QVERIFY(recent && !recent->actions().isEmpty());
        recent->actions().first()->trigger();
        QCOMPARE(asked.size(), 2);
        window->fileActions()->newAction()->trigger();
        QCOMPARE(asked.size(), 3);
        QTest::qWait(300);
        QCOMPARE(opened.count(), 0);
        QVERIFY(!window->fileJob()->isRunning());
        QCOMPARE(window->document()->result(), result);
        QCOMPARE(window->document()->poseLibrary().size(), 1);
        QVERIFY(window->document()->posesUnsaved());
        QVERIFY(starred(*window));

        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Discard, &asked);
        QVERIFY(dropOnWindow(*window, other));
        QVERIFY(opened.wait(kLong));
        QCOMPARE(asked.size(), 4);
        QVERIFY(!window->document()->hasResult());
        QVERIFY(!starred(*window));
        window->fileActions()->newAction()->trigger();  // nothing unsaved: no question
        QCOMPARE(asked.size(), 4);
        QVERIFY(!window->document()->hasSequence());
    }

    // Local edits and handles are unsaved work too (the result file has no place for them): the
    // title has "*", a drop asks and Cancel keeps them bit for bit; Save keeps the edited pose in
    // the pose library, saves the result file, then opens the other folder.
    void openWithLocalEditsAsksAndSaveKeepsThem() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("edits.h5"));
        QVERIFY(saveExampleResult(path, 3));
        const QString other = twoFrameFolder(dir);
        QStringList asked;
        auto window = newWindow();
        QVERIFY(openResult(*window, path));
        QVERIFY(!starred(*window));
        const sdg::EditedPose edited = withLocalEdit(*window, 100, 0.02);
        QVERIFY(window->document()->setEditedPose(edited));
        QVERIFY(starred(*window));
        window->document()->setHandles({PinnedHandle{100, Eigen::Vector3d(0.1, 0.2, 0.3)}});
        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Cancel, &asked);
        QSignalSpy opened(window.get(), &MainWindow::sequenceOpened);
        QVERIFY(dropOnWindow(*window, other));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked[0].contains(QStringLiteral("1 local edit")) && asked[0].contains(QStringLiteral("1 handle")),
                 qPrintable(asked[0]));
        QTest::qWait(300);
        QCOMPARE(opened.count(), 0);
        QVERIFY(sameBits(window->document()->editedPose(), edited));
        QCOMPARE(static_cast<int>(window->document()->handles().size()), 1);
        QVERIFY(starred(*window));

        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Save, &asked);
        QSignalSpy saved(window.get(), &MainWindow::resultSaved);
        QVERIFY(dropOnWindow(*window, other));
        QVERIFY(opened.wait(kLong));
        QCOMPARE(saved.count(), 1);
        const sdg::Decomposition file = sdg::loadDecomposition(path.toStdString());
        QCOMPARE(file.poses.size(), 1);
        QCOMPARE(QString::fromStdString(file.poses.at(0).name), window->unsavedWork()->editedPoseName());
        QVERIFY(sameBits(file.poses.at(0).pose(), edited));
    }

    // Quit with a "*" title (a new result, no poses) asks; Cancel keeps the window open with its
    // result, Discard closes it.
    void quitWithUnsavedWorkAsks() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        QVERIFY(starred(*window));
        QVERIFY(window->document()->poseLibrary().empty());
        QStringList asked;
        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Cancel, &asked);
        window->close();
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked[0].contains(QStringLiteral("not saved")), qPrintable(asked[0]));
        QTest::qWait(100);
        QVERIFY(window->isVisible());
        QVERIFY(window->document()->hasResult());
        answerUnsavedWork(*window, UnsavedWorkGuard::Answer::Discard, &asked);
        window->close();
        QCOMPARE(asked.size(), 2);
        QTRY_VERIFY(!window->isVisible());
    }

    // Undo and redo reach the window from a dock's spin box: with focus in K (clicked, as a user
    // does), Ctrl+Z undoes the last weight change and Ctrl+Shift+Z redoes it; Space plays.
    void undoFromSpinBoxUndoesTheLastWeightChange() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
        window->document()->setWeight(1, 0.5);
        QVERIFY(window->undoAction()->isEnabled());
        QSpinBox* k = window->settingsDock()->componentsBox();
        QTest::mouseClick(k, Qt::LeftButton, {}, QPoint(8, k->height() / 2));
        QTRY_VERIFY(k->hasFocus());
        const int kBefore = k->value();
        QTest::keyClick(k, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window->document()->weights()[1], 0.0);
        QTest::keyClick(k, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(window->document()->weights()[1], 0.5);
        QCOMPARE(k->value(), kBefore);
        QVERIFY(k->hasFocus());
        // The weight's own spin box too (Ctrl+Z there is the window's, not the text's).
        QDoubleSpinBox* weight = window->componentDock()->weightSpin();
        window->componentDock()->selectComponent(1);
        QTRY_VERIFY(weight->isEnabled());
        weight->setFocus();
        QTRY_VERIFY(weight->hasFocus());
        QTest::keyClick(weight, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window->document()->weights()[1], 0.0);
        QVERIFY(!window->isPlaying());
        QTest::keyClick(k, Qt::Key_Space);
        QTRY_VERIFY(window->isPlaying());
    }

    // A first start on a 1280 x 800 and a 1366 x 768 screen fits (checkFirstStartFits): the test
    // runs itself again on an Xvfb of each size.
    void firstStartFitsSmallScreens() {
        if (qEnvironmentVariableIsSet("SPARSEDG_GUI_SMALL_SCREEN")) {
            checkFirstStartFits();
            return;
        }
        for (const QString& size : {QStringLiteral("1280x800"), QStringLiteral("1366x768")}) {
            QProcess child;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("SPARSEDG_GUI_SMALL_SCREEN"), size);
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
            child.setProcessEnvironment(env);
            child.setProcessChannelMode(QProcess::MergedChannels);
            child.start(QStringLiteral("xvfb-run"), {QStringLiteral("-a"), QStringLiteral("-s"), QStringLiteral("-screen 0 %1x24").arg(size),
                                                     QCoreApplication::applicationFilePath(), QStringLiteral("firstStartFitsSmallScreens")});
            QVERIFY(child.waitForFinished(kLong));
            const QString output = QString::fromLocal8Bit(child.readAll());
            qInfo("%s: %s", qPrintable(size), qPrintable(output.right(1500)));
            QVERIFY2(child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0, qPrintable(size));
        }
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

    // Every tooltip the window shows (widgets, toolbar buttons, the component table's cells) comes
    // in lines of at most kToolTipLineLength characters (a longer word alone on its line).
    void tooltipsAreWrapped() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        int shown = 0, wrapped = 0;
        const auto check = [&](QWidget* widget, const QPoint& at, const QString& tip) {
            QToolTip::hideText();
            QHelpEvent help(QEvent::ToolTip, at, widget->mapToGlobal(at));
            QApplication::sendEvent(widget, &help);
            const QString text = QToolTip::text();
            QVERIFY2(text.simplified() == tip.simplified(), qPrintable(widget->objectName() + QStringLiteral(": ") + text));
            for (const QString& line : text.split(QLatin1Char('\n')))
                QVERIFY2(line.size() <= kToolTipLineLength || !line.contains(QLatin1Char(' ')), qPrintable(line));
            ++shown;
            if (text.contains(QLatin1Char('\n'))) ++wrapped;
        };
        for (QWidget* widget : window->findChildren<QWidget*>()) {
            const QString tip = widget->toolTip();
            if (tip.isEmpty() || Qt::mightBeRichText(tip)) continue;
            check(widget, widget->rect().center(), tip);
            if (QTest::currentTestFailed()) return;
        }
        auto* table = window->componentDock()->findChild<QTableView*>();
        QVERIFY(table);
        for (int c = 0; c < table->model()->columnCount(); ++c) {
            const QModelIndex index = table->model()->index(0, c);
            const QString tip = index.data(Qt::ToolTipRole).toString();
            if (tip.isEmpty()) continue;
            check(table->viewport(), table->visualRect(index).center(), tip);
            if (QTest::currentTestFailed()) return;
        }
        qInfo("%d tooltips shown, %d of them wrapped", shown, wrapped);
        QVERIFY(shown >= 20);
        QVERIFY(wrapped >= 5);  // the long ones (Drag tool, settings) are wrapped, not one line
        QToolTip::hideText();
    }

    // Help > Keyboard Shortcuts lists every action of the window that has a shortcut, with it (the
    // recent files' actions as their menu's one row).
    void helpShortcutsListEveryAction() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));  // a recent file: the Open Recent menu has an action
        QMenu* help = nullptr;
        for (QAction* a : window->menuBar()->actions())
            if (a->menu() && a->text() == QStringLiteral("&Help")) help = a->menu();
        QVERIFY(help);
        QVERIFY(help->actions().contains(window->helpMenu()->shortcutsAction()));
        window->helpMenu()->shortcutsAction()->trigger();
        QDialog* dialog = window->helpMenu()->shortcutsDialog();
        QVERIFY(dialog && dialog->isVisible() && !dialog->isModal());
        auto* table = dialog->findChild<QTableWidget*>(QStringLiteral("shortcutTable"));
        QVERIFY(table);
        QStringList rows;
        for (int r = 0; r < table->rowCount(); ++r)
            rows << table->item(r, 1)->text() + QStringLiteral(" = ") + table->item(r, 2)->text();
        int checked = 0;
        for (QAction* action : window->findChildren<QAction*>()) {
            if (action->shortcuts().isEmpty()) continue;
            QStringList keys;
            for (const QKeySequence& k : action->shortcuts()) keys << k.toString(QKeySequence::PortableText);
            QString expected = action->text().remove(QLatin1Char('&')) + QStringLiteral(" = ") + keys.join(QStringLiteral(", "));
            for (QObject* o : action->associatedObjects()) {
                auto* menu = qobject_cast<QMenu*>(o);
                const QString summary = menu ? menu->menuAction()->property(kShortcutSummary).toString() : QString();
                if (!summary.isEmpty()) {
                    expected = menu->title().remove(QLatin1Char('&')) + QStringLiteral(" = ") + summary;
                    QVERIFY(summary.contains(keys.value(0).right(1)));  // Alt+Shift+1 in "Alt+Shift+1..8"
                }
            }
            QVERIFY2(rows.contains(expected), qPrintable(expected + QStringLiteral(" not in:\n") + rows.join(QLatin1Char('\n'))));
            ++checked;
        }
        qInfo("%d actions with shortcuts, %lld rows", checked, static_cast<long long>(rows.size()));
        QVERIFY(checked >= 25);
        dialog->close();
    }

    // docs/studio.md holds the table Help > Keyboard Shortcuts shows (made from the same menus).
    void shortcutTableInDocsIsCurrent() {
        auto window = newWindow();
        const QString markdown = shortcutMarkdown(shortcutRows(window->menuBar()));
        QFile doc(docsDir() + QStringLiteral("/studio.md"));
        QVERIFY(doc.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(doc.readAll());
        if (!text.contains(markdown)) {  // the table to paste, whole (a failure message is cut short)
            QFile out(QDir::temp().filePath(QStringLiteral("studio-shortcuts.md")));
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(markdown.toUtf8());
            QFAIL(qPrintable(QStringLiteral("docs/studio.md should hold the table in ") + out.fileName()));
        }
    }

    // Help > User Guide and Documentation Folder open docs/studio.md and docs/ (the opener is the
    // test's); About names the version, the libraries and every bundled data set's licence.
    void helpDocumentationAndAbout() {
        auto window = newWindow();
        QList<QUrl> opened;
        window->helpMenu()->setUrlOpener([&opened](const QUrl& url) {
            opened << url;
            return true;
        });
        window->helpMenu()->guideAction()->trigger();
        window->helpMenu()->docsFolderAction()->trigger();
        QCOMPARE(opened.size(), 2);
        const QString docs = QFileInfo(docsDir()).canonicalFilePath();
        QCOMPARE(QFileInfo(opened[0].toLocalFile()).canonicalFilePath(), QDir(docs).filePath(QStringLiteral("studio.md")));
        QCOMPARE(QFileInfo(opened[1].toLocalFile()).canonicalFilePath(), docs);

        window->helpMenu()->aboutAction()->trigger();
        QDialog* about = window->helpMenu()->aboutDialog();
        QVERIFY(about && about->isVisible() && !about->isModal());
        const QString text = about->findChild<QTextBrowser*>(QStringLiteral("aboutText"))->toPlainText();
        QVERIFY(text.contains(QStringLiteral("SparseDG Studio ") + projectVersion()));
        for (const char* library : {"Qt ", "VTK ", "Eigen ", "OpenMesh", "HDF5", "Assimp", "tinygltf"})
            QVERIFY2(text.contains(QLatin1String(library)), library);
        QVERIFY(text.contains(QStringLiteral("resources/example")));
        const QDir data(dataDir());
        int sets = 0;
        for (const QString& folder : data.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            if (!QFileInfo(data.filePath(folder + QStringLiteral("/SOURCE.md"))).isFile()) continue;
            QVERIFY2(text.contains(QStringLiteral("data/") + folder + QLatin1Char(':')), qPrintable(folder));
            ++sets;
        }
        QVERIFY(sets >= 8);
        about->close();
    }
};

STUDIO_GUI_TEST_MAIN(TestWindow)

#include "test_window.moc"
