#pragma once
// A pose library: named poses of one decomposition (K weights each, and the local edits made on
// top of them: core/edited_pose.h), in the order they were saved. Names are unique and
// non-empty; weights are finite. Stored in the result file as the optional group /poses
// (io/result_file.h); the studio's Pose library dock edits one.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sparsedg/core/edited_pose.h"

namespace sdg {

struct NamedPose {
    std::string name;
    Eigen::VectorXd weights;       // K entries
    std::vector<LocalEdit> edits;  // on top of the weights, in order; usually none

    EditedPose pose() const { return {weights, edits}; }
};

class PoseLibrary {
public:
    explicit PoseLibrary(int componentCount = 0);

    int componentCount() const { return componentCount_; }
    int size() const { return static_cast<int>(poses_.size()); }
    bool empty() const { return poses_.empty(); }
    const std::vector<NamedPose>& poses() const { return poses_; }
    const NamedPose& at(int index) const;  // ParameterError when out of range
    int find(const std::string& name) const;  // -1 if no pose has that name

    // Appends a pose. ParameterError (naming the pose) for an invalid or taken name, a weight
    // vector of the wrong length, a non-finite weight or a bad edit (localEditProblem); the
    // library is then unchanged.
    void add(const std::string& name, const Eigen::VectorXd& weights);
    void add(const std::string& name, const EditedPose& pose);
    // Replaces pose `index` (same checks as add): its weights, and its edits by `pose`'s.
    void setWeights(int index, const Eigen::VectorXd& weights);  // the edits are removed
    void setPose(int index, const EditedPose& pose);
    // Renames pose `index`; renaming to its own name is allowed.
    void rename(int index, const std::string& name);
    void remove(int index);

    // Why `name` cannot name a pose (empty or blank, contains a NUL or line break); empty if it can.
    static std::string nameProblem(const std::string& name);

    bool operator==(const PoseLibrary& other) const;
    bool operator!=(const PoseLibrary& other) const { return !(*this == other); }

private:
    void checkPose(const std::string& name, const EditedPose& pose) const;
    void checkIndex(int index) const;

    int componentCount_;
    std::vector<NamedPose> poses_;
};

}  // namespace sdg
