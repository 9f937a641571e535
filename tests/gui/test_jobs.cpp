// GUI tests of SparseDG Studio: Background jobs: the decomposition and its cancel (app/studio/jobs).
// They drive the real main window on an X display; run one with `test_jobs <function>`.
#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <algorithm>
#include <memory>

#include "docks/component_model.h"
#include "docks/settings_dock.h"
#include "document/document.h"
#include "document/result_bundle.h"
#include "jobs/background_job.h"
#include "jobs/decomposition_job.h"
#include "jobs/job_progress_widget.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

class TestJobs : public StudioGuiTest {
    Q_OBJECT
private slots:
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

    // The settings dock's line under the progress bar follows the run: while decomposing it does
    // not say "No result yet: press Decompose"; after a cancel it says cancelled, after a run done.
    void statusLineFollowsTheRun() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        SettingsDock* settings = window->settingsDock();
        QVERIFY(settings->status().startsWith(QStringLiteral("No result yet")));
        settings->componentsBox()->setValue(40);
        settings->iterationsBox()->setValue(5000);
        QSignalSpy cancelled(window->decompositionJob(), &BackgroundJob::cancelled);
        QTest::mouseClick(settings->decomposeButton(), Qt::LeftButton);
        QVERIFY(window->decompositionJob()->isRunning());
        qInfo("running: %s", qPrintable(settings->status()));
        QVERIFY(!settings->status().contains(QStringLiteral("No result yet")));
        QVERIFY(settings->status().startsWith(QStringLiteral("Decomposing")));

        QTest::mouseClick(settings->progress()->cancelButton(), Qt::LeftButton);
        QVERIFY(cancelled.wait(kLong));
        qInfo("cancelled: %s", qPrintable(settings->status()));
        QVERIFY(settings->status().startsWith(QStringLiteral("Decomposition cancelled")));

        QVERIFY(decompose(*window, 3, 2));
        qInfo("done: %s", qPrintable(settings->status()));
        QVERIFY(settings->status().startsWith(QStringLiteral("Decomposition finished: result up to date")));
        // The result line says whether the training frames were clean or jittered like a capture (issue 31).
        const sdg::NoiseLevel& level = window->document()->result()->decomposition->noiseLevel;
        QVERIFY(level.measured());
        QVERIFY(settings->status().contains(QString::fromStdString(sdg::noiseLevelText(level, true))));
        QVERIFY(settings->status().contains(level.noisy ? QStringLiteral("noisy") : QStringLiteral("clean")));
        // A second run keeps the result and says so while it runs.
        settings->iterationsBox()->setValue(5000);
        QTest::mouseClick(settings->decomposeButton(), Qt::LeftButton);
        QVERIFY(settings->status().startsWith(QStringLiteral("Decomposing")));
        QVERIFY(settings->status().contains(QStringLiteral("kept until it finishes")));
        QTest::mouseClick(settings->progress()->cancelButton(), Qt::LeftButton);
        QVERIFY(cancelled.wait(kLong));
        QVERIFY(settings->status().startsWith(QStringLiteral("Decomposition cancelled; the previous result is kept")));
    }
};

STUDIO_GUI_TEST_MAIN(TestJobs)

#include "test_jobs.moc"
