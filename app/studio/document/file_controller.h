#pragma once
// The studio's file jobs: opening a sequence (a folder of frames or any file an importer of the
// core's registry reads), opening, saving and exporting results, each on the file BackgroundJob
// (one at a time). It changes the Document and says what happened through signals; the main
// window reacts (view mode, camera, recent files, status bar). What a path is, is decided by
// content: a SparseDG result (sdg::isResultFile), else whatever the importer registry takes.
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <string>
#include <utility>
#include <vector>
#include <QStringList>

#include "sparsedg/io/importer.h"
#include "sparsedg/decompose/decomposition.h"

namespace studio {

class BackgroundJob;
class Document;

// What File > Export as glTF writes (sparsedg/gltf/gltf_export.h): the components as morph
// targets with the frames' weights animated, or the reconstructed frames, exact.
enum class GltfContent { Components, Animation };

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
    // A folder of frames or an animation file; `options` choose within a scene file.
    void openSequence(const QString& path, const sdg::ImportOptions& options = {});
    // The answer to importChoiceNeeded: opens the scene again with that mesh or animation.
    void chooseImport(const QString& choice);
    // Appends a sequence (a folder of frames or an animation file with the open one's mesh) to
    // the open training set; the next decomposition runs on all of them. Opens it when none is.
    void addSequence(const QString& path);
    void openExample();
    // File > New: the sequence and the result closed (an empty document); a running file job is cancelled.
    void closeDocument();
    void openResultFile(const QString& path);
    void saveResultFile(const QString& path);
    bool exportPoseObj(const QString& path);         // synchronous: one pose
    void exportAnimationObj(const QString& folder);  // the reconstructed frames, in the background
    // A .glb or .gltf (+ .bin), in the background; the frame rate is glTF's default for frames
    // without one (kDefaultFramesPerSecond).
    void exportGltf(const QString& path, studio::GltfContent content);

public:
    // Named poses (weights for the result's components) as morph targets, in the background
    // (File > Export as glTF > Pose Library).
    void exportGltfPoses(const QString& path, std::vector<std::pair<std::string, sdg::EditedPose>> poses);
    // Synchronous: every pose of the library as folder/<name>.obj (sdg::exportPoseLibrary);
    // returns the number of files written, -1 on failure (reported).
    int exportPoseLibrary(const QString& folder);

signals:
    // Before a sequence or result replaces what is open: stop what belongs to the old one.
    void aboutToOpen();
    // The sequence is in the document (`path`: its folder or file).
    void sequenceOpened(const QString& path);
    // A sequence was appended to the training set (`path`: its folder or file).
    void sequenceAdded(const QString& path);
    // A loaded result's settings, just before the result goes into the document.
    void resultSettingsLoaded(const sdg::DecompositionSettings& settings);
    void resultOpened(const QString& path);
    void resultSaved(const QString& path);
    void animationExported(const QString& folder, int frames);
    void poseExported(const QString& path);
    // `linearisationErms`: the blend's E_rms against the reconstruction (0 when exact).
    void gltfExported(const QString& path, int targets, bool exact, double linearisationErms);
    void poseLibraryExported(const QString& folder, int poses);
    void errorReported(const QString& title, const QString& message);
    // A scene file has several animated meshes or animations: the window asks which
    // (`what`: "mesh" or "animation") and answers with chooseImport.
    void importChoiceNeeded(const QString& path, const QString& what, const QStringList& choices);

private:
    Document* document_;
    BackgroundJob* job_;
    QString errorTitle_;  // how a failure of the current job is reported
    QString errorText_;
    // The scene waiting for a choice, and what was already chosen.
    QString pendingPath_;
    sdg::ImportOptions pendingOptions_;
    sdg::ImportChoiceError::Element pendingElement_ = sdg::ImportChoiceError::Element::Mesh;
};

}  // namespace studio
