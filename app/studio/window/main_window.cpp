#include "window/main_window.h"

#include <QAction>
#include <algorithm>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QTimer>
#include <QStatusBar>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>

#include "jobs/background_job.h"
#include "window/compare_window.h"
#include "docks/component_dock.h"
#include "docks/component_model.h"
#include "jobs/decomposition_job.h"
#include "document/document.h"
#include "editing/drag_tool.h"
#include "editing/edit_history.h"
#include "editing/marker_fit.h"
#include "window/edit_actions.h"
#include "window/evaluation_window.h"
#include "document/file_controller.h"
#include "window/file_actions.h"
#include "window/help_menu.h"
#include "window/shortcut_router.h"
#include "window/tooltip_wrapper.h"
#include "window/unsaved_work_guard.h"
#include "window/window_geometry.h"
#include "window/window_status.h"
#include "jobs/job_progress_widget.h"
#include "docks/pose_library_dock.h"
#include "session/session_keeper.h"
#include "docks/settings_dock.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_editor.h"
#include "docks/timeline_dock.h"
#include "view/vtk_view_widget.h"

namespace studio {

namespace {

QString displayName(const QString& path) { return QDir::toNativeSeparators(path); }

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("SparseDG Studio"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    document_ = new Document(this);
    componentModel_ = new ComponentModel(document_, this);
    decompositionJob_ = new DecompositionJob(this);
    files_ = new FileController(document_, this);
    unsavedWork_ = new UnsavedWorkGuard(document_, files_, this);
    fileActions_ = new FileActions(document_, files_, unsavedWork_, this);
    history_ = new EditHistory(document_, this);

    setCentralWidget(createCentralArea());
    scene_ = new SceneController(view_, this);
    dragTool_ = new DragTool(document_, scene_, history_, this);
    markerFit_ = new MarkerFit(document_, history_, this);

    settingsDock_ = new SettingsDock(this);
    componentDock_ = new ComponentDock(document_, componentModel_, this);
    timelineDock_ = new TimelineDock(this);
    poseLibraryDock_ = new PoseLibraryDock(document_, this);
    sessionKeeper_ = new SessionKeeper(document_, this);
    restorePrompt_ = new SessionRestorePrompt(document_, sessionKeeper_, this);
    addDockWidget(Qt::LeftDockWidgetArea, settingsDock_);
    addDockWidget(Qt::RightDockWidgetArea, componentDock_);
    addDockWidget(Qt::RightDockWidgetArea, poseLibraryDock_);
    addDockWidget(Qt::BottomDockWidgetArea, timelineDock_);
    settingsDock_->progress()->follow(decompositionJob_);

    fileProgress_ = new JobProgressWidget(this, JobProgressWidget::Layout::Row);  // the status bar stays one line
    fileProgress_->follow(files_->job());
    fileProgress_->follow(markerFit_->job());
    fileProgress_->setMaximumWidth(460);
    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName(QStringLiteral("statusLabel"));
    statusBar()->addWidget(statusLabel_, 1);
    statusBar()->addPermanentWidget(fileProgress_);

    new ShortcutRouter(this);  // undo, redo and the view's keys from any dock widget
    ToolTipWrapper::install();
    createActions();
    createMenus();
    createToolBar();
    connectDocument();
    restoreSettings();
    document_->setCurrentSettings(settingsDock_->settings());
    updateActions();
    updateStatus();
    updateModeBox();
    updateFrameControls();
}

BackgroundJob* MainWindow::fileJob() const { return files_->job(); }
CompareWindow* MainWindow::compareWindow() const { return compareWindow_.data(); }
EvaluationWindow* MainWindow::evaluationWindow() const { return evaluationWindow_.data(); }
QAction* MainWindow::dragToolAction() const { return editActions_->dragTool(); }
QDoubleSpinBox* MainWindow::dragFalloffBox() const { return editActions_->falloffBox(); }
QAction* MainWindow::clearLocalEditsAction() const { return editActions_->clearLocalEdits(); }
QAction* MainWindow::resetPoseAction() const { return editActions_->resetPose(); }
QAction* MainWindow::undoAction() const { return editActions_->undo(); }
QAction* MainWindow::weightsFromFrameAction() const { return editActions_->weightsFromFrame(); }
QAction* MainWindow::redoAction() const { return editActions_->redo(); }

MainWindow::~MainWindow() {
    decompositionJob_->cancel();
    files_->job()->cancel();
}

QWidget* MainWindow::createCentralArea() {
    auto* area = new QWidget(this);
    view_ = new VtkViewWidget(area);
    view_->setObjectName(QStringLiteral("meshView"));
    frameControls_ = new FrameControls(area);
    auto* layout = new QVBoxLayout(area);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(view_, 1);
    layout->addWidget(frameControls_);
    connect(frameControls_, &FrameControls::viewModeRequested, this, &MainWindow::setViewMode);
    connect(frameControls_, &FrameControls::frameRequested, this, &MainWindow::setFrame);
    connect(frameControls_, &FrameControls::playingRequested, this, &MainWindow::setPlaying);
    return area;
}

void MainWindow::createActions() {
    frameControls_->setScene(scene_);
    decomposeAction_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Decompose"), this);
    decomposeAction_->setObjectName(QStringLiteral("decomposeAction"));
    decomposeAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Return), QKeySequence(Qt::CTRL | Qt::Key_Enter)});
    decomposeAction_->setToolTip(tr("Decompose the open sequence with the settings of the Decomposition dock (Ctrl+Return)"));
    connect(decomposeAction_, &QAction::triggered, this, &MainWindow::startDecomposition);
    cancelDecompositionAction_ = new QAction(style()->standardIcon(QStyle::SP_BrowserStop), tr("&Cancel Decomposition"), this);
    cancelDecompositionAction_->setObjectName(QStringLiteral("cancelDecompositionAction"));
    cancelDecompositionAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
    cancelDecompositionAction_->setToolTip(tr("Stop the running decomposition; the previous result is kept (Ctrl+.)"));
    connect(cancelDecompositionAction_, &QAction::triggered, this, &MainWindow::cancelDecomposition);

    editActions_ = new EditActions(document_, history_, dragTool_, scene_, this);
    connect(editActions_, &EditActions::editedPoseRequested, this, [this]() { setViewMode(ViewMode::EditedPose); });
    connect(dragTool_, &DragTool::errorReported, this, &MainWindow::reportError);
    connect(markerFit_, &MarkerFit::errorReported, this, &MainWindow::reportError);
    connect(markerFit_, &MarkerFit::fitted, this, [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(dragTool_, &DragTool::reachUsed, this, [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    frameControls_->setDragAction(editActions_->dragTool());

    compareAction_ = new QAction(tr("&Compare Methods..."), this);
    compareAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    connect(compareAction_, &QAction::triggered, this, &MainWindow::showCompareWindow);
    evaluateAction_ = new QAction(tr("E&valuate (held-out frames)..."), this);
    evaluateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    connect(evaluateAction_, &QAction::triggered, this, &MainWindow::showEvaluationWindow);

    resetCameraAction_ = new QAction(tr("Reset &Camera"), this);
    resetCameraAction_->setShortcut(QKeySequence(Qt::Key_Home));
    connect(resetCameraAction_, &QAction::triggered, view_, &VtkViewWidget::resetCamera);
    materialsAction_ = new QAction(tr("Colour by &Material"), this);
    materialsAction_->setCheckable(true);
    materialsAction_->setToolTip(tr("Colour the mesh by the input's material groups (OBJ usemtl, a scene's materials)"));
    connect(materialsAction_, &QAction::toggled, scene_, &SceneController::setShowMaterials);
    textureAction_ = new QAction(tr("Show &Texture"), this);
    textureAction_->setCheckable(true);
    textureAction_->setChecked(scene_->showTexture());
    textureAction_->setToolTip(tr("Show the input's texture images (the .mtl's map_Kd) on the mesh when no colouring is shown"));
    connect(textureAction_, &QAction::toggled, scene_, &SceneController::setShowTexture);
    connect(scene_, &SceneController::textureProblem, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
    connect(scene_, &SceneController::texturesChanged, this, [this]() { updateActions(); });
    playAction_ = new QAction(tr("&Play / Pause"), this);
    playAction_->setShortcut(QKeySequence(Qt::Key_Space));
    connect(playAction_, &QAction::triggered, this, [this]() { setPlaying(!isPlaying()); });
    for (int m = 0; m < kViewModeCount; ++m) {
        auto* action = new QAction(viewModeLabel(static_cast<ViewMode>(m)), this);
        action->setCheckable(true);
        action->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + m)));
        connect(action, &QAction::triggered, this, [this, m]() { setViewMode(static_cast<ViewMode>(m)); });
        modeActions_[m] = action;
    }
}

void MainWindow::createMenus() {
    QMenu* fileMenu = menuBar()->addMenu(tr("&File"));
    fileActions_->addTo(fileMenu);
    fileMenu->insertAction(fileActions_->quitAction(), markerFit_->action());  // File > Fit to Markers..., above Quit
    fileMenu->insertSeparator(fileActions_->quitAction());

    editActions_->addTo(menuBar()->addMenu(tr("&Edit")));

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    for (QAction* action : modeActions_) viewMenu->addAction(action);
    viewMenu->addSeparator();
    viewMenu->addAction(playAction_);
    viewMenu->addAction(resetCameraAction_);
    viewMenu->addAction(materialsAction_);
    viewMenu->addAction(textureAction_);
    viewMenu->addSeparator();
    viewMenu->addAction(settingsDock_->toggleViewAction());
    viewMenu->addAction(componentDock_->toggleViewAction());
    viewMenu->addAction(timelineDock_->toggleViewAction());
    viewMenu->addAction(poseLibraryDock_->toggleViewAction());

    QMenu* decomposition = menuBar()->addMenu(tr("&Decomposition"));
    decomposition->addAction(decomposeAction_);
    decomposition->addAction(cancelDecompositionAction_);
    decomposition->addSeparator();
    decomposition->addAction(settingsDock_->toggleViewAction());

    QMenu* compare = menuBar()->addMenu(tr("&Compare"));
    compare->addAction(compareAction_);
    compare->addAction(evaluateAction_);

    helpMenu_ = new HelpMenu(this);
    helpMenu_->addTo(menuBar()->addMenu(tr("&Help")));
    connect(helpMenu_, &HelpMenu::notice, this, [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); });
}

