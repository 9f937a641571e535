#include "sparsedg/core/pose_library.h"

#include <cmath>

#include "sparsedg/core/errors.h"

namespace sdg {

PoseLibrary::PoseLibrary(int componentCount) : componentCount_(componentCount) {
    if (componentCount < 0) throw ParameterError("a pose library needs K >= 0 components, got " + std::to_string(componentCount));
}

const NamedPose& PoseLibrary::at(int index) const {
    checkIndex(index);
    return poses_[static_cast<size_t>(index)];
}

int PoseLibrary::find(const std::string& name) const {
    for (size_t i = 0; i < poses_.size(); ++i)
        if (poses_[i].name == name) return static_cast<int>(i);
    return -1;
}

std::string PoseLibrary::nameProblem(const std::string& name) {
    if (name.find_first_not_of(" \t") == std::string::npos) return "a pose name must not be empty or blank";
    // Stored as fixed-length NUL-padded strings (a NUL would cut it); one name per line in lists.
    for (char c : name)
        if (c == '\0' || c == '\n' || c == '\r') return "a pose name must not contain a NUL or a line break";
    return {};
}

void PoseLibrary::checkPose(const std::string& name, const EditedPose& pose) const {
    const Eigen::VectorXd& weights = pose.weights;
    for (size_t i = 0; i < pose.edits.size(); ++i) {
        const std::string problem = localEditProblem(pose.edits[i], componentCount_);
        if (!problem.empty()) throw ParameterError("pose \"" + name + "\": edit " + std::to_string(i) + ": " + problem);
    }
    if (weights.size() != componentCount_)
        throw ParameterError("pose \"" + name + "\" has " + std::to_string(weights.size()) + " weights, expected K = " +
                             std::to_string(componentCount_));
    for (Eigen::Index k = 0; k < weights.size(); ++k)
        if (!std::isfinite(weights[k]))
            throw ParameterError("pose \"" + name + "\": weight " + std::to_string(k) + " is not a finite number");
}

void PoseLibrary::checkIndex(int index) const {
    if (index < 0 || index >= size())
        throw ParameterError("pose " + std::to_string(index) + " does not exist (the library has " + std::to_string(size()) +
                             " poses)");
}

void PoseLibrary::add(const std::string& name, const Eigen::VectorXd& weights) { add(name, EditedPose{weights, {}}); }

void PoseLibrary::add(const std::string& name, const EditedPose& pose) {
    const std::string problem = nameProblem(name);
    if (!problem.empty()) throw ParameterError(problem);
    if (find(name) >= 0) throw ParameterError("a pose named \"" + name + "\" already exists");
    checkPose(name, pose);
    poses_.push_back({name, pose.weights, pose.edits});
}

void PoseLibrary::setWeights(int index, const Eigen::VectorXd& weights) { setPose(index, EditedPose{weights, {}}); }

void PoseLibrary::setPose(int index, const EditedPose& pose) {
    checkIndex(index);
    NamedPose& p = poses_[static_cast<size_t>(index)];
    checkPose(p.name, pose);
    p.weights = pose.weights;
    p.edits = pose.edits;
}

void PoseLibrary::rename(int index, const std::string& name) {
    checkIndex(index);
    const std::string problem = nameProblem(name);
    if (!problem.empty()) throw ParameterError(problem);
    const int existing = find(name);
    if (existing >= 0 && existing != index) throw ParameterError("a pose named \"" + name + "\" already exists");
    poses_[static_cast<size_t>(index)].name = name;
}

void PoseLibrary::remove(int index) {
    checkIndex(index);
    poses_.erase(poses_.begin() + index);
}

bool PoseLibrary::operator==(const PoseLibrary& other) const {
    if (componentCount_ != other.componentCount_ || poses_.size() != other.poses_.size()) return false;
    for (size_t i = 0; i < poses_.size(); ++i)
        if (poses_[i].name != other.poses_[i].name || poses_[i].pose() != other.poses_[i].pose()) return false;
    return true;
}

}  // namespace sdg
