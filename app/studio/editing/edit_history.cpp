#include "editing/edit_history.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "document/document.h"

namespace studio {

namespace {

class EditCommand : public QUndoCommand {
public:
    EditCommand(EditHistory* history, EditState before, EditState after, const QString& label)
        : QUndoCommand(label), history_(history), before_(std::move(before)), after_(std::move(after)) {}
    void undo() override { history_->apply(before_); }
    void redo() override {
        // QUndoStack::push calls redo(): the edit has already happened then.
        if (pushed_) history_->apply(after_);
        pushed_ = true;
    }

private:
    EditHistory* history_;
    EditState before_, after_;
    bool pushed_ = false;
};

}  // namespace

EditHistory::EditHistory(Document* document, QObject* parent)
    : QObject(parent), document_(document), stack_(new QUndoStack(this)) {
    committed_ = current();
    connect(document_, &Document::resultChanged, this, [this]() {
        stack_->clear();
        if (depth_ > 0) {
            depth_ = 0;
            emit gestureChanged(false);
        }
        committed_ = current();
    });
    connect(document_, &Document::weightsChanged, this, [this](int component) {
        onDocumentEdited(component >= 0 ? tr("weight of component %1").arg(component) : tr("weights"));
    });
    connect(document_, &Document::localEditsChanged, this, [this]() { onDocumentEdited(tr("local edits")); });
    connect(document_, &Document::handlesChanged, this, [this]() { onDocumentEdited(tr("handles")); });
}

EditState EditHistory::current() const { return EditState{document_->editedPose(), document_->handles()}; }

void EditHistory::beginGesture() {
    if (depth_++ == 0) emit gestureChanged(true);
}

void EditHistory::endGesture(const QString& label) {
    if (depth_ == 0) return;
    if (--depth_ > 0) return;
    record(label);
    emit gestureChanged(false);
}

void EditHistory::perform(const QString& label, const std::function<void()>& edit) {
    beginGesture();
    edit();
    endGesture(label);
}

void EditHistory::apply(const EditState& state) {
    applying_ = true;
    document_->setEditedPose(state.pose);
    document_->setHandles(state.handles);
    applying_ = false;
    committed_ = current();
}

void EditHistory::onDocumentEdited(const QString& label) {
    if (applying_ || depth_ > 0) return;
    record(label);
}

void EditHistory::record(const QString& label) {
    EditState after = current();
    if (after == committed_) return;
    // A state of another result (the weights' size differs) is no step: the stack was cleared.
    if (after.pose.weights.size() == committed_.pose.weights.size()) {
        stack_->push(new EditCommand(this, committed_, after, label));
    }
    committed_ = std::move(after);
}

}  // namespace studio
