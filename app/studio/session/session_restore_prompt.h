#pragma once
// What happens when an opened result has a session left by a crash or kill: a Restore / Discard
// box (objectName "restoreSessionBox", window-modal, non-blocking), restore without asking
// (--restore), or nothing (--no-restore: the session is left untouched).
#include <QObject>
#include <QString>

class QWidget;

namespace studio {

class Document;
class SessionKeeper;

class SessionRestorePrompt : public QObject {
    Q_OBJECT
public:
    enum class Policy { Ask, Accept, Skip };

    SessionRestorePrompt(Document* document, SessionKeeper* keeper, QWidget* window);
    void setPolicy(Policy policy) { policy_ = policy; }

    // After a result opened: offers its pending session, if it has one, as the policy says.
    void offer();

signals:
    void restored(const QString& resultPath);
    void notice(const QString& message);

private:
    Document* document_;
    SessionKeeper* keeper_;
    QWidget* window_;
    Policy policy_ = Policy::Ask;
};

}  // namespace studio
