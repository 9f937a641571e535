#pragma once
// Keeps the session file (session_file.h) of the open result up to date: after an edit of the
// edited pose (weights, local edits), the handles or the pose library it is written within
// kWriteDelayMs (at most once per that interval while editing), and removed when nothing would be
// lost (rest pose without local edits, no handles, library saved) and on a clean close. A session found when a result is opened is left alone
// until the main window has offered it (restore / discard) or was told to skip the offer; after
// a skip, nothing is written over it (a scripted run does not overwrite the user's session).
#include <QObject>
#include <QString>
#include <memory>

#include "session/session_file.h"

class QTimer;

namespace studio {

class Document;
struct ResultBundle;

class SessionKeeper : public QObject {
    Q_OBJECT
public:
    static constexpr int kWriteDelayMs = 2000;

    explicit SessionKeeper(Document* document, QObject* parent = nullptr);

    // The session left by an earlier run for the open result, if one waits to be offered.
    // Sessions that cannot apply to the result (other K or vertex count, damaged) are removed.
    std::shared_ptr<const SessionState> pendingSession();
    // The pending session's edited pose (weights and local edits), handles and unsaved library go
    // into the document.
    void restore(const SessionState& state);
    void discard();  // removes the pending session
    void skip();     // leaves a pending session untouched: nothing is written over it for this result

    // Clean close: the session of the open result is removed.
    void finish();
    // Writes (or removes) the session now instead of at the timer.
    void flush();
    bool isWaiting() const;  // a write is scheduled

signals:
    void sessionWritten(const QString& file);
    void notice(const QString& message);  // a write failed, a session was unusable

private:
    void onResultChanged();
    void onPathMaybeChanged();
    void schedule();
    bool worthKeeping() const;
    void follow(const QString& path);

    Document* document_;
    QTimer* timer_;
    QString path_;  // the result the session is about (empty: no file, nothing kept)
    std::shared_ptr<const ResultBundle> result_;
    bool held_ = false;  // a session of an earlier run is pending or was skipped: do not touch it
};

}  // namespace studio
