#pragma once
// The File menu: new, open (folder, file, example, recent), add a sequence, save, the OBJ and glTF
// exports and quit, with their file dialogs. The dialogs start next to the input with a name
// from it (ExportPaths); what would replace the document asks first about unsaved work
// (UnsavedWorkGuard); the work itself is the FileController's.
#include <QObject>
#include <QString>
#include <QStringList>

#include "document/export_paths.h"

class QAction;
class QMenu;
class QWidget;

namespace studio {

class Document;
class FileController;
class UnsavedWorkGuard;

class FileActions : public QObject {
    Q_OBJECT
public:
    // `dialogParent`: the window the dialogs belong to (also what Quit closes).
    FileActions(Document* document, FileController* files, UnsavedWorkGuard* guard, QWidget* dialogParent);

    void addTo(QMenu* fileMenu);
    void updateEnabled(bool hasSequence, bool hasResult, bool hasPoses);

    ExportPaths& exportPaths() { return exportPaths_; }
    const ExportPaths& exportPaths() const { return exportPaths_; }
    QStringList recentFiles() const;
    QAction* exportPoseAction() const { return exportPose_; }
    QAction* exportGltfComponentsAction() const { return exportGltfComponents_; }
    QAction* newAction() const { return new_; }
    QAction* quitAction() const { return quit_; }
    QMenu* recentMenu() const { return recentMenu_; }
    void addRecentFile(const QString& path);

signals:
    // What a finished export or save says in the status bar, for how long.
    void notice(const QString& message, int milliseconds);

public slots:
    void saveResult();    // to its file; asks for one when it has none
    void saveResultAs();
    void exportPoseLibraryToChosenFolder();

private:
    QAction* action(const QString& text, const QKeySequence& shortcut, void (FileActions::*slot)());
    void openSequenceFolderDialog();
    void addSequenceFolderDialog();
    void openFileDialog();
    void exportPoseDialog();
    void exportAnimationDialog();
    void exportGltfComponentsDialog();
    void exportGltfAnimationDialog();
    void exportGltfPosesDialog();
    // A save dialog starting at exportPaths_'s suggestion; "" when cancelled. `extension` is
    // appended when the chosen name has none.
    QString askSavePath(const QString& title, const QString& what, const QString& extension, const QString& filter);
    QString askFolder(const QString& title);
    void rebuildRecentMenu();
    // Opens `path` (FileController::openPath; openSequence when `asSequence`) once unsaved work
    // is saved or discarded.
    void openWhenSafe(const QString& path, bool asSequence = false);
    // Which mesh or animation of a scene file to open: a non-modal chooser ("importChoiceDialog").
    void askImportChoice(const QString& path, const QString& what, const QStringList& choices);

    Document* document_;
    FileController* files_;
    UnsavedWorkGuard* guard_;
    QWidget* parent_;
    ExportPaths exportPaths_;

    QAction* new_;
    QAction* openSequence_;
    QAction* addSequence_;
    QAction* openExample_;
    QAction* openFile_;
    QAction* save_;
    QAction* saveAs_;
    QAction* exportPose_;
    QAction* exportAnimation_;
    QAction* exportGltfComponents_;
    QAction* exportGltfAnimation_;
    QAction* exportGltfPoses_;
    QAction* quit_;
    QMenu* recentMenu_ = nullptr;
};

}  // namespace studio
