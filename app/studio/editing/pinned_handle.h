#pragma once
// A handle of the Drag tool: a vertex of the edited pose pinned to a target position (input
// units, the edited pose's reference placement: where PoseModel::pose puts the vertex). The
// weights are solved so that every pinned vertex reaches its target (sdg::WeightFit). A handle
// keeps its target until it is removed: a drag moves one handle, the others hold theirs.
#include <Eigen/Core>
#include <vector>

namespace studio {

struct PinnedHandle {
    int vertex = -1;  // 0-based, as in the result file
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    // A pin: the target is where the vertex was when it was pinned (Shift+click, a click without
    // a drag); false for a target a drag or a markers file set. Drawn differently, held the same.
    bool pin = false;
};

inline bool operator==(const PinnedHandle& a, const PinnedHandle& b) {
    return a.vertex == b.vertex && a.target == b.target && a.pin == b.pin;
}
inline bool operator!=(const PinnedHandle& a, const PinnedHandle& b) { return !(a == b); }

}  // namespace studio
