// Edited poses (core/edited_pose.h): what makes a local edit valid, and equality of edits and poses.
#include <catch2/catch.hpp>

#include <limits>

#include "sparsedg/core/edited_pose.h"

using namespace sdg;

namespace {

// A valid edit of K = 3 components on a mesh of 10 vertices: two centres, one hold, offsets for all three.
LocalEdit validEdit() {
    LocalEdit e;
    e.centres = {2, 7};
    e.holds = {5};
    e.radius = 0.25;
    e.change = Eigen::Vector3d(0.5, -0.25, 0);
    e.offsets = Positions::Zero(3, 3);
    e.offsets(0, 1) = 0.01;
    return e;
}

}  // namespace

TEST_CASE("a valid local edit has no problem, with or without the vertex count", "[edited_pose]") {
    const LocalEdit e = validEdit();
    CHECK(localEditProblem(e, 3, 10).empty());
    CHECK(localEditProblem(e, 3).empty());
    LocalEdit plain = e;  // offsets are optional
    plain.offsets.resize(0, 3);
    plain.holds.clear();
    CHECK(localEditProblem(plain, 3, 10).empty());
}

TEST_CASE("each refusal of a local edit names what is wrong", "[edited_pose]") {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto problem = [](auto change, Eigen::Index vertices = 10) {
        LocalEdit e = validEdit();
        change(e);
        return localEditProblem(e, 3, vertices);
    };
    CHECK_THAT(problem([](LocalEdit& e) { e.change = Eigen::VectorXd::Zero(4); }),
               Catch::Contains("4 weight changes, expected K = 3"));
    CHECK_THAT(problem([&](LocalEdit& e) { e.change(1) = nan; }), Catch::Contains("weight change that is not a finite number"));
    CHECK_THAT(problem([](LocalEdit& e) { e.radius = 0; }), Catch::Contains("radius must be > 0"));
    CHECK_THAT(problem([](LocalEdit& e) { e.radius = -1; }), Catch::Contains("radius must be > 0"));
    CHECK_THAT(problem([&](LocalEdit& e) { e.radius = nan; }), Catch::Contains("radius must be > 0"));
    CHECK_THAT(problem([&](LocalEdit& e) { e.radius = inf; }), Catch::Contains("finite"));
    CHECK_THAT(problem([](LocalEdit& e) { e.centres.clear(), e.offsets.resize(0, 3); }), Catch::Contains("no centre vertex"));
    CHECK_THAT(problem([](LocalEdit& e) { e.centres[1] = -3; }), Catch::Contains("negative centre vertex (-3)"));
    CHECK_THAT(problem([](LocalEdit& e) { e.holds[0] = -1; }), Catch::Contains("holds a negative vertex (-1)"));
    // Beyond the mesh: a centre and a hold alike; without the vertex count they cannot be checked.
    CHECK_THAT(problem([](LocalEdit& e) { e.centres[0] = 10; }), Catch::Contains("vertex 10 is not one of the mesh's 10 vertices"));
    CHECK_THAT(problem([](LocalEdit& e) { e.holds[0] = 12; }), Catch::Contains("vertex 12 is not one of the mesh's 10 vertices"));
    CHECK(problem([](LocalEdit& e) { e.holds[0] = 12; }, -1).empty());
    CHECK_THAT(problem([](LocalEdit& e) { e.offsets = Positions::Zero(2, 3); }),
               Catch::Contains("2 centres and 1 holds but 2 offsets"));
    CHECK_THAT(problem([&](LocalEdit& e) { e.offsets(2, 2) = inf; }), Catch::Contains("offset that is not a finite number"));
}

TEST_CASE("local edits and edited poses are equal exactly when every field is", "[edited_pose]") {
    const LocalEdit a = validEdit();
    CHECK(a == validEdit());
    CHECK_FALSE(a != validEdit());
    auto differs = [&](auto change) {
        LocalEdit b = validEdit();
        change(b);
        return a != b && !(a == b);
    };
    CHECK(differs([](LocalEdit& b) { b.centres = {2}; }));
    CHECK(differs([](LocalEdit& b) { b.holds.clear(); }));
    CHECK(differs([](LocalEdit& b) { b.radius = 0.5; }));
    CHECK(differs([](LocalEdit& b) { b.change(2) = 1e-12; }));
    CHECK(differs([](LocalEdit& b) { b.change = Eigen::VectorXd::Zero(2); }));  // sizes differ: no Eigen assert
    CHECK(differs([](LocalEdit& b) { b.offsets(0, 1) = 0.02; }));
    CHECK(differs([](LocalEdit& b) { b.offsets.resize(0, 3); }));
    LocalEdit none = validEdit(), alsoNone = validEdit();
    none.offsets.resize(0, 3);
    alsoNone.offsets.resize(0, 3);
    CHECK(none == alsoNone);

    EditedPose p{Eigen::Vector3d(1, 0, -1), {a}};
    CHECK(p == EditedPose{Eigen::Vector3d(1, 0, -1), {validEdit()}});
    CHECK(p != EditedPose{Eigen::Vector3d(1, 0, -1), {}});
    CHECK(p != EditedPose{Eigen::Vector3d(1, 0, 0), {a}});
    CHECK(p != EditedPose{Eigen::Vector2d(1, 0), {a}});
    EditedPose twice = p;
    twice.edits.push_back(a);
    CHECK(p != twice);
}
