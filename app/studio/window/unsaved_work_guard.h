#pragma once
// The one rule for unsaved work (Document::isUnsaved: a result not saved, pose library changes,
// local edits or handles): whatever would replace or close the document (Open, Open Recent, a
// drop, New, Quit) goes through proceedWhenSafe, which asks Save / Discard / Cancel while the
// document holds unsaved work. Save puts an edited pose with local edits or handles into the pose
// library (the result file has no place for them otherwise), saves the result (asking for a file
// when it has none) and goes on once it is saved; Discard goes on at once; Cancel, a save dialog
// cancelled or a failed save leave everything as it was. The question is a function, so that a
// test answers it without a dialog.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>

#include "sparsedg/core/pose_library.h"

class QWidget;

namespace studio {

class Document;
class FileController;

class UnsavedWorkGuard : public QObject {
    Q_OBJECT
public:
    enum class Answer { Save, Discard, Cancel };
    // Asked with the window title and the text; the default shows a modal QMessageBox.
    using Question = std::function<Answer(const QString& title, const QString& text)>;

    // `dialogParent`: the window the question belongs to.
    UnsavedWorkGuard(Document* document, FileController* files, QWidget* dialogParent);

    void setQuestion(Question question) { question_ = std::move(question); }
    // Runs `proceed` now when nothing is unsaved, else after the user's answer (see above).
    // `doing` completes "Save it before ...", e.g. "opening frames" or "quitting".
    void proceedWhenSafe(const QString& doing, const std::function<void()>& proceed);
    // The same as a question: true when one may go on now (nothing unsaved, or Discard); false on
    // Cancel and on Save, where `afterSave` runs once the result is saved.
    bool safeNow(const QString& doing, std::function<void()> afterSave);
    // What is unsaved, one phrase each ("the result is not saved", "2 local edits", ...).
    QStringList unsavedParts() const;
    // The name under which Save keeps the edited pose ("edited pose", "edited pose 2", ...).
    QString editedPoseName() const;

signals:
    // Save was chosen: save the result to its file (or ask for one). The guard goes on when
    // FileController::resultSaved follows, and gives up when no save starts or it fails.
    void saveRequested();

private:
    Document* document_;
    FileController* files_;
    QWidget* parent_;
    Question question_;
    // What waits for the save that Save started, and the pose library to put back if it fails.
    struct PendingSave {
        std::function<void()> proceed;
        bool keptPose = false;
        sdg::PoseLibrary libraryBefore;
        bool libraryWasUnsaved = false;
    };
    std::optional<PendingSave> pending_;
    void giveUp();  // the save did not happen: the library as it was
};

}  // namespace studio