void MainWindow::createToolBar() {
    toolBar_ = addToolBar(tr("Main"));
    toolBar_->setObjectName(QStringLiteral("mainToolBar"));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolBar_->setMovable(false);
    toolBar_->addAction(decomposeAction_);
    toolBar_->addAction(cancelDecompositionAction_);
    toolBar_->addSeparator();
    editActions_->addDragControlsTo(toolBar_);
}

void MainWindow::connectDocument() {
    connect(document_, &Document::sequenceChanged, this, [this]() {
        lastRun_ = RunState::Idle;
        scene_->setSequence(document_->sequence());
        updateFrameControls();
        updateActions();
        updateStatus();
    });
    connect(document_, &Document::resultChanged, this, [this]() {
        scene_->setResult(document_->result());
        scene_->setPose(document_->editedPose());
        timelineDock_->setResult(document_->result());
        timelineDock_->setEditedWeights(document_->weights());
        updateFrameControls();
        updateActions();
        updateStatus();
    });
    connect(document_, &Document::weightsChanged, this, [this](int) {
        scene_->setPose(document_->editedPose());
        timelineDock_->setEditedWeights(document_->weights());
    });
    connect(document_, &Document::localEditsChanged, this, [this]() {
        scene_->setPose(document_->editedPose());
        updateActions();
    });
    connect(document_, &Document::handlesChanged, this, &MainWindow::updateActions);
    connect(document_, &Document::poseLibraryChanged, this, &MainWindow::updateActions);
    connect(document_, &Document::stateChanged, this, [this]() {
        updateStatus();
        updateActions();
    });
    connect(scene_, &SceneController::availabilityChanged, this, &MainWindow::updateModeBox);
    connect(scene_, &SceneController::modeChanged, this, [this]() {
        updateModeBox();
        updateFrameControls();
    });
    connect(scene_, &SceneController::frameChanged, this, [this](int frame) {
        timelineDock_->setCurrentFrame(frame);
        updateFrameControls();
        updateStatus();  // the current frame's sequence
    });

    connect(settingsDock_, &SettingsDock::settingsChanged, this, [this]() {
        document_->setCurrentSettings(settingsDock_->settings());
        QSettings store;
        settingsDock_->save(store);
    });
    connect(settingsDock_, &SettingsDock::decomposeRequested, this, &MainWindow::startDecomposition);
    const auto followRun = [this](RunState state) {
        lastRun_ = state;
        updateStatus();
    };
    connect(decompositionJob_, &DecompositionJob::resultReady, this, [this, followRun](std::shared_ptr<const ResultBundle> result) {
        followRun(RunState::Finished);
        document_->setResult(std::move(result), QString(), false);
        if (scene_->mode() == ViewMode::Original) setViewMode(ViewMode::Reconstruction);
        statusBar()->showMessage(tr("Decomposition finished"), 5000);
    });
    connect(decompositionJob_, &BackgroundJob::cancelled, this,
            [this, followRun]() {
                followRun(RunState::Cancelled);
                statusBar()->showMessage(tr("Decomposition cancelled; the previous result is kept"), 8000);
            });
    connect(decompositionJob_, &BackgroundJob::failed, this, [this, followRun](const QString& message) {
        followRun(RunState::Failed);
        reportError(tr("Decomposition failed"), tr("The decomposition of %1 failed:\n%2\n\nThe previous result is kept.")
                                                    .arg(displayName(document_->sequenceFolder()), message));
    });
    connect(decompositionJob_, &BackgroundJob::started, this, [this, followRun]() {
        followRun(RunState::Running);
        updateActions();
    });
    connect(decompositionJob_, &BackgroundJob::finished, this, [this]() { updateActions(); });
    connect(files_->job(), &BackgroundJob::started, this, [this]() { updateActions(); });
    connect(files_->job(), &BackgroundJob::finished, this, [this]() { updateActions(); });
    connect(files_, &FileController::errorReported, this, &MainWindow::reportError);
    connect(files_, &FileController::aboutToOpen, this, [this]() {
        decompositionJob_->cancel();
        setPlaying(false);
    });
    connect(files_, &FileController::sequenceOpened, this, [this](const QString& path) {
        if (!document_->hasResult() || scene_->mode() == ViewMode::Original) setViewMode(ViewMode::Original);
        view_->resetCamera();
        fileActions_->addRecentFile(path);
        emit sequenceOpened(path);
    });
    connect(files_, &FileController::sequenceAdded, this, [this](const QString& path) {
        setViewMode(ViewMode::Original);
        statusBar()->showMessage(tr("Added %1: decompose to train on all %2 sequences")
                                     .arg(displayName(path))
                                     .arg(document_->sequence()->sequences.size()),
                                 8000);
        emit sequenceAdded(path);
    });
    connect(files_, &FileController::resultSettingsLoaded, settingsDock_, &SettingsDock::setSettings);
    connect(files_, &FileController::resultOpened, this, [this](const QString& path) {
        setViewMode(ViewMode::Reconstruction);
        view_->resetCamera();
        fileActions_->addRecentFile(path);
        restorePrompt_->offer();
        emit resultOpened(path);
    });
    connect(files_, &FileController::resultSaved, this, [this](const QString& path) {
        fileActions_->addRecentFile(path);
        statusBar()->showMessage(tr("Saved %1").arg(displayName(path)), 5000);
        emit resultSaved(path);
    });
    connect(poseLibraryDock_, &PoseLibraryDock::exportRequested, fileActions_, &FileActions::exportPoseLibraryToChosenFolder);
    const auto showNotice = [this](const QString& message, int milliseconds) { statusBar()->showMessage(message, milliseconds); };
    connect(fileActions_, &FileActions::notice, this, showNotice);
    connect(restorePrompt_, &SessionRestorePrompt::notice, this, [showNotice](const QString& m) { showNotice(m, 8000); });
    connect(restorePrompt_, &SessionRestorePrompt::restored, this, &MainWindow::sessionRestored);
    connect(sessionKeeper_, &SessionKeeper::notice, this, [showNotice](const QString& m) { showNotice(m, 8000); });
    connect(files_, &FileController::animationExported, this, &MainWindow::animationExported);
    connect(files_, &FileController::gltfExported, this, &MainWindow::gltfExported);

    connect(componentDock_, &ComponentDock::currentComponentChanged, this, [this](int k) {
        scene_->setSelectedComponent(k);
        if (k >= 0 && scene_->mode() != ViewMode::EditedPose) setViewMode(ViewMode::Component);
    });
    connect(componentDock_, &ComponentDock::selectionChanged, timelineDock_, &TimelineDock::setSelectedComponents);
    connect(componentDock_, &ComponentDock::weightsFromFrameRequested, editActions_->weightsFromFrame(), &QAction::trigger);
    connect(componentDock_, &ComponentDock::resetWeightsRequested, editActions_->resetPose(), &QAction::trigger);
    connect(componentDock_, &ComponentDock::clearLocalEditsRequested, editActions_->clearLocalEdits(), &QAction::trigger);
    // A slider drag is one undo step: the gesture spans press to release.
    connect(componentDock_->weightSlider(), &QSlider::sliderPressed, history_, &EditHistory::beginGesture);
    connect(componentDock_->weightSlider(), &QSlider::sliderReleased, this,
            [this]() { history_->endGesture(tr("slider of component %1").arg(componentDock_->currentComponent())); });
    // While a slider or a handle is dragged the view shows the fast preview pose, then the settled one.
    connect(componentDock_->weightSlider(), &QSlider::sliderPressed, scene_, [this]() { scene_->setInteracting(true); });
    connect(componentDock_->weightSlider(), &QSlider::sliderReleased, scene_, [this]() { scene_->setInteracting(false); });
    connect(dragTool_, &DragTool::gestureStarted, scene_, [this]() { scene_->setInteracting(true); });
    connect(dragTool_, &DragTool::gestureFinished, scene_, [this]() { scene_->setInteracting(false); });
    connect(componentDock_, &ComponentDock::logColoursToggled, scene_, &SceneController::setLogColours);
    connect(componentDock_, &ComponentDock::showMotionToggled, scene_, &SceneController::setShowMotion);
    connect(timelineDock_, &TimelineDock::frameRequested, this, &MainWindow::setFrame);
}

