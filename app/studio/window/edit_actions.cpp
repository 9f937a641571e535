#include "window/edit_actions.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>
#include <QToolBar>
#include <QUndoStack>
#include <QWidget>

#include "document/document.h"
#include "editing/drag_tool.h"
#include "editing/edit_history.h"
#include "sparsedg/fit/local_editor.h"
#include "view/scene_controller.h"

namespace studio {

namespace {

// The Falloff box: its minimum is "Auto" (the reach from the data, DragTool::kAutoFalloff), one
// step up "weights only" (0), then the override radius.
class FalloffSpinBox : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;
    static constexpr double kAutoValue = -0.05;

protected:
    QString textFromValue(double value) const override {
        if (value < 0) return EditActions::tr("Auto");
        if (value == 0) return EditActions::tr("weights only");
        return QDoubleSpinBox::textFromValue(value);
    }
    double valueFromText(const QString& text) const override {
        const QString t = text.trimmed();
        if (t.compare(EditActions::tr("Auto"), Qt::CaseInsensitive) == 0) return kAutoValue;
        if (t.compare(EditActions::tr("weights only"), Qt::CaseInsensitive) == 0) return 0;
        return QDoubleSpinBox::valueFromText(t);
    }
    QValidator::State validate(QString& text, int& pos) const override {
        const QString t = text.trimmed();
        for (const QString& word : {EditActions::tr("Auto"), EditActions::tr("weights only")}) {
            if (word.compare(t, Qt::CaseInsensitive) == 0) return QValidator::Acceptable;
            if (word.startsWith(t, Qt::CaseInsensitive)) return QValidator::Intermediate;
        }
        return QDoubleSpinBox::validate(text, pos);
    }
};

}  // namespace

