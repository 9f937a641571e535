#pragma once
// The main window of SparseDG Studio: the 3D view with its view-mode switch and frame scrubber,
// the settings, component and timeline docks, the File/View/Edit/Compare menus, recent files,
// drag and drop, and the persistence of settings and layout; the Drag tool (handles on the
// edited pose) and undo/redo of the edited pose (EditHistory). Every core operation runs on the
// thread pool (BackgroundJob); file jobs go through the FileController. Errors are reported
// through errorReported and a non-modal box.
// The public slots are what the menus call after their file dialogs, and what tests call.
#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <vector>

#include "sparsedg/core/mesh.h"

#include "scene_controller.h"
#include "sequence_slider.h"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QMimeData;
class QSlider;
class QTimer;
class QToolButton;

namespace studio {

class BackgroundJob;
class CompareWindow;
class ComponentDock;
class ComponentModel;
class DecompositionJob;
class Document;
class DragTool;
class EditHistory;
class EvaluationWindow;
class FileController;
enum class GltfContent;  // file_controller.h
class JobProgressWidget;
class PoseLibraryDock;
class SessionKeeper;
class SettingsDock;
class TimelineDock;
class VtkViewWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return document_; }
    ComponentModel* componentModel() const { return componentModel_; }
    VtkViewWidget* view() const { return view_; }
    SceneController* scene() const { return scene_; }
    SettingsDock* settingsDock() const { return settingsDock_; }
    ComponentDock* componentDock() const { return componentDock_; }
    TimelineDock* timelineDock() const { return timelineDock_; }
    PoseLibraryDock* poseLibraryDock() const { return poseLibraryDock_; }
    SessionKeeper* sessionKeeper() const { return sessionKeeper_; }
    DecompositionJob* decompositionJob() const { return decompositionJob_; }
    FileController* files() const { return files_; }
    EditHistory* history() const { return history_; }
    DragTool* dragTool() const { return dragTool_; }
    QAction* dragToolAction() const { return dragToolAction_; }
    QAction* undoAction() const { return undoAction_; }
    QAction* weightsFromFrameAction() const { return weightsFromFrameAction_; }
    QAction* redoAction() const { return redoAction_; }
    BackgroundJob* fileJob() const;
    CompareWindow* compareWindow() const;
    EvaluationWindow* evaluationWindow() const;
    QSlider* frameSlider() const { return frameSlider_; }
    SequenceSlider* sequenceSlider() const { return frameSlider_; }
    QComboBox* modeBox() const { return modeBox_; }
    QStringList recentFiles() const;
    bool isPlaying() const;

    // Errors also appear as a non-modal message box unless disabled (tests).
    void setErrorDialogsEnabled(bool enabled) { errorDialogs_ = enabled; }
    QString lastError() const { return lastError_; }

    // What happens when an opened result has a session left by a crash or kill: a Restore /
    // Discard box (objectName "restoreSessionBox", non-blocking), restore without asking
    // (--restore), or nothing (--no-restore: the session is left untouched).
    enum class RestorePolicy { Ask, Accept, Skip };
    void setRestorePolicy(RestorePolicy policy) { restorePolicy_ = policy; }

public slots:
    void openPath(const QString& path);  // result, folder, animation file or frame file (its folder)
    void openSequenceFolder(const QString& path);  // a folder of frames or an animation file
    void addSequenceFolder(const QString& path);   // File > Add Sequence Folder: one more sequence to train on
    void openExample();
    void openResultFile(const QString& path);
    void saveResultFile(const QString& path);  // the result and its pose library
    void saveResult();                         // to its file; asks for one when it has none
    bool exportPoseObj(const QString& path);         // synchronous: one pose
    void exportAnimationObj(const QString& folder);  // the reconstructed frames, in the background
    void exportGltf(const QString& path, studio::GltfContent content);  // .glb / .gltf, in the background
    int exportPoseLibrary(const QString& folder);    // synchronous: every saved pose; -1 on failure
    void startDecomposition();
    void cancelDecomposition();
    void setViewMode(studio::ViewMode mode);
    void setFrame(int frame);
    void setPlaying(bool playing);
    void showCompareWindow();
    void showEvaluationWindow();

signals:
    void errorReported(const QString& title, const QString& message);
    void sequenceOpened(const QString& folder);
    void sequenceAdded(const QString& folder);
    void resultOpened(const QString& path);
    void resultSaved(const QString& path);
    void animationExported(const QString& folder, int frames);
    void gltfExported(const QString& path, int targets, bool exact, double linearisationErms);
    void sessionRestored(const QString& resultPath);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    QWidget* createCentralArea();
    void connectDocument();
    void restoreSettings();
    void saveSettings() const;
    void reportError(const QString& title, const QString& message);
    // Which mesh or animation of a scene file to open: a non-modal chooser ("importChoiceDialog").
    void askImportChoice(const QString& path, const QString& what, const QStringList& choices);
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void updateActions();
    void updateStatus();
    void updateModeBox();
    void updateFrameControls();
    // The sequences of what is shown: the open set's, else the result's (empty: one sequence).
    std::vector<sdg::SequenceRange> shownSequences() const;
    void updateUndoActions();
    static QString localPathOf(const QMimeData* mime);
    void offerSessionRestore();
    void saveResultAs();

    Document* document_;
    ComponentModel* componentModel_;
    VtkViewWidget* view_;
    SceneController* scene_;
    SettingsDock* settingsDock_;
    ComponentDock* componentDock_;
    TimelineDock* timelineDock_;
    PoseLibraryDock* poseLibraryDock_;
    SessionKeeper* sessionKeeper_;
    DecompositionJob* decompositionJob_;
    FileController* files_;
    EditHistory* history_;
    DragTool* dragTool_;
    JobProgressWidget* fileProgress_;
    QPointer<CompareWindow> compareWindow_;
    QPointer<EvaluationWindow> evaluationWindow_;

    QComboBox* modeBox_ = nullptr;
    SequenceSlider* frameSlider_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QToolButton* playButton_ = nullptr;
    QToolButton* dragButton_ = nullptr;
    QTimer* playTimer_ = nullptr;
    QLabel* statusLabel_ = nullptr;

    QAction* openSequenceAction_ = nullptr;
    QAction* addSequenceAction_ = nullptr;
    QAction* openExampleAction_ = nullptr;
    QAction* openResultAction_ = nullptr;
    QAction* saveResultAction_ = nullptr;
    QAction* saveResultAsAction_ = nullptr;
    QAction* exportPoseAction_ = nullptr;
    QAction* exportAnimationAction_ = nullptr;
    QAction* exportGltfComponentsAction_ = nullptr;
    QAction* exportGltfAnimationAction_ = nullptr;
    QAction* exportGltfPosesAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* resetWeightsAction_ = nullptr;
    QAction* weightsFromFrameAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* dragToolAction_ = nullptr;
    QAction* clearHandlesAction_ = nullptr;
    QAction* compareAction_ = nullptr;
    QAction* evaluateAction_ = nullptr;
    QAction* resetCameraAction_ = nullptr;
    QAction* playAction_ = nullptr;
    QAction* modeActions_[kViewModeCount] = {};
    QMenu* recentMenu_ = nullptr;

    bool errorDialogs_ = true;
    RestorePolicy restorePolicy_ = RestorePolicy::Ask;
    bool closeAfterSave_ = false;  // the close prompt's Save: close once the save succeeded
    QString lastError_;
};

}  // namespace studio
