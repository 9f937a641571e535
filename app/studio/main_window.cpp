#include "main_window.h"

#include <QAction>
#include <algorithm>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>

#include "background_job.h"
#include "compare_window.h"
#include "component_dock.h"
#include "component_model.h"
#include "decomposition_job.h"
#include "document.h"
#include "drag_tool.h"
#include "edit_history.h"
#include "evaluation_window.h"
#include "file_controller.h"
#include "job_progress_widget.h"
#include "pose_library_dock.h"
#include "session_keeper.h"
#include "sequence_folder_dialog.h"
#include "settings_dock.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/io/result_file.h"
#include "timeline_dock.h"
#include "vtk_view_widget.h"

namespace studio {

namespace {

constexpr int kMaxRecentFiles = 8;
constexpr int kPlaybackFps = 25;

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
    history_ = new EditHistory(document_, this);

    setCentralWidget(createCentralArea());
    scene_ = new SceneController(view_, this);
    dragTool_ = new DragTool(document_, scene_, history_, this);

    settingsDock_ = new SettingsDock(this);
    componentDock_ = new ComponentDock(document_, componentModel_, this);
    timelineDock_ = new TimelineDock(this);
    poseLibraryDock_ = new PoseLibraryDock(document_, this);
    sessionKeeper_ = new SessionKeeper(document_, this);
    addDockWidget(Qt::LeftDockWidgetArea, settingsDock_);
    addDockWidget(Qt::RightDockWidgetArea, componentDock_);
    addDockWidget(Qt::RightDockWidgetArea, poseLibraryDock_);
    addDockWidget(Qt::BottomDockWidgetArea, timelineDock_);
    settingsDock_->progress()->follow(decompositionJob_);

    fileProgress_ = new JobProgressWidget(this);
    fileProgress_->follow(files_->job());
    fileProgress_->setMaximumWidth(460);
    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName(QStringLiteral("statusLabel"));
    statusBar()->addWidget(statusLabel_, 1);
    statusBar()->addPermanentWidget(fileProgress_);

    createActions();
    createMenus();
    connectDocument();
    restoreSettings();
    document_->setCurrentSettings(settingsDock_->settings());
    updateActions();
    updateStatus();
    updateModeBox();
    updateFrameControls();
    updateUndoActions();
}

BackgroundJob* MainWindow::fileJob() const { return files_->job(); }
CompareWindow* MainWindow::compareWindow() const { return compareWindow_.data(); }
EvaluationWindow* MainWindow::evaluationWindow() const { return evaluationWindow_.data(); }

MainWindow::~MainWindow() {
    decompositionJob_->cancel();
    files_->job()->cancel();
}

QWidget* MainWindow::createCentralArea() {
    auto* area = new QWidget(this);
    view_ = new VtkViewWidget(area);
    view_->setObjectName(QStringLiteral("meshView"));

    modeBox_ = new QComboBox(area);
    modeBox_->setObjectName(QStringLiteral("viewModeBox"));
    for (int m = 0; m < kViewModeCount; ++m) modeBox_->addItem(viewModeLabel(static_cast<ViewMode>(m)), m);
    modeBox_->setToolTip(tr("What the view shows (Ctrl+1 to Ctrl+4)"));

    playButton_ = new QToolButton(area);
    playButton_->setObjectName(QStringLiteral("playButton"));
    playButton_->setCheckable(true);
    playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    playButton_->setToolTip(tr("Play / pause (Space)"));
    frameSlider_ = new SequenceSlider(area);
    frameSlider_->setObjectName(QStringLiteral("frameSlider"));
    frameSlider_->setRange(0, 0);
    frameLabel_ = new QLabel(area);
    frameLabel_->setMinimumWidth(90);
    playTimer_ = new QTimer(this);
    playTimer_->setInterval(1000 / kPlaybackFps);
    dragButton_ = new QToolButton(area);
    dragButton_->setObjectName(QStringLiteral("dragToolButton"));
    dragButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);

    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Show"), area));
    bar->addWidget(modeBox_);
    bar->addWidget(dragButton_);
    bar->addSpacing(12);
    bar->addWidget(playButton_);
    bar->addWidget(frameSlider_, 1);
    bar->addWidget(frameLabel_);
    auto* layout = new QVBoxLayout(area);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(view_, 1);
    layout->addLayout(bar);

