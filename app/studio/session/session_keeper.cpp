#include "session/session_keeper.h"

#include <QDir>
#include <QFileInfo>
#include <QTimer>

#include "document/document.h"

namespace studio {

SessionKeeper::SessionKeeper(Document* document, QObject* parent)
    : QObject(parent), document_(document), timer_(new QTimer(this)) {
    timer_->setSingleShot(true);
    timer_->setInterval(kWriteDelayMs);
    connect(timer_, &QTimer::timeout, this, &SessionKeeper::flush);
    connect(document_, &Document::resultChanged, this, &SessionKeeper::onResultChanged);
    connect(document_, &Document::weightsChanged, this, &SessionKeeper::schedule);
    connect(document_, &Document::localEditsChanged, this, &SessionKeeper::schedule);
    connect(document_, &Document::handlesChanged, this, &SessionKeeper::schedule);
    connect(document_, &Document::poseLibraryChanged, this, &SessionKeeper::schedule);
    connect(document_, &Document::stateChanged, this, &SessionKeeper::onPathMaybeChanged);
}

void SessionKeeper::follow(const QString& path) {
    // The user moved on from the previous result deliberately: its session is of no more use.
    if (!path_.isEmpty() && path_ != path && !held_) removeSessionFile(path_);
    timer_->stop();
    path_ = path;
    held_ = !path_.isEmpty() && QFileInfo::exists(sessionFilePath(path_));
}

void SessionKeeper::onResultChanged() {
    const QString path = document_->hasResult() && !document_->resultPath().isEmpty()
                             ? QDir::cleanPath(QFileInfo(document_->resultPath()).absoluteFilePath())
                             : QString();
    // Re-analysed for another sequence (same decomposition, same file): the same session.
    const bool same = result_ && document_->result() && result_->decomposition == document_->result()->decomposition &&
                      path == path_;
    result_ = document_->result();
    if (!same) follow(path);
}

void SessionKeeper::onPathMaybeChanged() {
    if (!document_->hasResult()) return;
    const QString path = document_->resultPath().isEmpty()
                             ? QString()
                             : QDir::cleanPath(QFileInfo(document_->resultPath()).absoluteFilePath());
    if (path == path_) {
        schedule();  // e.g. saved: the library may no longer need keeping
        return;
    }
    // Saved under another name: the session moves with the result (overwriting any other's).
    if (!path_.isEmpty() && !held_) removeSessionFile(path_);
    path_ = path;
    held_ = false;
    schedule();
}

void SessionKeeper::schedule() {
    if (path_.isEmpty() || held_ || timer_->isActive()) return;
    timer_->start();
}

bool SessionKeeper::isWaiting() const { return timer_->isActive(); }

bool SessionKeeper::worthKeeping() const {
    return document_->hasResult() &&
           (!document_->weights().isZero(0.0) || !document_->localEdits().empty() || !document_->handles().empty() ||
            document_->posesUnsaved());
}

void SessionKeeper::flush() {
    timer_->stop();
    if (path_.isEmpty() || held_) return;
    if (!worthKeeping()) {
        removeSessionFile(path_);
        return;
    }
    SessionState state;
    state.resultPath = path_;
    state.vertexCount = static_cast<int>(document_->result()->decomposition->reference.rows());
    state.weights = document_->weights();
    state.edits = document_->localEdits();
    state.handles = document_->handles();
    state.posesUnsaved = document_->posesUnsaved();
    state.poses = document_->poseLibrary();
    try {
        writeSessionFile(state);
        emit sessionWritten(sessionFilePath(path_));
    } catch (const std::exception& e) {
        emit notice(tr("Could not keep the session: %1").arg(QString::fromStdString(e.what())));
    }
}

std::shared_ptr<const SessionState> SessionKeeper::pendingSession() {
    if (!held_ || path_.isEmpty() || !document_->hasResult()) return nullptr;
    QString problem;
    std::shared_ptr<const SessionState> state = readSessionFile(path_, &problem);
    const sdg::Decomposition& d = *document_->result()->decomposition;
    if (state && (state->weights.size() != d.componentCount() || state->vertexCount != d.reference.rows())) {
        problem = tr("the session of %1 was kept for a result with other components or vertices").arg(QDir::toNativeSeparators(path_));
        state.reset();
    }
    if (!state) {
        if (!problem.isEmpty()) emit notice(tr("A session could not be restored: %1").arg(problem));
        removeSessionFile(path_);
        held_ = false;
        schedule();
    }
    return state;
}

void SessionKeeper::restore(const SessionState& state) {
    held_ = false;
    // An edit that does not fit this result is refused with the rest (pendingSession checked K and V).
    if (!document_->setEditedPose(sdg::EditedPose{state.weights, state.edits})) document_->setWeights(state.weights);
    document_->setHandles(state.handles);
    if (state.posesUnsaved) document_->setPoseLibrary(state.poses, true);
    flush();  // the restored state is what a next crash must bring back
}

void SessionKeeper::discard() {
    if (!path_.isEmpty()) removeSessionFile(path_);
    held_ = false;
    schedule();
}

// A pending session stays held (untouched, nothing written over it); without one, edits are kept as usual.
void SessionKeeper::skip() {}

void SessionKeeper::finish() {
    timer_->stop();
    if (!path_.isEmpty() && !held_) removeSessionFile(path_);
}

}  // namespace studio
