#pragma once
// What the user has open: the sequence (and the folder it came from), the current result, the
// weights of the edited pose, whether the result is out of date with respect to the settings,
// the Drag tool's handles, and whether it has unsaved changes. Only the GUI thread touches it.
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "pinned_handle.h"
#include "result_bundle.h"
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

    // A new result; weights are reset to zero (the rest pose). `path` is its file, if any.
    void setResult(std::shared_ptr<const ResultBundle> result, const QString& path, bool saved);
    std::shared_ptr<const ResultBundle> result() const { return result_; }
    bool hasResult() const { return static_cast<bool>(result_); }
    QString resultPath() const { return resultPath_; }
    void markSaved(const QString& path);
    bool isUnsaved() const { return unsaved_; }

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

signals:
    void sequenceChanged();
    void resultChanged();
    void weightsChanged(int component);  // -1: several changed
    void handlesChanged();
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
};

// Equality of every parameter of a result (every row of the settings table but threads).
bool sameParameters(const sdg::DecompositionSettings& a, const sdg::DecompositionSettings& b);

}  // namespace studio
