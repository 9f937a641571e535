#pragma once
// Where an edited deformation-gradient pose is placed. The least-squares reconstruction fixes a
// pose only up to a translation per connected component; placing it at the reference's centroid
// (as frames are placed at their own centroid) makes the whole mesh slide when one limb bends:
// the body moves to balance the limb, and an edit of the tail appears to move the legs.
//
// Instead the translation keeps the undeformed regions where they are: per connected component,
// a weighted mean of (reference - pose) over the vertices, each weighted by
//     a_v = 1 / (1 + e_v / sigma^2),  e_v = mean ||q_t||^2 over the triangles t around v,
// so a vertex whose triangles carry no deformation (q = 0) has full weight and a deformed one
// next to none. a_v is smooth in q and q is linear in the weights, so the placement is smooth in
// the weights (weight fitting differentiates it). With no undeformed region left the weights are
// nearly uniform again and the rule falls back to the centroid.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct PosePlacement {
    // The deformation below which a triangle counts as undeformed: |q| ~ a rotation of sigma
    // radians or a stretch of sigma (about half a degree or 1%). Results vary little with it
    // (cactus-poses: the same moving share to 1% for sigma from 0.002 to 0.05).
    double sigma = 0.01;
};

// Per-vertex anchor weights a_v for per-triangle features q (M x 9, one row per triangle).
Eigen::VectorXd anchorWeights(const Eigen::Ref<const Eigen::MatrixXd>& featuresPerTriangle, const Triangles& faces,
                              int vertexCount, const PosePlacement& placement = {});

// Per connected component (labels from vertexComponents), the a-weighted mean of reference - pose
// (componentCount x 3).
Positions undeformedRegionShifts(const Positions& pose, const Positions& reference, const Eigen::VectorXd& anchorWeights,
                                 const std::vector<int>& vertexComponent, int componentCount);

// Translates each connected component of `pose` by its undeformedRegionShifts.
void placeOnUndeformedRegions(Positions& pose, const Positions& reference, const Eigen::VectorXd& anchorWeights,
                              const std::vector<int>& vertexComponent, int componentCount);

}  // namespace sdg
