#pragma once
// The studio's file jobs: opening a sequence (a folder of frames or any file an importer of the
// core's registry reads), opening, saving and exporting results, each on the file BackgroundJob
// (one at a time). It changes the Document and says what happened through signals; the main
// window reacts (view mode, camera, recent files, status bar). What a path is, is decided by
// content: a SparseDG result (sdg::isResultFile), else whatever the importer registry takes.
#include <QObject>
#include <QString>

#include "sparsedg/model/decomposition.h"

namespace studio {

class BackgroundJob;
class Document;

class FileController : public QObject {
    Q_OBJECT
public:
    FileController(Document* document, QObject* parent = nullptr);
    ~FileController() override;

    BackgroundJob* job() const { return job_; }

    // Whether `path` is worth offering to openPath (drag and drop): a folder, or a file whose
    // extension some importer lists or that is a result. Cheap apart from results' content.
    static bool canOpen(const QString& path);
    // Filters for the file dialogs, from the importer registry.
    static QString openFileFilter();
    static QString resultFileFilter();
    static QString frameFolderDialogTitle();

public slots:
    void openPath(const QString& path);  // result file, folder, animation file, frame file (its folder)
    void openSequence(const QString& path);  // a folder of frames or an animation file
    void openExample();
    void openResultFile(const QString& path);
    void saveResultFile(const QString& path);
    bool exportPoseObj(const QString& path);         // synchronous: one pose
    void exportAnimationObj(const QString& folder);  // the reconstructed frames, in the background
    // Synchronous: every pose of the library as folder/<name>.obj (sdg::exportPoseLibrary);
    // returns the number of files written, -1 on failure (reported).
    int exportPoseLibrary(const QString& folder);

signals:
    // Before a sequence or result replaces what is open: stop what belongs to the old one.
    void aboutToOpen();
    // The sequence is in the document (`path`: its folder or file).
    void sequenceOpened(const QString& path);
    // A loaded result's settings, just before the result goes into the document.
    void resultSettingsLoaded(const sdg::DecompositionSettings& settings);
    void resultOpened(const QString& path);
    void resultSaved(const QString& path);
    void animationExported(const QString& folder, int frames);
    void poseExported(const QString& path);
    void poseLibraryExported(const QString& folder, int poses);
    void errorReported(const QString& title, const QString& message);

private:
    Document* document_;
    BackgroundJob* job_;
    QString errorTitle_;  // how a failure of the current job is reported
    QString errorText_;
};

}  // namespace studio
