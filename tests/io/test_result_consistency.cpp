// What a Decomposition must satisfy to be stored (lib/src/io/result_consistency.h), the contract
// saving and loading a result file and saving the reference tool's components enforce: each
// inconsistency is found and named by the dataset that holds it. (Through the files:
// tests/io/test_result_file.cpp, tests/io/test_splocs_files.cpp.)
#include <catch2/catch.hpp>

#include <string>

#include "io/result_consistency.h"
#include "sparsedg/core/edited_pose.h"
#include "sparsedg/io/result_file.h"
#include "../support.h"

using namespace sdg;

namespace {

// A consistent vertex result: K = 2 components on a 12-vertex grid, F = 3 frames.
Decomposition consistent() {
    const TriangleMesh mesh = test::grid(1.0, 0.5, 3, 2);
    Decomposition d;
    d.settings.method = Method::Vertex;
    d.settings.solver.components = 2;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    const int F = 3, K = 2, E = d.elementCount();
    d.solution.weights = Eigen::MatrixXd::Constant(F, K, 0.5);
    d.solution.components = Eigen::MatrixXd::Zero(K, 3 * E);
    d.solution.penalties = Eigen::MatrixXd::Ones(K, E);
    d.solution.centres = {0, E - 1};
    d.frameNames = {"a", "b", "c"};
    return d;
}

}  // namespace

TEST_CASE("result consistency: a consistent result passes, each broken part is named by its dataset", "[result_consistency]") {
    CHECK(resultInconsistency(consistent()).empty());
    const auto problem = [](auto&& breakIt) {
        Decomposition d = consistent();
        breakIt(d);
        return resultInconsistency(d);
    };
    CHECK(problem([](Decomposition& d) { d.faces(2, 1) = 12; }) == "/mesh/faces: triangle 2 refers to vertex 12 of 12");
    CHECK(problem([](Decomposition& d) { d.settings.solver.components = 3; }) == "attribute K = 3 but /weights has 2 columns");
    CHECK(problem([](Decomposition& d) { d.solution.components.conservativeResize(2, 35); }) ==
          "/components is 2 x 35, expected K x (b * elements) = 2 x 36");
    CHECK(problem([](Decomposition& d) { d.solution.penalties.conservativeResize(1, 12); }) ==
          "/lambda is 1 x 12, expected K x elements = 2 x 12");
    CHECK(problem([](Decomposition& d) { d.solution.centres.push_back(0); }) == "/centres has 3 entries, expected K = 2");
    CHECK(problem([](Decomposition& d) { d.solution.centres[1] = 12; }) ==
          "/centres: centre 12 of component 1 is not one of the 12 elements");
    CHECK(problem([](Decomposition& d) { d.frameNames.pop_back(); }) == "/frames/names has 2 entries, expected F = 3");
    CHECK(problem([](Decomposition& d) { d.frameNames.clear(); }).empty());  // names are optional
    CHECK(problem([](Decomposition& d) { d.frameMotions.resize(2); }) == "/frames/motions has 2 frames, expected F = 3");
    CHECK_THAT(problem([](Decomposition& d) { d.sequences = {{"x", "x", 0, 2}, {"y", "y", 2, 2}}; }), Catch::StartsWith("/sequences: "));
    // Deformation gradients: 9 numbers per triangle, the triangles are the elements.
    CHECK(problem([](Decomposition& d) { d.settings.method = Method::DeformationGradient; }) ==
          "/components is 2 x 36, expected K x (b * elements) = 2 x 108");
}

TEST_CASE("result consistency: a pose library must have K weights and edits that fit the mesh", "[result_consistency]") {
    PoseLibrary poses(2);
    CHECK(resultPoseLibraryInconsistency(poses, 2, 12).empty());
    CHECK(resultPoseLibraryInconsistency(PoseLibrary(3), 2, 12).empty());  // empty: nothing to store
    poses.add("smile", Eigen::Vector2d(0.5, -1.0));
    CHECK(resultPoseLibraryInconsistency(poses, 2, 12).empty());
    CHECK(resultPoseLibraryInconsistency(poses, 3, 12) == "/poses holds poses of 2 weights, expected K = 3");
    LocalEdit edit;
    edit.centres = {12};
    edit.radius = 0.25;
    edit.change = Eigen::Vector2d(0.1, 0.2);
    PoseLibrary edited(2);
    edited.add("drag", EditedPose{Eigen::Vector2d(0.0, 0.0), {edit}});
    CHECK_THAT(resultPoseLibraryInconsistency(edited, 2, 12), Catch::StartsWith("/poses: pose \"drag\": "));
    CHECK(resultPoseLibraryInconsistency(edited, 2, 13).empty());
}
