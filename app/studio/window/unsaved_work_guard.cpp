#include "window/unsaved_work_guard.h"

#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QWidget>

#include "document/document.h"
#include "document/file_controller.h"
#include "jobs/background_job.h"

namespace studio {

UnsavedWorkGuard::UnsavedWorkGuard(Document* document, FileController* files, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), files_(files), parent_(dialogParent) {
    question_ = [this](const QString& title, const QString& text) {
        const auto answer = QMessageBox::question(parent_, title, text, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                                  QMessageBox::Save);
        return answer == QMessageBox::Save ? Answer::Save : answer == QMessageBox::Discard ? Answer::Discard : Answer::Cancel;
    };
    connect(files_, &FileController::resultSaved, this, [this]() {
        if (!pending_) return;
        const std::function<void()> proceed = std::move(pending_->proceed);
        pending_.reset();
        proceed();
    });
    connect(files_->job(), &BackgroundJob::failed, this, &UnsavedWorkGuard::giveUp);
    connect(files_->job(), &BackgroundJob::cancelled, this, &UnsavedWorkGuard::giveUp);
}

void UnsavedWorkGuard::giveUp() {
    if (!pending_) return;
    const PendingSave pending = std::move(*pending_);
    pending_.reset();
    if (pending.keptPose) document_->setPoseLibrary(pending.libraryBefore, pending.libraryWasUnsaved);
}

QStringList UnsavedWorkGuard::unsavedParts() const {
    QStringList parts;
    if (document_->resultUnsaved()) parts << tr("the result is not saved");
    if (document_->posesUnsaved()) parts << tr("the pose library has changes");
    const int edits = static_cast<int>(document_->localEdits().size());
    if (edits > 0) parts << (edits == 1 ? tr("the edited pose has 1 local edit") : tr("the edited pose has %1 local edits").arg(edits));
    const int handles = static_cast<int>(document_->handles().size());
    if (handles > 0) parts << (handles == 1 ? tr("1 handle is pinned") : tr("%1 handles are pinned").arg(handles));
    return parts;
}

QString UnsavedWorkGuard::editedPoseName() const {
    const QString base = tr("edited pose");
    QString name = base;
    for (int n = 2; document_->poseLibrary().find(name.toStdString()) >= 0; ++n) name = QStringLiteral("%1 %2").arg(base).arg(n);
    return name;
}

void UnsavedWorkGuard::proceedWhenSafe(const QString& doing, const std::function<void()>& proceed) {
    if (safeNow(doing, proceed)) proceed();
}

bool UnsavedWorkGuard::safeNow(const QString& doing, std::function<void()> afterSave) {
    if (!document_->isUnsaved()) return true;
    if (pending_) return false;  // an earlier answer's save is still running
    const bool keepPose = !document_->localEdits().empty() || !document_->handles().empty();
    const QString file = document_->resultPath().isEmpty() ? tr("the result")
                                                           : QDir::toNativeSeparators(QFileInfo(document_->resultPath()).fileName());
    QString text = tr("Unsaved work in %1: %2.\n\nSave it before %3?").arg(file, unsavedParts().join(QStringLiteral("; ")), doing);
    if (keepPose)
        text += QStringLiteral("\n\n") + tr("Save keeps the edited pose in the pose library as \"%1\" and saves the result with it.")
                                             .arg(editedPoseName());
    switch (question_(tr("Unsaved work"), text)) {
        case Answer::Cancel:
            return false;
        case Answer::Discard:
            return true;
        case Answer::Save:
            break;
    }
    pending_ = PendingSave{std::move(afterSave), keepPose, document_->poseLibrary(), document_->posesUnsaved()};
    if (keepPose) {
        const QString problem = document_->savePose(editedPoseName());
        if (!problem.isEmpty()) {
            pending_.reset();
            QMessageBox::warning(parent_, tr("Unsaved work"), tr("The edited pose could not be kept: %1").arg(problem));
            return false;
        }
    }
    emit saveRequested();
    if (!files_->job()->isRunning()) giveUp();  // no file chosen
    return false;
}

}  // namespace studio
