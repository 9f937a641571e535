#pragma once
// Geodesic distances by the heat method (Crane, Weischedel, Wardetzky 2013), docs/method.md section 6.
// The matrices are factored once in the constructor; each source then costs a few
// back-substitutions, and results are cached per source.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct HeatGeodesicsOptions {
    double timeFactor = 1.0;        // m: heat time t = m h^2, h = mean edge length
    bool averageBoundaryConditions = true;  // open meshes: mean of Neumann and Dirichlet solutions
    // Reference SPLOCS behaviour: h = mean over the three edges of every triangle, Neumann only,
    // distances shifted so that their minimum is 0. (The caller sets timeFactor = 10 for it.)
    bool compat = false;
};

// Vertex-to-vertex distances on a triangle mesh.
class HeatGeodesics {
public:
    HeatGeodesics(const Positions& vertices, const Triangles& faces, const HeatGeodesicsOptions& options = {});
    ~HeatGeodesics();
    HeatGeodesics(HeatGeodesics&&) noexcept;
    HeatGeodesics& operator=(HeatGeodesics&&) noexcept;

    // Distance of every vertex from `source`; +infinity in other connected components.
    // Thread-safe; cached per source.
    const Eigen::VectorXd& distancesFrom(int source) const;
    int vertexCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The paper's triangle-to-triangle distance: every triangle is split in three at its centroid,
// and the distance between triangles i and j is the distance between their centroid vertices.
class TriangleGeodesics {
public:
    TriangleGeodesics(const Positions& vertices, const Triangles& faces, const HeatGeodesicsOptions& options = {});
    ~TriangleGeodesics();
    TriangleGeodesics(TriangleGeodesics&&) noexcept;
    TriangleGeodesics& operator=(TriangleGeodesics&&) noexcept;

    // Distance of every triangle from triangle `source`. Thread-safe; cached per source.
    const Eigen::VectorXd& distancesFrom(int source) const;
    int triangleCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
