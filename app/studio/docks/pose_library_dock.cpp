#include "docks/pose_library_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>
#include <algorithm>

#include "document/document.h"

namespace studio {

PoseLibraryDock::PoseLibraryDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Pose library"), parent), document_(document) {
    setObjectName(QStringLiteral("poseLibraryDock"));
    auto* body = new QWidget(this);

    name_ = new QLineEdit(body);
    name_->setObjectName(QStringLiteral("poseNameEdit"));
    name_->setPlaceholderText(tr("Name of the pose"));
    save_ = new QPushButton(tr("Save pose"), body);
    save_->setObjectName(QStringLiteral("savePoseButton"));
    save_->setToolTip(tr("Save the edited pose (its weights and local edits) under this name (in the result file when the "
                         "result is saved)"));
    list_ = new QListWidget(body);
    list_->setObjectName(QStringLiteral("poseList"));
    list_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
    apply_ = new QPushButton(tr("Apply"), body);
    apply_->setObjectName(QStringLiteral("applyPoseButton"));
    apply_->setToolTip(tr("Make this pose the edited pose: its weights and its local edits (double-click does the same)"));
    rename_ = new QPushButton(tr("Rename"), body);
    rename_->setObjectName(QStringLiteral("renamePoseButton"));
    delete_ = new QPushButton(tr("Delete"), body);
    delete_->setObjectName(QStringLiteral("deletePoseButton"));
    export_ = new QPushButton(tr("Export all as OBJ..."), body);
    export_->setObjectName(QStringLiteral("exportPosesButton"));
    export_->setToolTip(tr("Write every saved pose as <name>.obj into a folder"));
    message_ = new QLabel(body);
    message_->setObjectName(QStringLiteral("poseMessage"));
    message_->setWordWrap(true);

    auto* saveRow = new QHBoxLayout;
    saveRow->addWidget(name_, 1);
    saveRow->addWidget(save_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(apply_);
    buttons->addWidget(rename_);
    buttons->addWidget(delete_);
    auto* layout = new QVBoxLayout(body);
    layout->addLayout(saveRow);
    layout->addWidget(list_, 1);
    layout->addLayout(buttons);
    layout->addWidget(export_);
    layout->addWidget(message_);
    setWidget(body);

    connect(save_, &QPushButton::clicked, this, &PoseLibraryDock::saveCurrentPose);
    connect(name_, &QLineEdit::returnPressed, this, &PoseLibraryDock::saveCurrentPose);
    connect(name_, &QLineEdit::textChanged, this, &PoseLibraryDock::updateButtons);
    connect(apply_, &QPushButton::clicked, this, &PoseLibraryDock::applyCurrentPose);
    connect(list_, &QListWidget::itemDoubleClicked, this, &PoseLibraryDock::applyCurrentPose);
    connect(rename_, &QPushButton::clicked, this, &PoseLibraryDock::renameCurrentPose);
    connect(delete_, &QPushButton::clicked, this, &PoseLibraryDock::deleteCurrentPose);
    connect(export_, &QPushButton::clicked, this, &PoseLibraryDock::exportRequested);
    connect(list_, &QListWidget::currentRowChanged, this, &PoseLibraryDock::updateButtons);
    connect(list_, &QListWidget::itemChanged, this, &PoseLibraryDock::onItemEdited);
    // Queued: a rename arrives from the list's own itemChanged, which must not clear the list.
    connect(document_, &Document::poseLibraryChanged, this, &PoseLibraryDock::rebuild, Qt::QueuedConnection);
    connect(document_, &Document::resultChanged, this, [this]() {
        showMessage(QString(), false);
        updateButtons();
    });
    rebuild();
}

QString PoseLibraryDock::message() const { return message_->text(); }

int PoseLibraryDock::currentPose() const { return list_->currentRow(); }

void PoseLibraryDock::showMessage(const QString& text, bool problem) {
    message_->setText(text);
    message_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QString());
}

void PoseLibraryDock::rebuild() {
    rebuilding_ = true;
    int current = list_->currentRow();
    if (!select_.isEmpty()) current = document_->poseLibrary().find(select_.toStdString());
    select_.clear();
    list_->clear();
    for (const sdg::NamedPose& pose : document_->poseLibrary().poses()) {
        auto* item = new QListWidgetItem(QString::fromStdString(pose.name), list_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        // A pose with local edits: a marker beside the (editable) name, and how many.
        if (!pose.edits.empty()) {
            item->setIcon(style()->standardIcon(QStyle::SP_FileDialogDetailedView));
            item->setToolTip(tr("%n local edit(s) on top of the weights", nullptr, static_cast<int>(pose.edits.size())));
        }
    }
    if (list_->count() > 0) list_->setCurrentRow(std::min(std::max(current, 0), list_->count() - 1));
    rebuilding_ = false;
    updateButtons();
}

void PoseLibraryDock::updateButtons() {
    const bool result = document_->hasResult();
    const bool selected = result && list_->currentRow() >= 0;
    save_->setEnabled(result && !name_->text().trimmed().isEmpty());
    save_->setText(document_->poseLibrary().find(name_->text().toStdString()) >= 0 ? tr("Replace pose") : tr("Save pose"));
    name_->setEnabled(result);
    apply_->setEnabled(selected);
    rename_->setEnabled(selected);
    delete_->setEnabled(selected);
    export_->setEnabled(result && !document_->poseLibrary().empty());
}

void PoseLibraryDock::saveCurrentPose() {
    const QString name = name_->text();
    const bool replacing = document_->poseLibrary().find(name.toStdString()) >= 0;
    const QString problem = document_->savePose(name);
    if (!problem.isEmpty()) {
        showMessage(problem, true);
        return;
    }
    select_ = name;  // when the list is rebuilt
    name_->clear();
    showMessage(replacing ? tr("Replaced \"%1\" (unsaved until the result is saved).").arg(name)
                   : tr("Saved \"%1\" (unsaved until the result is saved).").arg(name),
         false);
}

void PoseLibraryDock::applyCurrentPose() {
    const int index = list_->currentRow();
    if (index < 0) return;
    document_->applyPose(index);
    const int edits = static_cast<int>(document_->poseLibrary().at(index).edits.size());
    showMessage(edits ? tr("Applied \"%1\" (%n local edit(s)).", nullptr, edits).arg(list_->item(index)->text())
                      : tr("Applied \"%1\".").arg(list_->item(index)->text()),
                false);
}

void PoseLibraryDock::renameCurrentPose() {
    QListWidgetItem* item = list_->currentItem();
    if (item) list_->editItem(item);
}

void PoseLibraryDock::deleteCurrentPose() {
    const int index = list_->currentRow();
    if (index < 0) return;
    const QString name = list_->item(index)->text();
    const QString problem = document_->removePose(index);
    showMessage(problem.isEmpty() ? tr("Deleted \"%1\".").arg(name) : problem, !problem.isEmpty());
}

void PoseLibraryDock::onItemEdited(QListWidgetItem* item) {
    if (rebuilding_) return;
    const int index = list_->row(item);
    const QString problem = document_->renamePose(index, item->text());
    if (!problem.isEmpty()) {
        showMessage(problem, true);
        QMetaObject::invokeMethod(this, &PoseLibraryDock::rebuild, Qt::QueuedConnection);  // the old name back
        return;
    }
    select_ = item->text();
    showMessage(QString(), false);
}

}  // namespace studio
