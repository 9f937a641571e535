#pragma once
// The articulated tube and its handles, shared by the handle-fit tests (test_handle_fit,
// test_handle_edit, test_handle_plate; test_mesh_ik takes targetsOf): one decomposition per
// method for a whole test program.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "../support.h"

namespace sdg::test_tube {

// One decomposition per method for the whole program.
inline const Decomposition& tubeDecomposition(Method method) {
    auto make = [](Method m) {
        DecompositionSettings s;
        s.method = m;
        s.solver.components = 3;
        s.solver.iterations = 15;
        s.threads = 1;
        return decompose(test::articulatedTube(10, 16, 20), s);
    };
    if (method == Method::Vertex) {
        static const Decomposition vertex = make(Method::Vertex);
        return vertex;
    }
    static const Decomposition dg = make(Method::DeformationGradient);
    return dg;
}

// `vertices` at their places in `pose` (input units).
inline VertexTargets targetsOf(const Positions& pose, const std::vector<int>& vertices) {
    VertexTargets t;
    t.vertices = vertices;
    t.positions.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) t.positions.row(static_cast<Eigen::Index>(i)) = pose.row(vertices[i]);
    return t;
}

// Every 16th vertex (one per ring of the tube, turning around it) at its place in `pose`.
inline VertexTargets handlesOf(const Positions& pose) {
    std::vector<int> vertices;
    for (int ring = 0; ring < 20; ++ring) vertices.push_back(16 * ring + (5 * ring) % 16);
    return targetsOf(pose, vertices);
}

inline double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

inline bool isHandle(const VertexTargets& t, int v) { return std::find(t.vertices.begin(), t.vertices.end(), v) != t.vertices.end(); }

}  // namespace sdg::test_tube