EditActions::EditActions(Document* document, EditHistory* history, DragTool* dragTool, SceneController* scene, QWidget* parent)
    : QObject(parent), document_(document), history_(history), drag_(dragTool), scene_(scene) {
    resetPose_ = new QAction(tr("&Reset Pose"), parent);
    resetPose_->setObjectName(QStringLiteral("resetPoseAction"));
    resetPose_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    resetPose_->setToolTip(tr("The rest pose: every weight 0 and no local edits (Ctrl+R)"));
    connect(resetPose_, &QAction::triggered, this,
            [this]() { history_->perform(tr("reset pose"), [this]() { document_->resetPose(); }); });
    clearEdits_ = new QAction(tr("Clear &Local Edits"), parent);
    clearEdits_->setObjectName(QStringLiteral("clearLocalEditsAction"));
    clearEdits_->setToolTip(tr("Remove the Drag tool's local edits from the edited pose; the weights stay"));
    connect(clearEdits_, &QAction::triggered, this,
            [this]() { history_->perform(tr("clear local edits"), [this]() { document_->clearLocalEdits(); }); });
    weightsFromFrame_ = new QAction(tr("Weights from Current &Frame"), parent);
    weightsFromFrame_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F));
    connect(weightsFromFrame_, &QAction::triggered, this, [this]() {
        const int frame = scene_->frame();
        history_->perform(tr("weights from frame %1").arg(frame), [this, frame]() { document_->setWeightsFromFrame(frame); });
    });

    undo_ = new QAction(tr("&Undo"), parent);
    undo_->setObjectName(QStringLiteral("undoAction"));
    undo_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    connect(undo_, &QAction::triggered, this, [this]() {
        if (!history_->inGesture()) history_->stack()->undo();
    });
    redo_ = new QAction(tr("&Redo"), parent);
    redo_->setObjectName(QStringLiteral("redoAction"));
    redo_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    connect(redo_, &QAction::triggered, this, [this]() {
        if (!history_->inGesture()) history_->stack()->redo();
    });
    connect(history_->stack(), &QUndoStack::indexChanged, this, &EditActions::updateUndo);
    connect(history_, &EditHistory::gestureChanged, this, &EditActions::updateUndo);

    dragTool_ = new QAction(tr("&Drag Tool"), parent);
    dragTool_->setObjectName(QStringLiteral("dragToolAction"));
    dragTool_->setCheckable(true);
    dragTool_->setIconText(tr("Drag"));  // the button beside the view-mode box
    dragTool_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    dragTool_->setToolTip(tr("Drag tool (Ctrl+D): in the edited pose, press on the mesh to pin a vertex and drag it; "
                             "a local edit within the falloff follows (or the weights, with falloff 0). "
                             "Shift+click pins a vertex; right-click a handle to remove it."));
    connect(dragTool_, &QAction::toggled, this, [this](bool on) {
        if (on && document_->hasResult()) emit editedPoseRequested();
        drag_->setActive(on);  // kept while another view is shown; it acts in the edited pose
    });
    connect(drag_, &DragTool::activeChanged, this, [this](bool on) {
        const QSignalBlocker block(dragTool_);
        dragTool_->setChecked(on);
    });
    falloffBox_ = new FalloffSpinBox(parent);
    falloffBox_->setObjectName(QStringLiteral("dragFalloffBox"));
    falloffBox_->setRange(FalloffSpinBox::kAutoValue, DragTool::kMaxFalloff);
    falloffBox_->setDecimals(2);
    falloffBox_->setSingleStep(0.05);
    falloffBox_->setKeyboardTracking(false);
    const auto boxValue = [](double share) { return share < 0 ? FalloffSpinBox::kAutoValue : share; };
    falloffBox_->setValue(boxValue(drag_->falloff()));
    falloffBox_->setToolTip(tr("How far a drag reaches. Auto (the default): from the data, as far as the components that "
                               "move the pressed vertex move it (the status bar says the reach a drag used; %1 of the "
                               "diagonal until it is computed). A number overrides it, as a share of the mesh's "
                               "bounding-box diagonal: a drag is a local edit that fades out with the distance from the "
                               "handles, nothing beyond it moves. 0: weights only, the drag changes the component weights "
                               "(the whole mesh).")
                                .arg(sdg::kDragFalloff));
    connect(falloffBox_, &QDoubleSpinBox::valueChanged, drag_, &DragTool::setFalloff);
    connect(drag_, &DragTool::falloffChanged, this, [this, boxValue](double share) {
        const QSignalBlocker block(falloffBox_);
        falloffBox_->setValue(boxValue(share));
        QSettings().setValue(QStringLiteral("dragTool/reach"), share);
    });
    clearHandles_ = new QAction(tr("Remove All &Handles"), parent);
    clearHandles_->setToolTip(tr("Remove every handle: dragged targets and pins (one undo step)"));
    connect(clearHandles_, &QAction::triggered, this,
            [this]() { history_->perform(tr("remove all handles"), [this]() { document_->setHandles({}); }); });
    updateUndo();
}

void EditActions::addTo(QMenu* edit) {
    edit->addAction(undo_);
    edit->addAction(redo_);
    edit->addSeparator();
    edit->addAction(dragTool_);
    edit->addAction(clearHandles_);
    edit->addSeparator();
    edit->addAction(resetPose_);
    edit->addAction(clearEdits_);
    edit->addAction(weightsFromFrame_);
}

void EditActions::addDragControlsTo(QToolBar* toolBar) {
    toolBar->addAction(dragTool_);
    auto* falloffLabel = new QLabel(tr(" Falloff "), toolBar);
    falloffLabel->setToolTip(falloffBox_->toolTip());
    toolBar->addWidget(falloffLabel);
    toolBar->addWidget(falloffBox_);
}

void EditActions::updateEnabled(bool hasResult) {
    resetPose_->setEnabled(hasResult);
    weightsFromFrame_->setEnabled(hasResult);
    dragTool_->setEnabled(hasResult);
    clearHandles_->setEnabled(hasResult && !document_->handles().empty());
    clearEdits_->setEnabled(hasResult && !document_->localEdits().empty());
}

void EditActions::updateUndo() {
    const QUndoStack* stack = history_->stack();
    const bool free = !history_->inGesture();
    undo_->setEnabled(free && stack->canUndo());
    redo_->setEnabled(free && stack->canRedo());
    undo_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
    redo_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
}

}  // namespace studio
