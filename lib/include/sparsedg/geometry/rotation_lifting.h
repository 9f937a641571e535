#pragma once
// Consistent rotation vectors (docs/method.md section 9). The principal log of a rotation jumps at
// pi, so blending log-rotations breaks for limbs that turn more than half a turn. A rotation
// vector u = theta a stands for the same rotation as (theta + 2 pi k) a for every k; this picks,
// per triangle and frame, the k that agrees with the triangle's neighbours and with its own
// value in the previous frame.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// Largest principal rotation angle in a feature matrix (rows = frames, 9 numbers per triangle).
double maxRotationAngle(const Eigen::MatrixXd& features);

class RotationLifting {
public:
    explicit RotationLifting(const Triangles& faces);

    // Lifts one frame's rotation vectors in place (9 numbers per triangle, u first): greedy
    // breadth-first propagation from the least rotated triangle, then local sweeps that move a
    // triangle to another branch whenever that lowers its disagreement with its neighbours and
    // with `previous` (the same triangle's lifted value one frame earlier; may be null).
    // Returns the number of triangles that left the principal branch.
    int liftFrame(Eigen::RowVectorXd& features, const Eigen::RowVectorXd* previous) const;

    // All frames in time order; frame f uses frame f-1 as its temporal neighbour.
    int liftSequence(Eigen::MatrixXd& features) const;
    // Several sequences one after the other: a frame in `sequenceStarts` starts anew (no temporal
    // neighbour), as frame 0 does; the others use the frame before them.
    int liftSequence(Eigen::MatrixXd& features, const std::vector<int>& sequenceStarts) const;

private:
    std::vector<std::vector<int>> neighbours_;  // triangles sharing an edge
};

}  // namespace sdg
