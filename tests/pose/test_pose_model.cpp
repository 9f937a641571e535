// PoseModel's incremental path (a slider move re-decodes only the changed components' support)
// must give the same pose as evaluating the weights from scratch; a model made from its
// components' supports (no dense matrix) poses the same bits.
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

namespace {

// A decomposition of d's mesh with d's component count and no components matrix.
Decomposition meshOnly(const Decomposition& d) {
    Decomposition out = d;
    out.solution.components.resize(0, 0);
    return out;
}

void checkSupportsModel(Method method) {
    const Decomposition d = exampleDecomposition(method);
    const PoseModel dense(d);
    const std::vector<ComponentSupport>& supports = dense.supports();
    // The supports are C's non-zero blocks, each once, ascending.
    const int b = d.blockSize(), n = d.elementCount();
    REQUIRE(static_cast<int>(supports.size()) == d.componentCount());
    for (int k = 0; k < d.componentCount(); ++k) {
        Eigen::RowVectorXd rebuilt = Eigen::RowVectorXd::Zero(d.solution.components.cols());
        size_t i = 0;
        for (int e = 0; e < n; ++e) {
            const bool nonZero = !(d.solution.components.row(k).segment(b * e, b).array() == 0.0).all();
            const bool listed = i < supports[k].elements.size() && supports[k].elements[i] == e;
            CHECK(nonZero == listed);
            if (listed) rebuilt.segment(b * e, b) = Eigen::Map<const Eigen::RowVectorXd>(&supports[k].values[b * i], b), ++i;
        }
        CHECK(i == supports[k].elements.size());
        CHECK(rebuilt == d.solution.components.row(k));
    }
    CHECK(supports[0].elements.size() <= static_cast<size_t>(n / 2));  // component 0 was zeroed on half the mesh
    // A model from the supports alone poses the same bits.
    const Decomposition mesh = meshOnly(d);
    const PoseModel sparse(mesh, dense, supports);
    for (const int f : {0, d.frameCount() / 2, d.frameCount() - 1}) {
        const Eigen::VectorXd w = d.solution.weights.row(f).transpose();
        CHECK(sparse.features(w) == PoseModel(d).features(w));
        CHECK(sparse.featuresFromZero(w) == dense.featuresFromZero(w));
        CHECK(sparse.pose(w) == PoseModel(d).pose(w));
        CHECK(sparse.previewPose(w) == PoseModel(d).previewPose(w));
    }
    CHECK_THROWS_WITH(sparse.fitWeights(d.reference), Catch::Contains("only their supports"));
}

}  // namespace

TEST_CASE("a pose model from its components' supports poses as the dense one (deformation gradients)", "[pose]") {
    checkSupportsModel(Method::DeformationGradient);
}

TEST_CASE("a pose model from its components' supports poses as the dense one (vertex)", "[pose]") {
    checkSupportsModel(Method::Vertex);
}

TEST_CASE("supports that are not a component's non-zero blocks are refused", "[pose]") {
    const Decomposition d = exampleDecomposition(Method::DeformationGradient);
    const PoseModel dense(d);
    const Decomposition mesh = meshOnly(d);
    const auto refused = [&](std::vector<ComponentSupport> supports, const std::string& message) {
        CHECK_THROWS_WITH(PoseModel(mesh, dense, std::move(supports)), Catch::Contains(message));
    };
    std::vector<ComponentSupport> s = dense.supports();
    s.pop_back();
    refused(s, "expected the supports of 6 components, got 5");
    s = dense.supports();
    s[1].values.pop_back();
    refused(s, "component 1's support");
    s = dense.supports();
    std::swap(s[2].elements[0], s[2].elements[1]);
    refused(s, "not after the one before");
    s = dense.supports();
    s[3].elements.back() = d.elementCount();
    refused(s, "out of range");
    s = dense.supports();
    std::fill(s[4].values.begin(), s[4].values.begin() + d.blockSize(), 0.0);
    refused(s, "is all zero");
    Decomposition other = mesh;
    other.reference(0, 0) += 1;
    CHECK_THROWS_WITH(PoseModel(other, dense, dense.supports()), Catch::Contains("same mesh"));
    CHECK_NOTHROW(PoseModel(mesh, dense, dense.supports()));
}
