#pragma once
// A vertex of the edited pose pinned to a target position (the Drag tool's handles): vertex index
// 0-based as in the result file, target in input units, reference placement.
#include <Eigen/Core>

namespace studio {

struct PinnedHandle {
    int vertex;
    Eigen::Vector3d target;
};

}  // namespace studio
