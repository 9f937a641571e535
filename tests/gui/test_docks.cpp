// GUI tests of SparseDG Studio: the docks: components, settings, timeline, pose library (app/studio/docks).
// They drive the real main window on an X display; run one with `test_docks <function>`.
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QWheelEvent>
#include <cmath>

#include "docks/component_dock.h"
#include "docks/component_model.h"
#include "docks/pose_library_dock.h"
#include "docks/settings_dock.h"
#include "docks/timeline_dock.h"
#include "document/document.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/pose/pose_model.h"
#include "window/main_window.h"

#include "gui_test_support.h"

using namespace studio;
using namespace guitest;

class TestDocks : public StudioGuiTest {
    Q_OBJECT
private slots:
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

    // "lambda from: chosen by validation" greys the lambda box, the decomposition tries every
    // candidate, the result line says what was chosen, and the result is up to date afterwards
    // (its lambda is the chosen one, the dock's is ignored).
    void lambdaChosenByValidationIsReportedAndUpToDate() {
        auto window = newWindow();
        QVERIFY(openFolder(*window, kExample));
        SettingsDock* dock = window->settingsDock();
        auto* choice = dock->findChild<QComboBox*>(QStringLiteral("lambdaChoiceBox"));
        auto* lambda = dock->findChild<QDoubleSpinBox*>(QStringLiteral("lambdaBox"));
        QVERIFY(choice && lambda);
        QVERIFY(lambda->isEnabled());
        choice->setCurrentIndex(choice->findData(QStringLiteral("validation")));
        QVERIFY(!lambda->isEnabled());
        QVERIFY(decompose(*window, 3, 3));
        const sdg::Decomposition& d = *window->document()->result()->decomposition;
        QCOMPARE(static_cast<int>(d.lambdaChoice.candidates.size()), 5);
        QCOMPARE(d.settings.solver.lambda, d.lambdaChoice.chosenLambda());
        QVERIFY(!window->document()->isOutOfDate());
        QVERIFY(dock->status().contains(QStringLiteral("up to date")));
        QVERIFY2(dock->status().contains(QStringLiteral("chosen by validation")), qPrintable(dock->status()));
        choice->setCurrentIndex(choice->findData(QStringLiteral("fixed")));
        QVERIFY(lambda->isEnabled());
        QVERIFY(window->document()->isOutOfDate());  // now the dock asks for lambda as given
    }

    // The mouse wheel over a spin box the user has not clicked scrolls the dock and leaves the
    // setting; once the box has focus the wheel changes it (what a user means by clicking it).
    void wheelOverUnfocusedSpinBoxScrollsDock() {
        auto window = newWindow();
        window->resize(1280, 700);
        QVERIFY(openFolder(*window, kExample));
        SettingsDock* dock = window->settingsDock();
        auto* area = dock->findChild<QScrollArea*>(QStringLiteral("settingsScrollArea"));
        QVERIFY(area);
        QTRY_VERIFY(area->verticalScrollBar()->maximum() > 0);  // the settings are taller than the dock
        // The Decompose button is outside the scrolled part: always visible.
        QVERIFY(!area->widget()->isAncestorOf(dock->decomposeButton()));
        QVERIFY(dock->decomposeButton()->isVisible());
        auto* spin = dock->findChild<QSpinBox*>(QStringLiteral("admmIterationsBox"));
        QVERIFY(spin);
        area->ensureWidgetVisible(spin);
        area->verticalScrollBar()->setValue(0);
        const int value = spin->value();
        const auto wheel = [spin](int steps) {
            const QPointF centre(spin->width() / 2.0, spin->height() / 2.0);
            QWheelEvent event(centre, spin->mapToGlobal(centre), QPoint(), QPoint(0, -120 * steps), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(spin, &event);
        };
        QVERIFY(!spin->hasFocus());
        wheel(3);
        QCOMPARE(spin->value(), value);
        QVERIFY(area->verticalScrollBar()->value() > 0);

        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
        spin->setFocus();
        QTRY_VERIFY(spin->hasFocus());
        wheel(1);
        QVERIFY(spin->value() != value);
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

    // The timeline's value axes tick at round values (1, 0.5, 0, ... not 1.11, 0.74): a step of 1, 2
    // or 5 times a power of ten, the range in whole steps, each label the exact tick value.
    void timelineAxesTickAtRoundValues() {
        auto window = decomposedExample(3, 2);
        QVERIFY(window);
        window->componentDock()->selectComponent(1);
        window->document()->setWeight(1, 1.37);  // the edited-pose line widens the weight axis
        QTest::qWait(TimelineDock::kEditedRefreshMs * 3);
        QList<QAbstractAxis*> axes = window->timelineDock()->weightsView()->chart()->axes(Qt::Vertical);
        axes += window->timelineDock()->errorsView()->chart()->axes(Qt::Vertical);
        QCOMPARE(axes.size(), 3);  // weight, E_rms, STED_s
        for (QAbstractAxis* a : axes) {
            auto* axis = qobject_cast<QValueAxis*>(a);
            QVERIFY(axis);
            QCOMPARE(axis->tickType(), QValueAxis::TicksDynamic);
            const double step = axis->tickInterval();
            const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
            QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9,
                     qPrintable(QString::number(step)));
            QCOMPARE(axis->tickAnchor(), 0.0);
            QStringList labels;
            for (double v = axis->min(); v <= axis->max() + step * 1e-6; v += step) {
                const double n = v / step;
                QVERIFY(std::abs(n - std::round(n)) < 1e-6);  // every tick a whole number of steps from 0
                const QString label = QString::asprintf(qPrintable(axis->labelFormat()), v);
                QVERIFY(std::abs(label.toDouble() - std::round(n) * step) < 1e-9 * std::max(1.0, std::abs(v)));
                labels << label;
            }
            qInfo("%s: %s", qPrintable(axis->titleText()), qPrintable(labels.join(QStringLiteral(", "))));
            QVERIFY(labels.size() >= 2 && labels.size() <= 8);
        }
        auto* weight = qobject_cast<QValueAxis*>(axes[0]);
        QVERIFY(weight->max() >= 1.37 && weight->min() <= 0.0);
    }

    // The pose library dock: save, replace, rename, apply, delete, export all; the library reaches
    // the result file only when the result is saved, and comes back when it is reopened.
    void poseLibrarySavedWithResult() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("poses.h5"));
        QVERIFY(saveExampleResult(path, 4));
        auto window = newWindow();
        QVERIFY(openResult(*window, path));
        PoseLibraryDock* dock = window->poseLibraryDock();
        QVERIFY(!window->windowTitle().startsWith(QLatin1Char('*')));

