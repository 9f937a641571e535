#pragma once
// What the user has open: the sequence (and the folder it came from), the current result, the
// weights of the edited pose, the Drag tool's handles, the result's pose library, whether the
// result is out of date with respect to the settings, and whether it has unsaved changes (a new
// result, or pose library changes). Only the GUI thread touches it.
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "editing/pinned_handle.h"
#include "document/result_bundle.h"
#include "sparsedg/model/pose_library.h"
#include "sparsedg/model/decomposition.h"
#include "sparsedg/core/mesh.h"

namespace studio {

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    // A new sequence. The current result stays only if it was computed on the same connectivity
    // and frame count (its per-frame errors are then recomputed by the caller); else it is dropped.
    void setSequence(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder);
    std::shared_ptr<const sdg::MeshSequence> sequence() const { return sequence_; }
    QString sequenceFolder() const { return sequenceFolder_; }
    bool hasSequence() const { return static_cast<bool>(sequence_); }

    // A new result; weights are reset to zero (the rest pose), handles removed. `path` is its
    // file, if any. The pose library becomes the decomposition's, unless the decomposition is the
    // one already open (the same result re-analysed for another sequence keeps the edited library).
    void setResult(std::shared_ptr<const ResultBundle> result, const QString& path, bool saved);
    std::shared_ptr<const ResultBundle> result() const { return result_; }
    bool hasResult() const { return static_cast<bool>(result_); }
    QString resultPath() const { return resultPath_; }
    // The result as of poseRevision `revision` is in `path`: unsaved only if the library changed since.
    void markSaved(const QString& path, int poseRevision);
    void markSaved(const QString& path) { markSaved(path, poseRevision_); }
    bool isUnsaved() const { return unsaved_ || posesUnsaved_; }
    bool posesUnsaved() const { return posesUnsaved_; }

    // The settings the user has chosen now; the result is out of date when they differ from the
    // settings it was computed with.
    void setCurrentSettings(const sdg::DecompositionSettings& settings);
    const sdg::DecompositionSettings& currentSettings() const { return currentSettings_; }
    bool isOutOfDate() const;

    // Weights of the edited pose (K entries).
    const Eigen::VectorXd& weights() const { return weights_; }
    void setWeight(int component, double weight);
    void setWeights(const Eigen::VectorXd& weights);
    void resetWeights();                 // all zero: the rest pose
    void setWeightsFromFrame(int frame);  // the decomposition's weights of that frame

    // The Drag tool's pinned vertices with their targets (cleared with a new result). Setting
    // them does not solve anything: the Drag tool does.
    const std::vector<PinnedHandle>& handles() const { return handles_; }
    void setHandles(const std::vector<PinnedHandle>& handles);

    // The open result's pose library (K weights per pose). Changes mark the result unsaved; it is
    // written only when the user saves the result. Each change returns an error text (empty: done).
    const sdg::PoseLibrary& poseLibrary() const { return poses_; }
    int poseRevision() const { return poseRevision_; }  // counts library changes
    QString savePose(const QString& name);  // the current weights; replaces a pose of that name
    QString renamePose(int index, const QString& name);
    QString removePose(int index);
    void applyPose(int index);  // its weights become the edited weights
    // Replaces the whole library (session restore); `unsaved`: it differs from the file's.
    void setPoseLibrary(const sdg::PoseLibrary& poses, bool unsaved);

signals:
    void sequenceChanged();
    void resultChanged();
    void weightsChanged(int component);  // -1: several changed
    void handlesChanged();
    void poseLibraryChanged();
    void stateChanged();                 // out-of-date or unsaved flags

private:
    std::shared_ptr<const sdg::MeshSequence> sequence_;
    QString sequenceFolder_;
    std::shared_ptr<const ResultBundle> result_;
    QString resultPath_;
    bool unsaved_ = false;
    sdg::DecompositionSettings currentSettings_;
    Eigen::VectorXd weights_;
    std::vector<PinnedHandle> handles_;
    sdg::PoseLibrary poses_;
    bool posesUnsaved_ = false;
    int poseRevision_ = 0;

    void posesEdited();
};

// Equality of every parameter of a result (every row of the settings table but threads).
bool sameParameters(const sdg::DecompositionSettings& a, const sdg::DecompositionSettings& b);

}  // namespace studio
