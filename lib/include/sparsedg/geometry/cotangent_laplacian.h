#pragma once
// The cotangent Laplacian of a triangle mesh with non-negative weights (what as-rigid-as-possible
// deformation, geometry/arap.h, and the carry of a local edit's offsets, geometry/region_carry.h,
// stand on): w_ij = (cot a + cot b) / 2 over the angles opposite edge ij, each cotangent clamped to
// [0, kMaxCotangent]. An obtuse angle contributes nothing (a negative weight breaks the maximum
// principle: a harmonic function could overshoot its boundary values), a sliver's near-zero
// angle no more than a 0.57 degree angle would; triangles of zero area contribute nothing. Every
// non-degenerate triangle keeps at least two of its edges weighted (it has at most one angle of
// 90 degrees or more). The mass of a vertex is a third of its triangles' areas (lumped).
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct CotangentNeighbour {
    int vertex;
    double weight;  // > 0
};

struct CotangentLaplacian {
    static constexpr double kMaxCotangent = 100.0;
    // Per vertex, its weighted neighbours in ascending vertex order (weights summed over the
    // triangles in their order).
    std::vector<std::vector<CotangentNeighbour>> neighbours;
    Eigen::VectorXd mass;  // per vertex, > 0 unless no triangle with area touches it
};

// ParameterError naming the triangle for a vertex out of range. The positions are assumed finite.
CotangentLaplacian clampedCotangentLaplacian(const Positions& rest, const Triangles& faces);

}  // namespace sdg