void MainWindow::restoreSettings() {
    QSettings store;
    settingsDock_->restore(store);
    // "dragTool/reach": Auto (negative), 0 or a radius; without it sdg::kDragFalloff, the CLI's
    // default too (the data reach measured less local on evaluate --drags: docs/quality.md).
    dragTool_->setFalloff(store.value(QStringLiteral("dragTool/reach"), sdg::kDragFalloff).toDouble());
    firstStart_ = restoreWindowLayout(*this, store.value(QStringLiteral("window/geometry")).toByteArray(),
                                      store.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveSettings() const {
    QSettings store;
    settingsDock_->save(store);
    store.setValue(QStringLiteral("dragTool/reach"), dragTool_->falloff());
    store.setValue(QStringLiteral("window/geometry"), saveGeometry());
    store.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (shown_) return;
    shown_ = true;
    QTimer::singleShot(0, this, [this]() {  // the frame and the layout are known once shown
        keepFrameOnScreen(*this);
        if (firstStart_) sizeFirstStartDocks(*this, {componentDock_, poseLibraryDock_, timelineDock_});
    });
}

void MainWindow::closeEvent(QCloseEvent* event) {
    // Save: closes again once the result is saved (not from inside this event).
    if (!closeConfirmed_ && !unsavedWork_->safeNow(tr("quitting"), [this]() {
            closeConfirmed_ = true;
            QTimer::singleShot(0, this, &QWidget::close);
        })) {
        event->ignore();
        return;
    }
    sessionKeeper_->finish();  // a clean close: nothing to restore
    saveSettings();
    setPlaying(false);
    decompositionJob_->cancel();
    files_->job()->cancel();
    if (compareWindow_) compareWindow_->close();
    if (evaluationWindow_) evaluationWindow_->close();
    event->accept();
}

void MainWindow::reportError(const QString& title, const QString& message) {
    lastError_ = message;
    emit errorReported(title, message);
    statusBar()->showMessage(title, 8000);
    if (!errorDialogs_) return;
    // Non-modal: nothing waits for it (tests find and close it like any other window).
    auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("errorBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

QStringList MainWindow::recentFiles() const { return fileActions_->recentFiles(); }

void MainWindow::openPath(const QString& path) { files_->openPath(path); }
void MainWindow::openExample() { files_->openExample(); }
void MainWindow::openSequenceFolder(const QString& path) { files_->openSequence(path); }
void MainWindow::addSequenceFolder(const QString& path) { files_->addSequence(path); }
void MainWindow::openResultFile(const QString& path) { files_->openResultFile(path); }
void MainWindow::saveResultFile(const QString& path) { files_->saveResultFile(path); }
bool MainWindow::exportPoseObj(const QString& path) { return files_->exportPoseObj(path); }
void MainWindow::exportAnimationObj(const QString& folder) { files_->exportAnimationObj(folder); }
void MainWindow::exportGltf(const QString& path, GltfContent content) { files_->exportGltf(path, content); }

int MainWindow::exportPoseLibrary(const QString& folder) { return files_->exportPoseLibrary(folder); }

void MainWindow::saveResult() { fileActions_->saveResult(); }

void MainWindow::startDecomposition() {
    if (!document_->hasSequence()) {
        reportError(tr("No sequence"), tr("Open a sequence folder before decomposing."));
        return;
    }
    if (decompositionJob_->isRunning()) return;
    const sdg::DecompositionSettings settings = settingsDock_->settings();
    document_->setCurrentSettings(settings);
    decompositionJob_->start(document_->sequence(), settings);
}

void MainWindow::cancelDecomposition() { decompositionJob_->cancel(); }

void MainWindow::setViewMode(ViewMode mode) {
    scene_->setMode(mode);
    updateModeBox();
    updateFrameControls();
}

void MainWindow::setFrame(int frame) {
    scene_->setFrame(frame);
    timelineDock_->setCurrentFrame(scene_->frame());
    updateFrameControls();
}

bool MainWindow::isPlaying() const { return frameControls_->isPlaying(); }

void MainWindow::setPlaying(bool playing) {
    playing = playing && scene_->frameCount() > 1;
    if (playing && scene_->mode() != ViewMode::Original && scene_->mode() != ViewMode::Reconstruction)
        setViewMode(scene_->isAvailable(ViewMode::Reconstruction) ? ViewMode::Reconstruction : ViewMode::Original);
    frameControls_->setPlaying(playing);
}

// The compare or evaluation window, made on first use (deleted when closed); null without a sequence.
template <class Window>
Window* MainWindow::toolWindow(QPointer<Window>& window, const QString& needed) {
    if (!document_->hasSequence()) {
        reportError(tr("No sequence"), tr("Open a sequence folder before %1.").arg(needed));
        return nullptr;
    }
    if (!window) {
        window = new Window(this);
        window->setAttribute(Qt::WA_DeleteOnClose);
        connect(window, &Window::errorReported, this, &MainWindow::reportError);
    }
    window->show();
    window->raise();
    return window;
}

void MainWindow::showCompareWindow() {
    if (CompareWindow* w = toolWindow(compareWindow_, tr("comparing the methods")))
        w->start(document_->sequence(), document_->sequenceFolder(), settingsDock_->settings());
}

void MainWindow::showEvaluationWindow() {
    if (EvaluationWindow* w = toolWindow(evaluationWindow_, tr("evaluating")))
        w->setInput(document_->sequence(), document_->sequenceFolder(), settingsDock_->settings());
}

void MainWindow::updateActions() {
    const bool result = document_->hasResult();
    const bool sequence = document_->hasSequence();
    fileActions_->updateEnabled(sequence, result, !document_->poseLibrary().empty());
    editActions_->updateEnabled(result);
    componentDock_->setClearLocalEditsEnabled(result && !document_->localEdits().empty());
    compareAction_->setEnabled(sequence);
    materialsAction_->setEnabled(scene_->hasMaterials());
    textureAction_->setEnabled(scene_->hasTexture());
    evaluateAction_->setEnabled(sequence);
    const bool running = decompositionJob_->isRunning();
    const bool canDecompose = sequence && !running && !files_->job()->isRunning();
    decomposeAction_->setEnabled(canDecompose);
    cancelDecompositionAction_->setEnabled(running);
    settingsDock_->setDecomposeEnabled(canDecompose);
}

void MainWindow::updateStatus() {
    const WindowStatus status = describeWindowStatus(*document_, scene_->frame(), lastRun_);
    setWindowTitle(status.title);
    statusLabel_->setText(status.statusLine);
    settingsDock_->setStatus(status.resultLine, status.resultOutOfDate);
    poseLibraryDock_->setWindowTitle(document_->posesUnsaved() ? tr("Pose library (unsaved)") : tr("Pose library"));
}

void MainWindow::updateModeBox() {
    QList<bool> available;
    for (int m = 0; m < kViewModeCount; ++m) {
        const auto mode = static_cast<ViewMode>(m);
        available.append(scene_->isAvailable(mode) || (mode == ViewMode::Component && document_->hasResult()));
        modeActions_[m]->setEnabled(available.back());
        modeActions_[m]->setChecked(scene_->mode() == mode);
    }
    frameControls_->showModes(available, scene_->mode());
}

void MainWindow::updateFrameControls() {
    const int frames = scene_->frameCount();
    const bool framed = scene_->mode() == ViewMode::Original || scene_->mode() == ViewMode::Reconstruction;
    QList<int> boundaries;
    for (const sdg::SequenceRange& r : shownSequences())
        if (r.firstFrame > 0 && r.firstFrame < frames) boundaries.append(r.firstFrame);
    frameControls_->showFrames(frames, scene_->frame(), framed, boundaries);
    timelineDock_->setFrameCount(frames);
    timelineDock_->setCurrentFrame(scene_->frame());
    timelineDock_->setSequenceBoundaries(boundaries);
}

std::vector<sdg::SequenceRange> MainWindow::shownSequences() const {
    if (document_->hasSequence()) return document_->sequence()->sequences;
    if (document_->hasResult()) return document_->result()->decomposition->sequences;
    return {};
}

QString MainWindow::localPathOf(const QMimeData* mime) {
    if (!mime || !mime->hasUrls() || mime->urls().isEmpty()) return {};
    const QUrl url = mime->urls().first();
    return url.isLocalFile() ? url.toLocalFile() : QString();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QString path = localPathOf(event->mimeData());
    if (!path.isEmpty() && FileController::canOpen(path)) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString path = localPathOf(event->mimeData());
    if (path.isEmpty()) return;
    event->acceptProposedAction();
    unsavedWork_->proceedWhenSafe(tr("opening %1").arg(displayName(QFileInfo(path).fileName())), [this, path]() { openPath(path); });
}

}  // namespace studio
