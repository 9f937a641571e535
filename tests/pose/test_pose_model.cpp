// PoseModel's incremental path (a slider move re-decodes only the changed components' support)
// must give the same pose as evaluating the weights from scratch.
#include <catch2/catch.hpp>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

Decomposition exampleDecomposition(Method method) {
    const MeshSequence sequence = loadSequenceFolder(test::sourcePath("resources/example"));
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 6;
    s.solver.iterations = 4;
    Decomposition d = decompose(sequence, s);
    // Make component 0 certainly local: zero it on the second half of the elements, so that
    // changing its weight leaves those elements' features (and gradients) untouched.
    const int b = d.blockSize(), n = d.elementCount();
    d.solution.components.row(0).tail(b * (n - n / 2)).setZero();
    return d;
}

void checkDragMatchesScratch(Method method) {
    const Decomposition d = exampleDecomposition(method);
    REQUIRE(d.supportShare(0) < 0.6);
    const PoseModel dragged(d);
    Eigen::VectorXd w = d.solution.weights.row(d.frameCount() / 2).transpose();
    const Positions start = dragged.pose(w);
    // A drag: many single-weight moves, mostly on the local component, a few on others.
    for (int step = 0; step < 60; ++step) {
        const int k = step % 5 == 4 ? 1 + step % (d.componentCount() - 1) : 0;
        w(k) += (step % 2 ? -0.03 : 0.05);
        dragged.pose(w);
    }
    w(0) += 0.4;
    const Positions incremental = dragged.pose(w);
    const Positions scratch = PoseModel(d).pose(w);
    const double size = (start.colwise().maxCoeff() - start.colwise().minCoeff()).norm();
    CHECK((incremental - start).norm() > 1e-3 * size);  // the weights really changed the pose
    CHECK((incremental - scratch).rowwise().norm().maxCoeff() < 1e-9 * size);
    // The features agree too, and the next full evaluation (all weights changed) as well.
    CHECK((dragged.features(w) - PoseModel(d).features(w)).cwiseAbs().maxCoeff() < 1e-12);
    const Eigen::VectorXd other = d.solution.weights.row(0).transpose();
    CHECK((dragged.pose(other) - PoseModel(d).pose(other)).rowwise().norm().maxCoeff() < 1e-9 * size);
}

}  // namespace

TEST_CASE("a slider drag gives the pose of the same weights from scratch (deformation gradients)", "[pose]") {
    checkDragMatchesScratch(Method::DeformationGradient);
}

TEST_CASE("a slider drag gives the pose of the same weights from scratch (vertex)", "[pose]") {
    checkDragMatchesScratch(Method::Vertex);
}

TEST_CASE("a pose with the wrong number of weights is a parameter error", "[pose]") {
    const Decomposition d = exampleDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    CHECK_THROWS_WITH(model.pose(Eigen::VectorXd::Zero(d.componentCount() + 1)), Catch::Contains("expected 6 weights"));
}
