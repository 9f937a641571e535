#pragma once
// The main window of SparseDG Studio: menus, toolbar and the wiring of its parts. The 3D view
// with its bar (FrameControls), the docks, the File menu (FileActions), the Edit menu with the
// Drag tool and undo/redo (EditActions), the session restore offer (SessionRestorePrompt). Every core
// operation runs on the thread pool (BackgroundJob); file jobs go through the FileController.
// Errors are reported through errorReported and a non-modal box.
// The public slots are what the menus call after their file dialogs and the unsaved-work question
// (UnsavedWorkGuard; the slots do not ask), and what tests call.
#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <vector>

#include "sparsedg/core/mesh.h"

#include "session/session_restore_prompt.h"
#include "view/frame_controls.h"
#include "view/scene_controller.h"
#include "view/sequence_slider.h"
#include "window/window_status.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMimeData;
class QSlider;
class QToolBar;

namespace studio {

class BackgroundJob;
class CompareWindow;
class ComponentDock;
class ComponentModel;
class DecompositionJob;
class Document;
class DragTool;
class MarkerFit;
class EditActions;
class EditHistory;
class EvaluationWindow;
class FileActions;
class FileController;
class HelpMenu;
enum class GltfContent;  // file_controller.h
class JobProgressWidget;
class PoseLibraryDock;
class SessionKeeper;
class SettingsDock;
class TimelineDock;
class UnsavedWorkGuard;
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
    MarkerFit* markerFit() const { return markerFit_; }
    EditActions* editActions() const { return editActions_; }
    QAction* dragToolAction() const;
    QDoubleSpinBox* dragFalloffBox() const;  // beside the Drag button of the toolbar
    QAction* clearLocalEditsAction() const;
    QAction* resetPoseAction() const;
    QAction* undoAction() const;
    QAction* weightsFromFrameAction() const;
    QAction* redoAction() const;
    QAction* decomposeAction() const { return decomposeAction_; }
    QAction* materialsAction() const { return materialsAction_; }
    QAction* textureAction() const { return textureAction_; }
    QAction* cancelDecompositionAction() const { return cancelDecompositionAction_; }
    QToolBar* mainToolBar() const { return toolBar_; }
    FileActions* fileActions() const { return fileActions_; }
    HelpMenu* helpMenu() const { return helpMenu_; }
    // Asks Save / Discard / Cancel before unsaved work is replaced or closed (tests answer it).
    UnsavedWorkGuard* unsavedWork() const { return unsavedWork_; }
    BackgroundJob* fileJob() const;
    CompareWindow* compareWindow() const;
    EvaluationWindow* evaluationWindow() const;
    QSlider* frameSlider() const { return frameControls_->slider(); }
    SequenceSlider* sequenceSlider() const { return frameControls_->slider(); }
    QComboBox* modeBox() const { return frameControls_->modeBox(); }
    QStringList recentFiles() const;
    bool isPlaying() const;

    // Errors also appear as a non-modal message box unless disabled (tests).
    void setErrorDialogsEnabled(bool enabled) { errorDialogs_ = enabled; }
    QString lastError() const { return lastError_; }

    // What happens when an opened result has a session left by a crash or kill (session_restore_prompt.h).
    using RestorePolicy = SessionRestorePrompt::Policy;
    void setRestorePolicy(RestorePolicy policy) { restorePrompt_->setPolicy(policy); }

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
    void showEvent(QShowEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createToolBar();
    QWidget* createCentralArea();
    void connectDocument();
    void restoreSettings();
    void saveSettings() const;
    void reportError(const QString& title, const QString& message);
    template <class Window>
    Window* toolWindow(QPointer<Window>& window, const QString& needed);
    void updateActions();
    void updateStatus();
    void updateModeBox();
    void updateFrameControls();
    // The sequences of what is shown: the open set's, else the result's (empty: one sequence).
    std::vector<sdg::SequenceRange> shownSequences() const;
    static QString localPathOf(const QMimeData* mime);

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
    MarkerFit* markerFit_;
    JobProgressWidget* fileProgress_;
    FileActions* fileActions_;
    HelpMenu* helpMenu_ = nullptr;
    UnsavedWorkGuard* unsavedWork_;
    EditActions* editActions_ = nullptr;
    SessionRestorePrompt* restorePrompt_;
    QPointer<CompareWindow> compareWindow_;
    QPointer<EvaluationWindow> evaluationWindow_;

    FrameControls* frameControls_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QToolBar* toolBar_ = nullptr;

    QAction* decomposeAction_ = nullptr;
    QAction* cancelDecompositionAction_ = nullptr;
    QAction* compareAction_ = nullptr;
    QAction* evaluateAction_ = nullptr;
    QAction* resetCameraAction_ = nullptr;
    QAction* materialsAction_ = nullptr;
    QAction* textureAction_ = nullptr;
    QAction* playAction_ = nullptr;
    QAction* modeActions_[kViewModeCount] = {};

    RunState lastRun_ = RunState::Idle;  // what the settings dock's result line says about the last run
    bool errorDialogs_ = true;
    bool shown_ = false;
    bool firstStart_ = false;  // no saved geometry: the docks are sized once shown
    bool closeConfirmed_ = false;  // the unsaved work was saved or discarded: the next close goes through
    QString lastError_;
};

}  // namespace studio
