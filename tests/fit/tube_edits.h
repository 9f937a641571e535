#pragma once
// The articulated tube that the local-edit tests (test_local_editor, test_local_drag) decompose
// and drag, and their helpers.
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "../support.h"

namespace sdg::test {

inline const MeshSequence& tube() {
    static const MeshSequence sequence = test::articulatedTube(24, 16, 40);
    return sequence;
}

inline const Decomposition& tubeDecomposition(Method method) {
    static const auto make = [](Method m) {
        DecompositionSettings s;
        s.method = m;
        s.solver.components = 4;
        s.solver.iterations = 10;
        return decompose(tube(), s);
    };
    static const Decomposition dg = make(Method::DeformationGradient), vertex = make(Method::Vertex);
    return method == Method::Vertex ? vertex : dg;
}

inline double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// The vertex at the tube's free end (largest z) and one at its other end (smallest z).
inline int endVertex(const Positions& x, bool top) {
    Eigen::Index v = 0;
    if (top) x.col(2).maxCoeff(&v);
    else x.col(2).minCoeff(&v);
    return static_cast<int>(v);
}

inline VertexTargets dragOf(const Positions& pose, int vertex, const Eigen::RowVector3d& by) {
    VertexTargets t;
    t.vertices = {vertex};
    t.positions = pose.row(vertex) + by;
    return t;
}

}  // namespace sdg::test
