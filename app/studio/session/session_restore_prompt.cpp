#include "session/session_restore_prompt.h"

#include <QDir>
#include <QMessageBox>
#include <QPushButton>
#include <memory>

#include "document/document.h"
#include "session/session_keeper.h"

namespace studio {

SessionRestorePrompt::SessionRestorePrompt(Document* document, SessionKeeper* keeper, QWidget* window)
    : QObject(window), document_(document), keeper_(keeper), window_(window) {}

void SessionRestorePrompt::offer() {
    if (policy_ == Policy::Skip) {
        keeper_->skip();
        return;
    }
    const std::shared_ptr<const SessionState> session = keeper_->pendingSession();
    if (!session) return;
    const QString path = session->resultPath;
    const QString shown = QDir::toNativeSeparators(path);
    if (policy_ == Policy::Accept) {
        keeper_->restore(*session);
        emit notice(tr("Restored the session of %1").arg(shown));
        emit restored(path);
        return;
    }
    const int poses = session->posesUnsaved ? session->poses.size() : -1;
    QString what = tr("the edited weights");
    if (!session->edits.empty()) what += tr(", %n local edit(s)", nullptr, static_cast<int>(session->edits.size()));
    if (!session->handles.empty()) what += tr(", %1 pinned handle(s)").arg(session->handles.size());
    if (poses >= 0) what += tr(" and the unsaved pose library (%1 pose(s))").arg(poses);
    auto* box = new QMessageBox(QMessageBox::Question, tr("Restore the session?"),
                                tr("SparseDG Studio did not close cleanly while %1 was open. Restore %2?").arg(shown, what),
                                QMessageBox::NoButton, window_);
    box->setObjectName(QStringLiteral("restoreSessionBox"));
    QPushButton* restore = box->addButton(tr("Restore"), QMessageBox::AcceptRole);
    restore->setObjectName(QStringLiteral("restoreSessionButton"));
    box->addButton(tr("Discard"), QMessageBox::DestructiveRole)->setObjectName(QStringLiteral("discardSessionButton"));
    box->setDefaultButton(restore);
    box->setAttribute(Qt::WA_DeleteOnClose);
    const auto result = document_->result();
    connect(box, &QMessageBox::buttonClicked, this, [this, box, restore, result, session](QAbstractButton* button) {
        if (document_->result() != result) return;  // another result opened meanwhile
        if (button == restore) {
            keeper_->restore(*session);
            emit restored(session->resultPath);
        } else {
            keeper_->discard();
        }
        box->close();
    });
    box->open();  // window-modal, does not block
}

}  // namespace studio