    connect(modeBox_, &QComboBox::activated, this,
            [this](int index) { setViewMode(static_cast<ViewMode>(modeBox_->itemData(index).toInt())); });
    connect(frameSlider_, &QSlider::valueChanged, this, &MainWindow::setFrame);
    connect(playButton_, &QToolButton::toggled, this, &MainWindow::setPlaying);
    connect(playTimer_, &QTimer::timeout, this, [this]() {
        const int frames = scene_->frameCount();
        if (frames > 1) setFrame((scene_->frame() + 1) % frames);
    });
    return area;
}

void MainWindow::createActions() {
    openSequenceAction_ = new QAction(tr("Open &Sequence Folder..."), this);
    openSequenceAction_->setShortcut(QKeySequence::Open);
    connect(openSequenceAction_, &QAction::triggered, this, [this]() {
        QFileDialog dialog(this, FileController::frameFolderDialogTitle(), document_->sequenceFolder());
        configureSequenceFolderDialog(dialog);
        if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty())
            openSequenceFolder(dialog.selectedFiles().constFirst());
    });
    addSequenceAction_ = new QAction(tr("&Add Sequence Folder..."), this);
    addSequenceAction_->setToolTip(tr("Add a sequence with the same mesh to the training set; the decomposition runs on all"));
    addSequenceAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    connect(addSequenceAction_, &QAction::triggered, this, [this]() {
        QFileDialog dialog(this, tr("Add a sequence to the training set"), document_->sequenceFolder());
        configureSequenceFolderDialog(dialog);
        if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty())
            addSequenceFolder(dialog.selectedFiles().constFirst());
    });
    openExampleAction_ = new QAction(tr("Open &Example"), this);
    openExampleAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_X));
    connect(openExampleAction_, &QAction::triggered, this, &MainWindow::openExample);
    openResultAction_ = new QAction(tr("Open &File..."), this);
    openResultAction_->setToolTip(tr("Open a result, an animation file or a frame file (its folder)"));
    openResultAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    connect(openResultAction_, &QAction::triggered, this, [this]() {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a result or an animation"), QString(),
                                                          FileController::openFileFilter());
        if (!path.isEmpty()) openPath(path);
    });
    saveResultAction_ = new QAction(tr("&Save Result"), this);
    saveResultAction_->setShortcut(QKeySequence::Save);
    saveResultAction_->setToolTip(tr("Save the result and its pose library to its file"));
    connect(saveResultAction_, &QAction::triggered, this, &MainWindow::saveResult);
    saveResultAsAction_ = new QAction(tr("Sa&ve Result As..."), this);
    saveResultAsAction_->setShortcut(QKeySequence::SaveAs);
    connect(saveResultAsAction_, &QAction::triggered, this, &MainWindow::saveResultAs);
    exportPoseAction_ = new QAction(tr("&Export Pose as OBJ..."), this);
    exportPoseAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    connect(exportPoseAction_, &QAction::triggered, this, [this]() {
        const QString obj = QString::fromLatin1(sdg::kObjExtension);
        QString path = QFileDialog::getSaveFileName(this, tr("Export the edited pose"), QStringLiteral("pose") + obj, tr("OBJ (*%1)").arg(obj));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += obj;
        exportPoseObj(path);
    });
    exportAnimationAction_ = new QAction(tr("Export &Animation as OBJ sequence..."), this);
    exportAnimationAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    connect(exportAnimationAction_, &QAction::triggered, this, [this]() {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Export the reconstructed frames to a folder"));
        if (!folder.isEmpty()) exportAnimationObj(folder);
    });
    // File > Export as glTF: what `sparsedg export -o OUT.glb --components / --animation` writes.
    const auto askGltfPath = [this](const QString& title, const QString& name) {
        QString path = QFileDialog::getSaveFileName(this, title, name + QStringLiteral(".glb"),
                                                    tr("glTF binary (*.glb);;glTF JSON + .bin (*.gltf)"));
        if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".glb");
        return path;
    };
    exportGltfComponentsAction_ = new QAction(tr("&Components as Morph Targets..."), this);
    exportGltfComponentsAction_->setToolTip(tr("The rest mesh, one morph target (shape key) per component and the frames' "
                                               "weights as an animation; deformation gradients are linearised"));
    connect(exportGltfComponentsAction_, &QAction::triggered, this, [this, askGltfPath]() {
        const QString path = askGltfPath(tr("Export the components as glTF morph targets"), QStringLiteral("components"));
        if (!path.isEmpty()) exportGltf(path, GltfContent::Components);
    });
    exportGltfAnimationAction_ = new QAction(tr("Reconstructed &Animation..."), this);
    exportGltfAnimationAction_->setToolTip(tr("The reconstructed frames, exact: one morph target per frame"));
    connect(exportGltfAnimationAction_, &QAction::triggered, this, [this, askGltfPath]() {
        const QString path = askGltfPath(tr("Export the reconstructed animation as glTF"), QStringLiteral("animation"));
        if (!path.isEmpty()) exportGltf(path, GltfContent::Animation);
    });
    // The pose library's saved poses, one named morph target each (enabled when there are some).
    exportGltfPosesAction_ = new QAction(tr("&Pose Library..."), this);
    exportGltfPosesAction_->setToolTip(tr("The pose library's poses as named morph targets"));
    exportGltfPosesAction_->setEnabled(false);
    connect(exportGltfPosesAction_, &QAction::triggered, this, [this, askGltfPath]() {
        if (!document_->hasResult() || document_->poseLibrary().empty()) return;
        const QString path = askGltfPath(tr("Export the pose library as glTF morph targets"), QStringLiteral("poses"));
        if (path.isEmpty()) return;
        std::vector<std::pair<std::string, Eigen::VectorXd>> poses;
        for (const sdg::NamedPose& pose : document_->poseLibrary().poses()) poses.emplace_back(pose.name, pose.weights);
        files_->exportGltfPoses(path, std::move(poses));
    });
    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    resetWeightsAction_ = new QAction(tr("&Reset Weights"), this);
    resetWeightsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(resetWeightsAction_, &QAction::triggered, this,
            [this]() { history_->perform(tr("reset weights"), [this]() { document_->resetWeights(); }); });
    weightsFromFrameAction_ = new QAction(tr("Weights from Current &Frame"), this);
    weightsFromFrameAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F));
    connect(weightsFromFrameAction_, &QAction::triggered, this, [this]() {
        const int frame = scene_->frame();
        history_->perform(tr("weights from frame %1").arg(frame), [this, frame]() { document_->setWeightsFromFrame(frame); });
    });

    undoAction_ = new QAction(tr("&Undo"), this);
    undoAction_->setObjectName(QStringLiteral("undoAction"));
    undoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    connect(undoAction_, &QAction::triggered, this, [this]() {
        if (!history_->inGesture()) history_->stack()->undo();
    });
    redoAction_ = new QAction(tr("&Redo"), this);
    redoAction_->setObjectName(QStringLiteral("redoAction"));
    redoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    connect(redoAction_, &QAction::triggered, this, [this]() {
        if (!history_->inGesture()) history_->stack()->redo();
    });
    connect(history_->stack(), &QUndoStack::indexChanged, this, &MainWindow::updateUndoActions);
    connect(history_, &EditHistory::gestureChanged, this, &MainWindow::updateUndoActions);

    dragToolAction_ = new QAction(tr("&Drag Tool"), this);
    dragToolAction_->setObjectName(QStringLiteral("dragToolAction"));
    dragToolAction_->setCheckable(true);
    dragToolAction_->setIconText(tr("Drag"));  // the button beside the view-mode box
    dragToolAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    dragToolAction_->setToolTip(tr("Drag tool (Ctrl+D): in the edited pose, press on the mesh to pin a vertex and drag it; "
                                   "the weights follow. Right-click a handle to remove it."));
    connect(dragToolAction_, &QAction::toggled, this, [this](bool on) {
        if (on && document_->hasResult()) setViewMode(ViewMode::EditedPose);
        dragTool_->setActive(on && scene_->mode() == ViewMode::EditedPose);
    });
    connect(dragTool_, &DragTool::activeChanged, this, [this](bool on) {
        const QSignalBlocker block(dragToolAction_);
        dragToolAction_->setChecked(on);
    });
    connect(dragTool_, &DragTool::errorReported, this, &MainWindow::reportError);
    dragButton_->setDefaultAction(dragToolAction_);
    clearHandlesAction_ = new QAction(tr("Remove All &Handles"), this);
    connect(clearHandlesAction_, &QAction::triggered, this,
            [this]() { history_->perform(tr("remove all handles"), [this]() { document_->setHandles({}); }); });

    compareAction_ = new QAction(tr("&Compare Methods..."), this);
    compareAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    connect(compareAction_, &QAction::triggered, this, &MainWindow::showCompareWindow);
    evaluateAction_ = new QAction(tr("E&valuate (held-out frames)..."), this);
    evaluateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    connect(evaluateAction_, &QAction::triggered, this, &MainWindow::showEvaluationWindow);

    resetCameraAction_ = new QAction(tr("Reset &Camera"), this);
    resetCameraAction_->setShortcut(QKeySequence(Qt::Key_Home));
    connect(resetCameraAction_, &QAction::triggered, view_, &VtkViewWidget::resetCamera);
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
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(openSequenceAction_);
    file->addAction(addSequenceAction_);
    file->addAction(openExampleAction_);
    file->addAction(openResultAction_);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    file->addSeparator();
    file->addAction(saveResultAction_);
    file->addAction(saveResultAsAction_);
    file->addAction(exportPoseAction_);
    file->addAction(exportAnimationAction_);
    QMenu* gltf = file->addMenu(tr("Export as &glTF"));
    gltf->setToolTipsVisible(true);
    gltf->addAction(exportGltfComponentsAction_);
    gltf->addAction(exportGltfAnimationAction_);
    gltf->addAction(exportGltfPosesAction_);
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);
    edit->addSeparator();
    edit->addAction(dragToolAction_);
    edit->addAction(clearHandlesAction_);
    edit->addSeparator();
    edit->addAction(resetWeightsAction_);
    edit->addAction(weightsFromFrameAction_);

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    for (QAction* action : modeActions_) viewMenu->addAction(action);
    viewMenu->addSeparator();
    viewMenu->addAction(playAction_);
    viewMenu->addAction(resetCameraAction_);
    viewMenu->addSeparator();
    viewMenu->addAction(settingsDock_->toggleViewAction());
    viewMenu->addAction(componentDock_->toggleViewAction());
    viewMenu->addAction(timelineDock_->toggleViewAction());
    viewMenu->addAction(poseLibraryDock_->toggleViewAction());

    QMenu* compare = menuBar()->addMenu(tr("&Compare"));
    compare->addAction(compareAction_);
    compare->addAction(evaluateAction_);
    rebuildRecentMenu();
}

