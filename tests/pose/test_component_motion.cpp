// One component's motion on its own (pose/component_motion.h): the displacement it alone gives
// every vertex, the rest pose's diagonal, and the share of vertices a displacement moves.
#include <catch2/catch.hpp>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/component_motion.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

Decomposition tubeDecomposition(Method method) {
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 3;
    s.solver.iterations = 15;
    s.threads = 1;
    return decompose(test::articulatedTube(10, 16, 20), s);
}

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

}  // namespace

TEST_CASE("a vertex component's displacement is its own block per vertex, in input units", "[component_motion]") {
    const Decomposition d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    const double scale = d.normalization.scale;
    for (int k = 0; k < d.componentCount(); ++k) {
        INFO("component " << k);
        const Eigen::VectorXd shown = componentDisplacement(model, k), magnitude = d.componentMagnitude(k);
        REQUIRE(shown.size() == d.reference.rows());
        CHECK((shown - scale * magnitude).cwiseAbs().maxCoeff() < 1e-12 * scale * magnitude.maxCoeff());
        // Where the component is zero the pose does not move at all.
        for (Eigen::Index v = 0; v < shown.size(); ++v)
            if (magnitude(v) == 0) CHECK(shown(v) == 0.0);
        CHECK(movedShare(shown, 0) == Approx(d.supportShare(k)).margin(1e-12));
    }
    // The rest pose is frame 0 in input units.
    CHECK(restDiagonal(model) == Approx(diagonal(d.normalization.toInput(d.reference))).epsilon(1e-12));
    CHECK(restDiagonal(model) == Approx(diagonal(test::articulatedTube(10, 16, 20).frames[0])).epsilon(1e-9));
}

TEST_CASE("a deformation-gradient component moves some vertices and not others, and k is checked", "[component_motion]") {
    const Decomposition d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const double threshold = 0.01 * restDiagonal(model);
    bool someLocal = false;
    for (int k = 0; k < d.componentCount(); ++k) {
        const Eigen::VectorXd shown = componentDisplacement(model, k);
        REQUIRE(shown.size() == d.reference.rows());
        CHECK(shown.minCoeff() >= 0);
        CHECK(shown.maxCoeff() > threshold);  // every live component moves something
        someLocal |= movedShare(shown, threshold) < 0.9;
    }
    CHECK(someLocal);  // a bend moves the part beyond its joint, not the whole tube
    CHECK_THROWS_AS(componentDisplacement(model, -1), ParameterError);
    CHECK_THROWS_AS(componentDisplacement(model, d.componentCount()), ParameterError);
}

TEST_CASE("movedShare counts displacements strictly above the threshold", "[component_motion]") {
    CHECK(movedShare(Eigen::Vector4d(0, 1, 2, 3), 1.5) == 0.5);
    CHECK(movedShare(Eigen::Vector4d(0, 1, 2, 3), 1.0) == 0.5);  // 1 is not above 1
    CHECK(movedShare(Eigen::Vector4d(0, 1, 2, 3), -1) == 1.0);
    CHECK(movedShare(Eigen::VectorXd(), 0.1) == 0.0);
}