        Eigen::VectorXd open(4), wide(4);
        open << 0.1234567890123456789, -0.75, 1.0 / 3.0, 0.0;
        wide << 1.5, std::sqrt(0.5), -1.0 / 7.0, 0.25;
        window->document()->setWeights(open);
        QTest::keyClicks(dock->nameEdit(), QStringLiteral("open"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        window->document()->setWeights(wide);
        dock->nameEdit()->setText(QStringLiteral("wide"));
        QTest::keyClick(dock->nameEdit(), Qt::Key_Return);
        dock->nameEdit()->setText(QStringLiteral("spare"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 3);
        QVERIFY(window->document()->posesUnsaved());
        QVERIFY(window->windowTitle().startsWith(QLatin1Char('*')));
        // The file is not touched behind the user's back.
        QVERIFY(sdg::loadDecomposition(path.toStdString()).poses.empty());

        // A taken or empty name is refused with a message; the library is unchanged.
        dock->nameEdit()->setText(QStringLiteral("   "));
        QVERIFY(!dock->saveButton()->isEnabled());
        QCOMPARE(window->document()->renamePose(2, QStringLiteral("open")).isEmpty(), false);
        // Rename by editing the list item, delete "spare", apply "open".
        dock->list()->item(1)->setText(QStringLiteral("wide open"));
        QTRY_COMPARE(QString::fromStdString(window->document()->poseLibrary().at(1).name), QStringLiteral("wide open"));
        dock->list()->item(0)->setText(QStringLiteral("wide open"));  // taken: refused, the old name comes back
        QTRY_COMPARE(dock->list()->item(0)->text(), QStringLiteral("open"));
        QVERIFY(dock->message().contains(QStringLiteral("already exists")));
        dock->list()->setCurrentRow(2);
        QTest::mouseClick(dock->deleteButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 2);
        window->document()->resetWeights();
        dock->list()->setCurrentRow(0);
        QTest::mouseClick(dock->applyButton(), Qt::LeftButton);
        QVERIFY(sameBits(window->document()->weights(), open));

        // Export all: one OBJ per pose, each the pose its weights give (the Edited pose rule).
        const QString folder = dir.filePath(QStringLiteral("exported"));
        QCOMPARE(window->exportPoseLibrary(folder), 2);
        const sdg::Decomposition& d = *window->document()->result()->decomposition;
        const sdg::PoseModel model(d);
        const sdg::Positions exportedWide = sdg::readMeshFile((folder + QStringLiteral("/wide open.obj")).toStdString()).vertices;
        const sdg::Positions exportedOpen = sdg::readMeshFile((folder + QStringLiteral("/open.obj")).toStdString()).vertices;
        QVERIFY((exportedWide - model.pose(wide)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exportedOpen - model.pose(open)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exportedWide - exportedOpen).cwiseAbs().maxCoeff() > 1e-3);  // two different poses

        // Save (File > Save Result writes to the open file), then reopen elsewhere.
        QSignalSpy saved(window.get(), &MainWindow::resultSaved);
        window->saveResult();
        QVERIFY(saved.wait(kLong));
        QVERIFY(!window->document()->isUnsaved());
        QVERIFY(!window->windowTitle().startsWith(QLatin1Char('*')));
        auto other = newWindow();
        QVERIFY(openResult(*other, path));
        const sdg::PoseLibrary& reopened = other->document()->poseLibrary();
        QCOMPARE(reopened.size(), 2);
        QCOMPARE(QString::fromStdString(reopened.at(0).name), QStringLiteral("open"));
        QCOMPARE(QString::fromStdString(reopened.at(1).name), QStringLiteral("wide open"));
        QVERIFY(sameBits(reopened.at(0).weights, open));
        QVERIFY(sameBits(reopened.at(1).weights, wide));
        QTRY_COMPARE(other->poseLibraryDock()->list()->count(), 2);
        QVERIFY(!other->document()->posesUnsaved());
    }

    // The pose library keeps a pose's local edits: saved with the edited pose, marked in the list,
    // applied back bit for bit (after Reset Pose cleared them); a replaced pose takes the new
    // edited pose; the OBJ export of the edited pose has the edits.
    void poseLibraryKeepsLocalEdits() {
        QTemporaryDir dir;
        auto window = decomposedExample(4, 3);
        QVERIFY(window);
        window->setViewMode(ViewMode::EditedPose);
        window->setFrame(5);
        window->weightsFromFrameAction()->trigger();
        const sdg::EditedPose edited = withLocalEdit(*window, 100, 0.05);
        QVERIFY(window->document()->setEditedPose(edited));
        const ResultBundle& result = *window->document()->result();

        const QString obj = dir.filePath(QStringLiteral("edited.obj"));
        QVERIFY(window->exportPoseObj(obj));
        const sdg::Positions exported = sdg::readMeshFile(obj.toStdString()).vertices;
        QVERIFY((exported - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((exported - result.poses->pose(edited.weights)).cwiseAbs().maxCoeff() > 1e-4);  // the edit is in it

        PoseLibraryDock* dock = window->poseLibraryDock();
        dock->nameEdit()->setText(QStringLiteral("local"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 1);
        QVERIFY(sameBits(window->document()->poseLibrary().at(0).pose(), edited));
        QVERIFY(dock->list()->item(0)->toolTip().contains(QStringLiteral("1 local edit")));
        QVERIFY(!dock->list()->item(0)->icon().isNull());
        QCOMPARE(dock->list()->item(0)->text(), QStringLiteral("local"));  // the name stays editable as it is
        // Export all as OBJ: the pose with its edit.
        const QString folder = dir.filePath(QStringLiteral("library"));
        QCOMPARE(window->exportPoseLibrary(folder), 1);
        const sdg::Positions exportedPose = sdg::readMeshFile((folder + QStringLiteral("/local.obj")).toStdString()).vertices;
        QVERIFY((exportedPose - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-9);

        window->resetPoseAction()->trigger();
        QVERIFY(window->document()->localEdits().empty());
        dock->list()->setCurrentRow(0);
        QTest::mouseClick(dock->applyButton(), Qt::LeftButton);
        QVERIFY(sameBits(window->document()->editedPose(), edited));
        QVERIFY(dock->message().contains(QStringLiteral("1 local edit")));
        QVERIFY((window->scene()->shownPositions() - result.editor->pose(edited)).cwiseAbs().maxCoeff() < 1e-12);
        window->undoAction()->trigger();  // applying is one undo step
        QVERIFY(window->document()->localEdits().empty());
        window->redoAction()->trigger();
        QVERIFY(sameBits(window->document()->editedPose(), edited));

        // Replace: the weights changed under the edit; the pose keeps both.
        window->document()->setWeight(0, 0.25);
        dock->nameEdit()->setText(QStringLiteral("local"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(window->document()->poseLibrary().at(0).weights[0], 0.25);
        QVERIFY(sameBits(window->document()->poseLibrary().at(0).pose(), window->document()->editedPose()));
        QCOMPARE(static_cast<int>(window->document()->poseLibrary().at(0).edits.size()), 1);
        // A pose without edits has no marker.
        window->clearLocalEditsAction()->trigger();
        dock->nameEdit()->setText(QStringLiteral("plain"));
        QTest::mouseClick(dock->saveButton(), Qt::LeftButton);
        QTRY_COMPARE(dock->list()->count(), 2);
        QVERIFY(dock->list()->item(1)->toolTip().isEmpty());
        QVERIFY(dock->list()->item(1)->icon().isNull());
    }
};

STUDIO_GUI_TEST_MAIN(TestDocks)

#include "test_docks.moc"