void MainWindow::connectDocument() {
    connect(document_, &Document::sequenceChanged, this, [this]() {
        scene_->setSequence(document_->sequence());
        updateFrameControls();
        updateActions();
        updateStatus();
    });
    connect(document_, &Document::resultChanged, this, [this]() {
        scene_->setResult(document_->result());
        scene_->setWeights(document_->weights());
        timelineDock_->setResult(document_->result());
        timelineDock_->setEditedWeights(document_->weights());
        updateFrameControls();
        updateActions();
        updateStatus();
    });
    connect(document_, &Document::weightsChanged, this, [this](int) {
        scene_->setWeights(document_->weights());
        timelineDock_->setEditedWeights(document_->weights());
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
        const QSignalBlocker block(frameSlider_);
        frameSlider_->setValue(frame);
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
    connect(decompositionJob_, &DecompositionJob::resultReady, this, [this](std::shared_ptr<const ResultBundle> result) {
        document_->setResult(std::move(result), QString(), false);
        if (scene_->mode() == ViewMode::Original) setViewMode(ViewMode::Reconstruction);
        statusBar()->showMessage(tr("Decomposition finished"), 5000);
    });
    connect(decompositionJob_, &BackgroundJob::cancelled, this,
            [this]() { statusBar()->showMessage(tr("Decomposition cancelled; the previous result is kept"), 8000); });
    connect(decompositionJob_, &BackgroundJob::failed, this, [this](const QString& message) {
        reportError(tr("Decomposition failed"), tr("The decomposition of %1 failed:\n%2\n\nThe previous result is kept.")
                                                    .arg(displayName(document_->sequenceFolder()), message));
    });
    connect(decompositionJob_, &BackgroundJob::started, this, [this]() { updateActions(); });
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
        addRecentFile(path);
        emit sequenceOpened(path);
    });
    connect(files_, &FileController::importChoiceNeeded, this, &MainWindow::askImportChoice);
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
        addRecentFile(path);
        offerSessionRestore();
        emit resultOpened(path);
    });
    connect(files_, &FileController::resultSaved, this, [this](const QString& path) {
        addRecentFile(path);
        statusBar()->showMessage(tr("Saved %1").arg(displayName(path)), 5000);
        emit resultSaved(path);
        if (closeAfterSave_ && !document_->posesUnsaved()) close();
        closeAfterSave_ = false;
    });
    connect(files_->job(), &BackgroundJob::failed, this, [this]() { closeAfterSave_ = false; });
    connect(files_, &FileController::poseLibraryExported, this, [this](const QString& folder, int poses) {
        statusBar()->showMessage(tr("Exported %1 poses to %2").arg(poses).arg(displayName(folder)), 5000);
    });
    connect(poseLibraryDock_, &PoseLibraryDock::exportRequested, this, [this]() {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Export every saved pose as OBJ into a folder"));
        if (!folder.isEmpty()) exportPoseLibrary(folder);
    });
    connect(sessionKeeper_, &SessionKeeper::notice, this, [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(files_, &FileController::poseExported, this,
            [this](const QString& path) { statusBar()->showMessage(tr("Exported the pose to %1").arg(displayName(path)), 5000); });
    connect(files_, &FileController::animationExported, this, [this](const QString& folder, int frames) {
        statusBar()->showMessage(tr("Exported %1 frames to %2").arg(frames).arg(displayName(folder)), 5000);
        emit animationExported(folder, frames);
    });

    connect(files_, &FileController::gltfExported, this, [this](const QString& path, int targets, bool exact, double erms) {
        statusBar()->showMessage(exact ? tr("Exported %1 morph targets to %2").arg(targets).arg(displayName(path))
                                       : tr("Exported %1 morph targets to %2 (linearised: E_rms %3 against the reconstruction)")
                                             .arg(targets)
                                             .arg(displayName(path))
                                             .arg(erms, 0, 'f', 3),
                                 8000);
        emit gltfExported(path, targets, exact, erms);
    });

    connect(componentDock_, &ComponentDock::currentComponentChanged, this, [this](int k) {
        scene_->setSelectedComponent(k);
        if (k >= 0 && scene_->mode() != ViewMode::EditedPose) setViewMode(ViewMode::Component);
    });
    connect(componentDock_, &ComponentDock::selectionChanged, timelineDock_, &TimelineDock::setSelectedComponents);
    connect(componentDock_, &ComponentDock::weightsFromFrameRequested, weightsFromFrameAction_, &QAction::trigger);
    connect(componentDock_, &ComponentDock::resetWeightsRequested, resetWeightsAction_, &QAction::trigger);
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
    connect(timelineDock_, &TimelineDock::frameRequested, this, &MainWindow::setFrame);
}

void MainWindow::restoreSettings() {
    QSettings store;
    settingsDock_->restore(store);
    if (!restoreGeometry(store.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 860);
    restoreState(store.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveSettings() const {
    QSettings store;
    settingsDock_->save(store);
    store.setValue(QStringLiteral("window/geometry"), saveGeometry());
    store.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (document_->posesUnsaved() && !closeAfterSave_) {
        const auto answer = QMessageBox::question(
            this, tr("Unsaved poses"),
            tr("The pose library of %1 has changes that are not saved in the result file.")
                .arg(document_->resultPath().isEmpty() ? tr("the result") : displayName(document_->resultPath())),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel) {
            event->ignore();
            return;
        }
        if (answer == QMessageBox::Save) {
            event->ignore();  // closes once saved (resultSaved)
            closeAfterSave_ = true;
            saveResult();
            if (!files_->job()->isRunning()) closeAfterSave_ = false;  // no file chosen
            return;
        }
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

void MainWindow::askImportChoice(const QString& path, const QString& what, const QStringList& choices) {
    auto* dialog = new QInputDialog(this);
    dialog->setObjectName(QStringLiteral("importChoiceDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Choose the %1").arg(what));
    dialog->setLabelText(tr("%1 has several; which %2 to open?").arg(displayName(path), what));
    dialog->setComboBoxItems(choices);
    dialog->setComboBoxEditable(false);
    dialog->setModal(false);
    connect(dialog, &QInputDialog::textValueSelected, files_, &FileController::chooseImport);
    dialog->show();
}

QStringList MainWindow::recentFiles() const { return QSettings().value(QStringLiteral("recentFiles")).toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
    QSettings store;
    QStringList files = store.value(QStringLiteral("recentFiles")).toStringList();
    const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    files.removeAll(clean);
    files.prepend(clean);
    while (files.size() > kMaxRecentFiles) files.removeLast();
    store.setValue(QStringLiteral("recentFiles"), files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        QAction* action = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(displayName(path)));
        if (i < 9) action->setShortcut(QKeySequence(Qt::ALT | Qt::SHIFT | static_cast<Qt::Key>(Qt::Key_1 + i)));
        connect(action, &QAction::triggered, this, [this, path]() { openPath(path); });
    }
    if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    connect(recentMenu_->addAction(tr("Clear")), &QAction::triggered, this, [this]() {
        QSettings().remove(QStringLiteral("recentFiles"));
        rebuildRecentMenu();
    });
}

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

void MainWindow::saveResult() {
    if (!document_->hasResult()) return;
    if (document_->resultPath().isEmpty()) {
        saveResultAs();
    } else {
        saveResultFile(document_->resultPath());
    }
}

void MainWindow::saveResultAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save the decomposition"),
                                                document_->resultPath().isEmpty()
                                                    ? QStringLiteral("result") + QString::fromLatin1(sdg::kResultFileExtension)
                                                    : document_->resultPath(),
                                                FileController::resultFileFilter());
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QString::fromLatin1(sdg::kResultFileExtension);
    saveResultFile(path);
}

void MainWindow::offerSessionRestore() {
    if (restorePolicy_ == RestorePolicy::Skip) {
        sessionKeeper_->skip();
        return;
    }
    const std::shared_ptr<const SessionState> session = sessionKeeper_->pendingSession();
    if (!session) return;
    const QString path = session->resultPath;
    if (restorePolicy_ == RestorePolicy::Accept) {
        sessionKeeper_->restore(*session);
        statusBar()->showMessage(tr("Restored the session of %1").arg(displayName(path)), 8000);
        emit sessionRestored(path);
        return;
    }
    const int poses = session->posesUnsaved ? session->poses.size() : -1;
    QString what = tr("the edited weights");
    if (!session->handles.empty()) what += tr(", %1 pinned handle(s)").arg(session->handles.size());
    if (poses >= 0) what += tr(" and the unsaved pose library (%1 pose(s))").arg(poses);
    auto* box = new QMessageBox(QMessageBox::Question, tr("Restore the session?"),
                                tr("SparseDG Studio did not close cleanly while %1 was open. Restore %2?")
                                    .arg(displayName(path), what),
                                QMessageBox::NoButton, this);
    box->setObjectName(QStringLiteral("restoreSessionBox"));
    QPushButton* restore = box->addButton(tr("Restore"), QMessageBox::AcceptRole);
    restore->setObjectName(QStringLiteral("restoreSessionButton"));
    box->addButton(tr("Discard"), QMessageBox::DestructiveRole)->setObjectName(QStringLiteral("discardSessionButton"));
    box->setDefaultButton(restore);
    box->setAttribute(Qt::WA_DeleteOnClose);
    const std::shared_ptr<const ResultBundle> result = document_->result();
    connect(box, &QMessageBox::buttonClicked, this, [this, box, restore, result, session](QAbstractButton* button) {
        if (document_->result() != result) return;  // another result opened meanwhile
        if (button == restore) {
            sessionKeeper_->restore(*session);
            emit sessionRestored(session->resultPath);
        } else {
            sessionKeeper_->discard();
        }
        box->close();
    });
    box->open();  // window-modal, does not block
}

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

bool MainWindow::isPlaying() const { return playTimer_->isActive(); }

void MainWindow::setPlaying(bool playing) {
    if (playing && scene_->frameCount() > 1) {
        if (scene_->mode() != ViewMode::Original && scene_->mode() != ViewMode::Reconstruction) {
            setViewMode(scene_->isAvailable(ViewMode::Reconstruction) ? ViewMode::Reconstruction : ViewMode::Original);
        }
        playTimer_->start();
    } else {
        playTimer_->stop();
    }
    const QSignalBlocker block(playButton_);
    playButton_->setChecked(playTimer_->isActive());
    playButton_->setIcon(style()->standardIcon(playTimer_->isActive() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void MainWindow::showCompareWindow() {
    if (!document_->hasSequence()) {
        reportError(tr("No sequence"), tr("Open a sequence folder before comparing the methods."));
        return;
    }
    if (!compareWindow_) {
        compareWindow_ = new CompareWindow(this);
        compareWindow_->setAttribute(Qt::WA_DeleteOnClose);
        connect(compareWindow_, &CompareWindow::errorReported, this, &MainWindow::reportError);
    }
    compareWindow_->show();
    compareWindow_->raise();
    compareWindow_->start(document_->sequence(), document_->sequenceFolder(), settingsDock_->settings());
}

void MainWindow::showEvaluationWindow() {
    if (!document_->hasSequence()) {
        reportError(tr("No sequence"), tr("Open a sequence folder before evaluating."));
        return;
    }
    if (!evaluationWindow_) {
        evaluationWindow_ = new EvaluationWindow(this);
        evaluationWindow_->setAttribute(Qt::WA_DeleteOnClose);
        connect(evaluationWindow_, &EvaluationWindow::errorReported, this, &MainWindow::reportError);
    }
    evaluationWindow_->setInput(document_->sequence(), document_->sequenceFolder(), settingsDock_->settings());
    evaluationWindow_->show();
    evaluationWindow_->raise();
}

void MainWindow::updateActions() {
    const bool result = document_->hasResult();
    const bool sequence = document_->hasSequence();
    saveResultAction_->setEnabled(result);
    saveResultAsAction_->setEnabled(result);
    exportPoseAction_->setEnabled(result);
    exportAnimationAction_->setEnabled(result);
    exportGltfComponentsAction_->setEnabled(result);
    exportGltfAnimationAction_->setEnabled(result);
    exportGltfPosesAction_->setEnabled(result && !document_->poseLibrary().empty());
    resetWeightsAction_->setEnabled(result);
    weightsFromFrameAction_->setEnabled(result);
    addSequenceAction_->setEnabled(sequence);
    dragToolAction_->setEnabled(result);
    clearHandlesAction_->setEnabled(result && !document_->handles().empty());
    compareAction_->setEnabled(sequence);
    evaluateAction_->setEnabled(sequence);
    settingsDock_->setDecomposeEnabled(sequence && !decompositionJob_->isRunning() && !files_->job()->isRunning());
}

void MainWindow::updateStatus() {
    QString title = tr("SparseDG Studio");
    if (document_->hasSequence()) {
        const sdg::MeshSequence& s = *document_->sequence();
        title = QStringLiteral("%1 - %2").arg(QFileInfo(document_->sequenceFolder()).fileName(), title);
        QString text = tr("%1: %2 frames, %3 vertices, %4 triangles")
                           .arg(displayName(document_->sequenceFolder()))
                           .arg(s.frameCount())
                           .arg(s.vertexCount())
                           .arg(s.triangleCount());
        if (!s.sequences.empty()) {
            // A training set: how many sequences, and the one the current frame belongs to.
            const sdg::SequenceRange& r = s.sequences[static_cast<size_t>(sdg::sequenceOfFrame(s.sequences, scene_->frame()))];
            text = tr("%1 sequences: %2 frames, %3 vertices, %4 triangles; frame %5 is frame %6 of %7")
                       .arg(s.sequences.size())
                       .arg(s.frameCount())
                       .arg(s.vertexCount())
                       .arg(s.triangleCount())
                       .arg(scene_->frame())
                       .arg(scene_->frame() - r.firstFrame)
                       .arg(QString::fromStdString(r.name));
        }
        statusLabel_->setText(text);
    } else if (document_->hasResult()) {
        title = QStringLiteral("%1 - %2").arg(QFileInfo(document_->resultPath()).fileName(), title);
        QString text = tr("%1 (its frames are not open)").arg(displayName(document_->resultPath()));
        const std::vector<sdg::SequenceRange>& ranges = document_->result()->decomposition->sequences;
        if (!ranges.empty())
            text += tr("; frame %1 is in %2")
                        .arg(scene_->frame())
                        .arg(QString::fromStdString(ranges[static_cast<size_t>(sdg::sequenceOfFrame(ranges, scene_->frame()))].name));
        statusLabel_->setText(text);
    } else {
        statusLabel_->setText(tr("Open a sequence folder (Ctrl+O) or drop one on the window"));
    }
    if (document_->isUnsaved()) title = QStringLiteral("*") + title;
    setWindowTitle(title);
    poseLibraryDock_->setWindowTitle(document_->posesUnsaved() ? tr("Pose library (unsaved)") : tr("Pose library"));

    if (!document_->hasSequence() && !document_->hasResult()) {
        settingsDock_->setStatus(tr("No sequence open."), false);
    } else if (!document_->hasResult()) {
        settingsDock_->setStatus(tr("No result yet: press Decompose."), false);
    } else {
        const sdg::Decomposition& d = *document_->result()->decomposition;
        const QString summary = tr("%1, K = %2, %3 iterations")
                                    .arg(d.method() == sdg::Method::Vertex ? tr("vertex SPLOCS") : tr("deformation gradients"))
                                    .arg(d.componentCount())
                                    .arg(d.solution.iterationsRun);
        if (document_->isOutOfDate()) {
            settingsDock_->setStatus(tr("Out of date: the parameters differ from those of the result (%1). Decompose again to update it.").arg(summary), true);
        } else {
            settingsDock_->setStatus(tr("Result up to date (%1).").arg(summary), false);
        }
    }
}

void MainWindow::updateModeBox() {
    auto* model = qobject_cast<QStandardItemModel*>(modeBox_->model());
    for (int m = 0; m < kViewModeCount; ++m) {
        const bool available = scene_->isAvailable(static_cast<ViewMode>(m)) ||
                               (static_cast<ViewMode>(m) == ViewMode::Component && document_->hasResult());
        if (model) model->item(m)->setEnabled(available);
        modeActions_[m]->setEnabled(available);
        modeActions_[m]->setChecked(static_cast<int>(scene_->mode()) == m);
    }
    const QSignalBlocker block(modeBox_);
    modeBox_->setCurrentIndex(static_cast<int>(scene_->mode()));
}

void MainWindow::updateFrameControls() {
    const int frames = scene_->frameCount();
    const bool framed = scene_->mode() == ViewMode::Original || scene_->mode() == ViewMode::Reconstruction;
    {
        const QSignalBlocker block(frameSlider_);
        frameSlider_->setRange(0, std::max(0, frames - 1));
        frameSlider_->setValue(scene_->frame());
    }
    frameSlider_->setEnabled(frames > 1);
    playButton_->setEnabled(frames > 1);
    frameLabel_->setText(frames > 0 ? tr("frame %1 / %2").arg(scene_->frame()).arg(frames - 1) : QString());
    frameLabel_->setEnabled(framed);
    timelineDock_->setFrameCount(frames);
    timelineDock_->setCurrentFrame(scene_->frame());
    QList<int> boundaries;
    for (const sdg::SequenceRange& r : shownSequences())
        if (r.firstFrame > 0 && r.firstFrame < frames) boundaries.append(r.firstFrame);
    frameSlider_->setBoundaries(boundaries);
    timelineDock_->setSequenceBoundaries(boundaries);
}

std::vector<sdg::SequenceRange> MainWindow::shownSequences() const {
    if (document_->hasSequence()) return document_->sequence()->sequences;
    if (document_->hasResult()) return document_->result()->decomposition->sequences;
    return {};
}

void MainWindow::updateUndoActions() {
    const QUndoStack* stack = history_->stack();
    const bool free = !history_->inGesture();
    undoAction_->setEnabled(free && stack->canUndo());
    redoAction_->setEnabled(free && stack->canRedo());
    undoAction_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
    redoAction_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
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
    openPath(path);
}

}  // namespace studio
