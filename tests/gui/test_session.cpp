// GUI tests of SparseDG Studio: the session file: restore after a kill, what it keeps (app/studio/session).
// They drive the real main window on an X display; run one with `test_session <function>`.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <cmath>
#include <memory>

#include "document/document.h"
#include "session/session_file.h"
#include "session/session_keeper.h"
#include "sparsedg/io/result_file.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

namespace {

// The session kept for `resultPath` (null while there is none).
std::shared_ptr<const SessionState> keptSession(const QString& resultPath) { return readSessionFile(resultPath); }

}  // namespace

class TestSession : public StudioGuiTest {
    Q_OBJECT
private slots:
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
        studioProcess.start(studioProgram(), {path, QStringLiteral("--set-weights"), list.join(QLatin1Char(','))});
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
                                                   {403, Eigen::Vector3d(std::sqrt(2.0), 0.0, -7.5), true}};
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
            QCOMPARE(restoring->document()->handles()[h].pin, handles[h].pin);  // a pin stays a pin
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
};

STUDIO_GUI_TEST_MAIN(TestSession)

#include "test_session.moc"
