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
//
// Only one undeformed region can stay: when an edit bends a band across a limb or a trunk and
// leaves both sides undeformed, the sides move apart, and a mean over both moves both (on
// cactus-poses, K = 20, three components that bend a band of the trunk moved 98-100% of the
// vertices). So the weights count only the heaviest undeformed region (vertices with a_v >= 1/2,
// connected by edges, largest sum of a) of each connected component; the others and the
// deformed vertices get 0. The region changes only where a vertex crosses a_v = 1/2, where its
// triangles deform by about sigma, so the sides are still almost together and the placement
// barely jumps; between such points it is smooth in the weights as before.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/deformation_gradient.h"  // Features

namespace sdg {

struct PosePlacement {
    // The deformation below which a triangle counts as undeformed: |q| ~ a rotation of sigma
    // radians or a stretch of sigma (about half a degree or 1%). Results vary little with it
    // (cactus-poses: the same moving share to 1% for sigma from 0.002 to 0.05).
    double sigma = 0.01;
    // Count only the heaviest undeformed region of each connected component (above).
    bool heaviestRegionOnly = true;
    // How much stiffer an undeformed triangle is than a deformed one in the reconstruction of an
    // edited pose (stiffened_reconstruction.h): the residual of a blend stays where the edit
    // deforms instead of pulling the undeformed regions next to it. 0: the plain solve.
    double undeformedStiffness = 100.0;
};

// Per-vertex anchor weights a_v for per-triangle features q (M x 9, one row per triangle), zero
// outside each connected component's heaviest undeformed region.
// vertexComponent labels each vertex with its connected component (vertexComponents).
Eigen::VectorXd anchorWeights(const Eigen::Ref<const Features>& featuresPerTriangle, const Triangles& faces,
                              const std::vector<int>& vertexComponent, int componentCount,
                              const PosePlacement& placement = {});

// Per connected component (labels from vertexComponents), the a-weighted mean of reference - pose
// (componentCount x 3).
Positions undeformedRegionShifts(const Positions& pose, const Positions& reference, const Eigen::VectorXd& anchorWeights,
                                 const std::vector<int>& vertexComponent, int componentCount);

// Translates each connected component of `pose` by its undeformedRegionShifts.
void placeOnUndeformedRegions(Positions& pose, const Positions& reference, const Eigen::VectorXd& anchorWeights,
                              const std::vector<int>& vertexComponent, int componentCount);

}  // namespace sdg
