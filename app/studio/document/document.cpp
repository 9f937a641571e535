#include "document/document.h"

#include <cstring>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/settings_schema.h"

namespace studio {

bool sameParameters(const sdg::DecompositionSettings& a, const sdg::DecompositionSettings& b) {
    return sdg::sameResultParameters(a, b);
}

Document::Document(QObject* parent) : QObject(parent) {
    // Local edits and handles are unsaved work too (isUnsaved).
    connect(this, &Document::localEditsChanged, this, &Document::stateChanged);
    connect(this, &Document::handlesChanged, this, &Document::stateChanged);
}

void Document::setSequence(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder) {
    sequence_ = std::move(sequence);
    sequenceFolder_ = folder;
    if (result_ && !(sequence_ && matchesSequence(*result_->decomposition, *sequence_))) {
        result_.reset();
        resultPath_.clear();
        unsaved_ = false;
        const bool hadEdits = !pose_.edits.empty();
        pose_ = sdg::EditedPose{};
        const bool hadHandles = !handles_.empty();
        handles_.clear();
        poses_ = sdg::PoseLibrary();
        posesUnsaved_ = false;
        ++poseRevision_;
        emit sequenceChanged();
        emit resultChanged();
        emit weightsChanged(-1);
        if (hadEdits) emit localEditsChanged();
        if (hadHandles) emit handlesChanged();
        emit poseLibraryChanged();
    } else {
        emit sequenceChanged();
    }
    emit stateChanged();
}

void Document::setResult(std::shared_ptr<const ResultBundle> result, const QString& path, bool saved) {
    const bool sameDecomposition = result_ && result && result_->decomposition == result->decomposition;
    result_ = std::move(result);
    resultPath_ = path;
    unsaved_ = result_ && !saved;
    const bool hadEdits = !pose_.edits.empty();
    pose_ = sdg::EditedPose{Eigen::VectorXd::Zero(result_ ? result_->componentCount() : 0), {}};
    const bool hadHandles = !handles_.empty();
    handles_.clear();  // their vertices belong to the previous result's mesh
    if (!sameDecomposition) {
        const int K = result_ ? result_->componentCount() : 0;
        const sdg::PoseLibrary& stored = result_ ? result_->decomposition->poses : sdg::PoseLibrary();
        poses_ = stored.componentCount() == K ? stored : sdg::PoseLibrary(K);
        posesUnsaved_ = false;
        ++poseRevision_;
    }
    emit resultChanged();
    emit weightsChanged(-1);
    if (hadEdits) emit localEditsChanged();
    if (hadHandles) emit handlesChanged();
    emit poseLibraryChanged();
    emit stateChanged();
}

void Document::markSaved(const QString& path, int poseRevision) {
    resultPath_ = path;
    unsaved_ = false;
    if (poseRevision == poseRevision_) posesUnsaved_ = false;
    emit stateChanged();
}

void Document::posesEdited() {
    posesUnsaved_ = true;
    ++poseRevision_;
    emit poseLibraryChanged();
    emit stateChanged();
}

QString Document::savePose(const QString& name) {
    if (!result_) return tr("There is no result to save a pose of.");
    const std::string n = name.toStdString();
    try {
        const int existing = poses_.find(n);
        if (existing >= 0) {
            poses_.setPose(existing, pose_);
        } else {
            poses_.add(n, pose_);
        }
    } catch (const sdg::ParameterError& e) {
        return QString::fromStdString(e.what());
    }
    posesEdited();
    return {};
}

QString Document::renamePose(int index, const QString& name) {
    try {
        if (poses_.at(index).name == name.toStdString()) return {};
        poses_.rename(index, name.toStdString());
    } catch (const sdg::ParameterError& e) {
        return QString::fromStdString(e.what());
    }
    posesEdited();
    return {};
}

QString Document::removePose(int index) {
    try {
        poses_.remove(index);
    } catch (const sdg::ParameterError& e) {
        return QString::fromStdString(e.what());
    }
    posesEdited();
    return {};
}

void Document::applyPose(int index) {
    if (index < 0 || index >= poses_.size()) return;
    setEditedPose(poses_.at(index).pose());
}

void Document::setPoseLibrary(const sdg::PoseLibrary& poses, bool unsaved) {
    if (poses.componentCount() != static_cast<int>(pose_.weights.size())) return;
    poses_ = poses;
    posesUnsaved_ = unsaved;
    ++poseRevision_;
    emit poseLibraryChanged();
    emit stateChanged();
}

void Document::setCurrentSettings(const sdg::DecompositionSettings& settings) {
    const bool before = isOutOfDate();
    currentSettings_ = settings;
    if (before != isOutOfDate()) emit stateChanged();
}

bool Document::isOutOfDate() const {
    return result_ && !sameParameters(result_->decomposition->settings, currentSettings_);
}

void Document::setWeight(int component, double weight) {
    Eigen::VectorXd& w = pose_.weights;
    if (component < 0 || component >= w.size() || w[component] == weight) return;
    w[component] = weight;
    emit weightsChanged(component);
}

void Document::setWeights(const Eigen::VectorXd& weights) {
    if (weights.size() != pose_.weights.size()) return;
    pose_.weights = weights;
    emit weightsChanged(-1);
}

void Document::resetWeights() { setWeights(Eigen::VectorXd::Zero(pose_.weights.size())); }

bool Document::setEditedPose(const sdg::EditedPose& pose) {
    if (!result_ || pose.weights.size() != pose_.weights.size()) return false;
    const Eigen::Index K = pose_.weights.size();
    const int vertices = static_cast<int>(result_->decomposition->reference.rows());
    for (const sdg::LocalEdit& edit : pose.edits)
        if (!sdg::localEditProblem(edit, K, vertices).empty()) return false;
    const bool editsChanged = pose.edits != pose_.edits;
    // Bit for bit (undo restores -0.0 too).
    const bool weightsDiffer =
        K > 0 && std::memcmp(pose.weights.data(), pose_.weights.data(), sizeof(double) * static_cast<size_t>(K)) != 0;
    pose_ = pose;
    if (weightsDiffer) emit weightsChanged(-1);
    if (editsChanged) emit localEditsChanged();
    return true;
}

void Document::clearLocalEdits() {
    if (pose_.edits.empty()) return;
    pose_.edits.clear();
    emit localEditsChanged();
}

void Document::resetPose() { setEditedPose(sdg::EditedPose{Eigen::VectorXd::Zero(pose_.weights.size()), {}}); }

void Document::setWeightsFromFrame(int frame) {
    if (!result_ || frame < 0 || frame >= result_->frameCount()) return;
    setWeights(result_->decomposition->solution.weights.row(frame).transpose());
}

void Document::setHandles(const std::vector<PinnedHandle>& handles) {
    if (handles == handles_) return;
    const int vertices = result_ ? static_cast<int>(result_->decomposition->reference.rows()) : 0;
    // Only what the weight solver accepts: known vertices, finite targets, each vertex once.
    std::vector<char> seen(static_cast<size_t>(vertices), 0);
    handles_.clear();
    for (const PinnedHandle& h : handles) {
        if (h.vertex < 0 || h.vertex >= vertices || !h.target.allFinite() || seen[static_cast<size_t>(h.vertex)]) continue;
        seen[static_cast<size_t>(h.vertex)] = 1;
        handles_.push_back(h);
    }
    emit handlesChanged();
}

}  // namespace studio
