#pragma once
// The Edit menu and the Drag tool's controls: undo and redo of the edited pose (EditHistory), the
// Drag tool's action and falloff box (the toolbar, beside the view-mode box), Remove All Handles,
// Reset Pose, Clear Local Edits and Weights from Current Frame. What they change is the Document,
// through the history, so each is one undo step.
#include <QObject>

class QAction;
class QDoubleSpinBox;
class QMenu;
class QToolBar;
class QWidget;

namespace studio {

class Document;
class DragTool;
class EditHistory;
class SceneController;

class EditActions : public QObject {
    Q_OBJECT
public:
    // `parent`: the window whose shortcuts these are.
    EditActions(Document* document, EditHistory* history, DragTool* dragTool, SceneController* scene, QWidget* parent);

    void addTo(QMenu* editMenu);
    void addDragControlsTo(QToolBar* toolBar);  // the Drag button and its Falloff box
    void updateEnabled(bool hasResult);

    QAction* undo() const { return undo_; }
    QAction* redo() const { return redo_; }
    QAction* dragTool() const { return dragTool_; }
    QDoubleSpinBox* falloffBox() const { return falloffBox_; }
    QAction* clearHandles() const { return clearHandles_; }
    QAction* resetPose() const { return resetPose_; }
    QAction* clearLocalEdits() const { return clearEdits_; }
    QAction* weightsFromFrame() const { return weightsFromFrame_; }

signals:
    // The Drag tool was switched on: it works in the edited pose.
    void editedPoseRequested();

private:
    void updateUndo();

    Document* document_;
    EditHistory* history_;
    DragTool* drag_;
    SceneController* scene_;

    QAction* undo_;
    QAction* redo_;
    QAction* dragTool_;
    QDoubleSpinBox* falloffBox_;
    QAction* clearHandles_;
    QAction* resetPose_;
    QAction* clearEdits_;
    QAction* weightsFromFrame_;
};

}  // namespace studio
