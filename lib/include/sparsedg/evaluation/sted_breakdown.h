#pragma once
// Where a reconstruction's STED_s comes from (issue 31): per frame, per vertex, and per component
// of the decomposition that made it (the mean STED_s on the vertices the component alone moves,
// and the share of the whole it carries), and by how many components move a vertex. It is read
// beside vertex SPLOCS' to see which frames, components or overlaps carry a gap between them.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/evaluation/metrics.h"  // stedSpatialPerVertex

namespace sdg {

struct StedBreakdown {
    std::vector<double> perFrame;   // STED_s of each frame (stedSpatialPerFrame)
    Eigen::VectorXd perVertex;      // each vertex's ring deviation, mean over frames; its mean is STED_s
    // Per component: mean of perVertex over the vertices it moves (its moving set); the share of
    // sum(perVertex) on its moving set (the sets overlap, so the shares need not sum to 1); the
    // size of the set as a share of the vertices.
    std::vector<double> componentMean, componentShare, componentMoving;
    // By the number of components moving a vertex (0, 1, 2, 3, 4 or more): the share of the
    // vertices and the mean of perVertex over them (0 where there are none).
    std::vector<double> overlapVertices, overlapMean;
};

// `moving[k]`: per vertex, whether component k alone moves it (the moving share's test); an empty
// list leaves the per-component and overlap figures empty.
StedBreakdown stedBreakdown(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                            const Triangles& faces, const std::vector<std::vector<bool>>& moving);

}  // namespace sdg
