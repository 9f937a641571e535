#pragma once
// Undo and redo of the edited pose: every change of the Document's weights, local edits or handles
// becomes one step of a QUndoStack, except inside a gesture (a slider drag, a handle drag, a
// button's action), whose changes become one step when it ends. A step stores the whole state
// before and after (the edited pose and the handles), so undo restores the previous edited pose
// bit for bit. A new result clears the history.
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <functional>
#include <vector>

#include "editing/pinned_handle.h"
#include "sparsedg/core/edited_pose.h"

class QUndoStack;

namespace studio {

class Document;

struct EditState {
    sdg::EditedPose pose;  // the weights and the local edits
    std::vector<PinnedHandle> handles;
    bool operator==(const EditState& other) const { return pose == other.pose && handles == other.handles; }
};

class EditHistory : public QObject {
    Q_OBJECT
public:
    explicit EditHistory(Document* document, QObject* parent = nullptr);

    QUndoStack* stack() const { return stack_; }
    // Gestures nest; the outermost end records one step named `label` if the state changed.
    void beginGesture();
    void endGesture(const QString& label);
    bool inGesture() const { return depth_ > 0; }
    // `edit` as one step.
    void perform(const QString& label, const std::function<void()>& edit);

    // Sets the Document to `state` (what undo and redo do); not recorded.
    void apply(const EditState& state);

signals:
    void gestureChanged(bool open);

private:
    EditState current() const;
    void onDocumentEdited(const QString& label);
    void record(const QString& label);

    Document* document_;
    QUndoStack* stack_;
    EditState committed_;  // the state after the last step (or at the start)
    int depth_ = 0;
    bool applying_ = false;
};

}  // namespace studio
