#pragma once
// What the user has open: the sequence (and the folder it came from), the current result, the
// edited pose (the weights and the local edits on top of them: sdg::EditedPose), the Drag tool's handles, the result's pose library, whether the
// result is out of date with respect to the settings, and whether it holds unsaved work (isUnsaved).
// Only the GUI thread touches it.
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "editing/pinned_handle.h"
#include "document/result_bundle.h"
#include "sparsedg/core/edited_pose.h"
#include "sparsedg/core/pose_library.h"
#include "sparsedg/decompose/decomposition.h"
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

    // A new result; weights are reset to zero and local edits removed (the rest pose), handles removed. `path` is its
    // file, if any. The pose library becomes the decomposition's, unless the decomposition is the
    // one already open (the same result re-analysed for another sequence keeps the edited library).
    void setResult(std::shared_ptr<const ResultBundle> result, const QString& path, bool saved);
    std::shared_ptr<const ResultBundle> result() const { return result_; }
    bool hasResult() const { return static_cast<bool>(result_); }
    QString resultPath() const { return resultPath_; }
    // The result as of poseRevision `revision` is in `path`: unsaved only if the library changed since.
    void markSaved(const QString& path, int poseRevision);
    void markSaved(const QString& path) { markSaved(path, poseRevision_); }
    // Unsaved work, what the window asks about before it is replaced or closed (and its title's
    // *): a result not saved, pose library changes, local edits or handles (the edited pose's
    // local edits and the handles are never in the result file).
    bool isUnsaved() const { return unsaved_ || posesUnsaved_ || !pose_.edits.empty() || !handles_.empty(); }
    bool resultUnsaved() const { return unsaved_; }  // a new result not written to a file
    bool posesUnsaved() const { return posesUnsaved_; }

    // The settings the user has chosen now; the result is out of date when they differ from the
    // settings it was computed with.
    void setCurrentSettings(const sdg::DecompositionSettings& settings);
    const sdg::DecompositionSettings& currentSettings() const { return currentSettings_; }
    bool isOutOfDate() const;

    // The edited pose: K weights, then the local edits made on top of them (the Drag tool's, in
    // order). The weights' setters keep the edits: a slider changes the weights under them.
    const sdg::EditedPose& editedPose() const { return pose_; }
    const Eigen::VectorXd& weights() const { return pose_.weights; }
    const std::vector<sdg::LocalEdit>& localEdits() const { return pose_.edits; }
    void setWeight(int component, double weight);
    void setWeights(const Eigen::VectorXd& weights);
    void resetWeights();                 // all zero (the edits stay)
    void setWeightsFromFrame(int frame);  // the decomposition's weights of that frame (the edits stay)
    // The whole edited pose (undo, the Drag tool, a saved pose, a session); refused (false) when
    // its weights are not K or an edit is not one of this result's (sdg::localEditProblem, a
    // centre beyond the mesh).
    bool setEditedPose(const sdg::EditedPose& pose);
    void clearLocalEdits();  // the weights stay
    void resetPose();        // the rest pose: all weights zero, no local edits

    // The Drag tool's pinned vertices with their targets (cleared with a new result). Setting
    // them does not solve anything: the Drag tool does.
    const std::vector<PinnedHandle>& handles() const { return handles_; }
    void setHandles(const std::vector<PinnedHandle>& handles);

    // The open result's pose library (K weights per pose). Changes mark the result unsaved; it is
    // written only when the user saves the result. Each change returns an error text (empty: done).
    const sdg::PoseLibrary& poseLibrary() const { return poses_; }
    int poseRevision() const { return poseRevision_; }  // counts library changes
    QString savePose(const QString& name);  // the edited pose (weights and edits); replaces a pose of that name
    QString renamePose(int index, const QString& name);
    QString removePose(int index);
    void applyPose(int index);  // it becomes the edited pose (its weights and its local edits)
    // Replaces the whole library (session restore); `unsaved`: it differs from the file's.
    void setPoseLibrary(const sdg::PoseLibrary& poses, bool unsaved);

signals:
    void sequenceChanged();
    void resultChanged();
    void weightsChanged(int component);  // -1: several changed
    void localEditsChanged();            // the edited pose's local edits changed
    void handlesChanged();
    void poseLibraryChanged();
    void stateChanged();                 // out-of-date or unsaved flags (also after local edit and handle changes)

private:
    std::shared_ptr<const sdg::MeshSequence> sequence_;
    QString sequenceFolder_;
    std::shared_ptr<const ResultBundle> result_;
    QString resultPath_;
    bool unsaved_ = false;
    sdg::DecompositionSettings currentSettings_;
    sdg::EditedPose pose_;
    std::vector<PinnedHandle> handles_;
    sdg::PoseLibrary poses_;
    bool posesUnsaved_ = false;
    int poseRevision_ = 0;

    void posesEdited();
};

// Equality of every parameter of a result (every row of the settings table but threads).
bool sameParameters(const sdg::DecompositionSettings& a, const sdg::DecompositionSettings& b);

}  // namespace studio
