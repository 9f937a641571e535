// One decomposition (decompose/decomposition.h): the settings' resolved choices per
// representation, pre-processing (alignment, normalisation, subsets) and solveDecomposition on a
// small planted case whose components must reproduce the training frames.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/decompose/settings_schema.h"
#include "../support.h"

using namespace sdg;

namespace {

// A 20 x 20 grid (441 vertices, 800 triangles) whose frames 1.. are random combinations of two
// vertical bumps on disjoint discs (frame 0 flat); `moved`: every frame after the first is also
// turned by 20 degrees about z and shifted, rigidly.
struct PlantedBumps {
    MeshSequence sequence;
    std::vector<std::vector<char>> discs;  // per bump, per vertex: inside its disc
};

PlantedBumps plantedBumps(int frames, bool moved = false) {
    const TriangleMesh grid = test::grid(1.0, 1.0, 20, 20);
    const Eigen::RowVector3d centres[2] = {{0.28, 0.3, 0}, {0.7, 0.68, 0}};
    const int V = static_cast<int>(grid.vertices.rows());
    PlantedBumps p;
    std::vector<Positions> bumps(2, Positions::Zero(V, 3));
    for (int k = 0; k < 2; ++k) {
        p.discs.emplace_back(V, 0);
        for (int v = 0; v < V; ++v) {
            const double r = (grid.vertices.row(v) - centres[k]).norm() / 0.18;
            if (r >= 1) continue;
            bumps[k](v, 2) = 0.1 * (1 - r * r) * (1 - r * r);
            p.discs[k][v] = 1;
        }
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.sequence.faces = grid.faces;
    for (int f = 0; f < frames; ++f) {
        Positions x = grid.vertices;
        if (f > 0) x += u(rng) * bumps[0] + u(rng) * bumps[1];
        if (moved && f > 0) x = (x * turn.transpose()).rowwise() + Eigen::RowVector3d(0.3, -0.1, 0.2);
        p.sequence.frames.push_back(x);
        p.sequence.frameNames.push_back("frame " + std::to_string(f));
    }
    return p;
}

DecompositionSettings small(Method method) {
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 2;
    s.solver.iterations = 20;
    s.threads = 1;
    return s;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

}  // namespace

// Moved from test_settings_schema.cpp: what DecompositionSettings::solverParams resolves.
TEST_CASE("settings schema: automatic choices resolve per method and mode before the solver", "[settings]") {
    DecompositionSettings dg;
    DecompositionSettings vertex;
    vertex.method = Method::Vertex;
    CHECK(dg.solver.constraint == WeightConstraint::Automatic);
    CHECK(dg.solverParams().constraint == WeightConstraint::Signed);
    CHECK(dg.solverParams().connectedSupports);
    CHECK(vertex.solverParams().constraint == WeightConstraint::NonNegative);
    CHECK_FALSE(vertex.solverParams().connectedSupports);
    for (const char* mode : {"--paper", "--compat"}) {
        INFO(mode);
        const DecompositionSettings preset = settingsFromOptions({{mode, "1"}});
        CHECK(preset.solverParams().constraint == WeightConstraint::NonNegative);
        CHECK_FALSE(preset.solverParams().connectedSupports);
    }
    // An explicit choice wins over the method's default.
    DecompositionSettings nonnegative = dg;
    nonnegative.solver.constraint = WeightConstraint::NonNegative;
    CHECK(nonnegative.solverParams().constraint == WeightConstraint::NonNegative);
    vertex.connectedSupports = Toggle::On;
    CHECK(vertex.solverParams().connectedSupports);
}

TEST_CASE("the solver's lambda is scaled by the representation's block size, the settings keep the user's", "[decomposition]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        DecompositionSettings s;
        s.method = method;
        s.solver.lambda = 2;
        const double b = representationOf(method).blockSize();
        INFO(methodName(method));
        CHECK(s.solverParams().lambda == 2);  // LambdaScaling::None by default
        s.lambdaScaling = LambdaScaling::Sqrt;
        CHECK(s.solverParams().lambda == Approx(2 * std::sqrt(b / 3)).epsilon(1e-15));
        s.lambdaScaling = LambdaScaling::Linear;
        CHECK(s.solverParams().lambda == Approx(2 * b / 3).epsilon(1e-15));
        CHECK(s.solver.lambda == 2);
        // solverParams reads connectedSupports from the toggle, not from the solver's own field.
        s.solver.connectedSupports = !s.usesConnectedSupports();
        CHECK(s.solverParams().connectedSupports == s.usesConnectedSupports());
    }
}

TEST_CASE("global motion and connected supports: Auto follows the representation, On and Off win, compat is off", "[decomposition]") {
    DecompositionSettings dg, vertex;
    vertex.method = Method::Vertex;
    CHECK(dg.usesGlobalMotion());
    CHECK(dg.usesConnectedSupports());
    CHECK_FALSE(vertex.usesGlobalMotion());
    CHECK_FALSE(vertex.usesConnectedSupports());
    vertex.globalMotion = Toggle::On, vertex.connectedSupports = Toggle::On;
    CHECK(vertex.usesGlobalMotion());
    CHECK(vertex.usesConnectedSupports());
    dg.globalMotion = Toggle::Off, dg.connectedSupports = Toggle::Off;
    CHECK_FALSE(dg.usesGlobalMotion());
    CHECK_FALSE(dg.usesConnectedSupports());
    for (DecompositionSettings* s : {&dg, &vertex}) {
        s->globalMotion = Toggle::On, s->connectedSupports = Toggle::On;
        s->solver.compat = true;
        CHECK_FALSE(s->usesGlobalMotion());
        CHECK_FALSE(s->usesConnectedSupports());
    }
    DecompositionSettings paper;
    paper.setPaperMode();
    CHECK_FALSE(paper.usesGlobalMotion());
    CHECK_FALSE(paper.usesConnectedSupports());
    CHECK(paper.solverParams().constraint == WeightConstraint::NonNegative);
    CHECK(paper.solver.iterations == 10);
    CHECK(paper.solver.tolerance == 0);
    CHECK(paper.sliverGuard == 0);
}

TEST_CASE("prepareSequence normalises the frames and removes rigid motion only where asked", "[decomposition]") {
    const PlantedBumps still = plantedBumps(6), moved = plantedBumps(6, true);
    // Vertex SPLOCS, Auto: no motion removed; frames are the input's, normalised.
    const PreparedSequence plain = prepareSequence(still.sequence, small(Method::Vertex));
    REQUIRE(plain.frames.size() == 6);
    CHECK(plain.frameMotions.empty());
    CHECK_FALSE(plain.globalMotionApplied);
    CHECK(plain.frameNames == still.sequence.frameNames);
    for (int f = 0; f < 6; ++f) {
        CHECK((plain.normalization.toInput(plain.frames[f]) - still.sequence.frames[f]).cwiseAbs().maxCoeff() < 1e-14);
        CHECK(plain.toInputPlacement(f, plain.frames[f]) == plain.frames[f]);
    }
    // Deformation gradients, Auto, on frames turned by 20 degrees: the motion is removed and kept.
    const PreparedSequence dg = prepareSequence(moved.sequence, small(Method::DeformationGradient));
    REQUIRE(dg.frameMotions.size() == 6);
    CHECK(dg.globalMotionApplied);
    for (int f = 0; f < 6; ++f) {
        INFO("frame " << f);
        // Aligned frames lie on the reference's placement: the flat grid stays at z = 0 outside the bumps...
        const Positions aligned = dg.normalization.toInput(dg.frames[f]);
        double offDisc = 0;
        for (Eigen::Index v = 0; v < aligned.rows(); ++v)
            if (!still.discs[0][v] && !still.discs[1][v]) offDisc = std::max(offDisc, (aligned.row(v) - still.sequence.frames[0].row(v)).norm());
        CHECK(offDisc < 0.02);
        // ...and toInputPlacement takes them back to the input frame.
        const Positions back = dg.normalization.toInput(dg.toInputPlacement(f, dg.frames[f]));
        CHECK((back - moved.sequence.frames[f]).cwiseAbs().maxCoeff() < 1e-12);
    }
    // Vertex SPLOCS with --align: aligned onto frame 0, the motion discarded.
    DecompositionSettings align = small(Method::Vertex);
    align.align = true;
    const PreparedSequence aligned = prepareSequence(moved.sequence, align);
    CHECK(aligned.frameMotions.size() == 6);
    CHECK_FALSE(aligned.globalMotionApplied);
    CHECK(aligned.toInputPlacement(3, aligned.frames[3]) == aligned.frames[3]);
    // Compat mode: the frames as given.
    DecompositionSettings compat = small(Method::Vertex);
    compat.solver.compat = true;
    const PreparedSequence given = prepareSequence(moved.sequence, compat);
    for (int f = 0; f < 6; ++f) CHECK(given.frames[f] == moved.sequence.frames[f]);
    // Too little to decompose.
    MeshSequence one = still.sequence;
    one.frames.resize(1);
    CHECK_THAT(test::inputErrorOf([&] { prepareSequence(one, small(Method::Vertex)); }), Catch::Contains("needs at least 2"));
    MeshSequence none = still.sequence;
    none.faces.resize(0, 3);
    CHECK_THAT(test::inputErrorOf([&] { prepareSequence(none, small(Method::Vertex)); }), Catch::Contains("no triangles"));
}

TEST_CASE("selectFrames keeps the chosen frames, their names, motions and sequences, and the normalisation", "[decomposition]") {
    PlantedBumps moved = plantedBumps(8, true);
    moved.sequence.sequences = {{"a", "a/", 0, 3}, {"b", "b/", 3, 5}};
    const PreparedSequence all = prepareSequence(moved.sequence, small(Method::DeformationGradient));
    REQUIRE(all.frameMotions.size() == 8);
    const std::vector<int> frames = {0, 4, 6};
    const PreparedSequence subset = selectFrames(all, frames);
    REQUIRE(subset.frames.size() == 3);
    REQUIRE(subset.frameMotions.size() == 3);
    for (size_t i = 0; i < frames.size(); ++i) {
        CHECK(subset.frames[i] == all.frames[frames[i]]);
        CHECK(subset.frameNames[i] == all.frameNames[frames[i]]);
        CHECK(subset.frameMotions[i].rotation == all.frameMotions[frames[i]].rotation);
        CHECK(subset.toInputPlacement(static_cast<int>(i), subset.frames[i]) == all.toInputPlacement(frames[i], all.frames[frames[i]]));
    }
    CHECK(subset.faces == all.faces);
    CHECK(subset.normalization.scale == all.normalization.scale);
    CHECK(subset.normalization.offset == all.normalization.offset);
    CHECK(subset.globalMotionApplied == all.globalMotionApplied);
    REQUIRE(subset.sequences.size() == 2);
    CHECK(subset.sequences[0].frameCount == 1);
    CHECK(subset.sequences[1].firstFrame == 1);
    CHECK(subset.sequences[1].frameCount == 2);
}

TEST_CASE("solveDecomposition on planted bumps: the components reproduce the training frames and stay local", "[decomposition]") {
    const PlantedBumps p = plantedBumps(12);
    const int V = p.sequence.vertexCount(), T = p.sequence.triangleCount();
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        INFO(methodName(method));
        const DecompositionSettings settings = small(method);
        const PreparedSequence prepared = prepareSequence(p.sequence, settings);
        std::vector<std::string> stages;  // each stage once, in the order first reported (polls aside)
        const Decomposition d = solveDecomposition(prepared, settings, [&](const ProgressInfo& info) {
            if (!info.pollOnly && std::find(stages.begin(), stages.end(), info.stage) == stages.end()) stages.push_back(info.stage);
            return true;
        });
        // Both representations report their features frame by frame (representation.h).
        CHECK(stages == std::vector<std::string>{"geodesics", "features", "init", "iteration"});
        const Representation& r = representationOf(method);
        CHECK(d.method() == method);
        CHECK(d.blockSize() == r.blockSize());
        CHECK(d.elementCount() == (r.elementsAreTriangles() ? T : V));
        CHECK(d.componentCount() == 2);
        CHECK(d.frameCount() == 12);
        CHECK(d.frameNames == p.sequence.frameNames);
        CHECK(d.reference == prepared.frames[0]);
        CHECK(d.solution.components.cols() == d.blockSize() * d.elementCount());

        // W C reproduces the data matrix of the training frames.
        const Eigen::MatrixXd X = r.features(prepared.frames, d.reference, d.faces, settings.stretch);
        const Eigen::MatrixXd WC = d.solution.weights * d.solution.components;
        // Vertex features are linear in a bump's height; a bump's rotations and stretches are not,
        // and K = 2 linear components fit them less closely.
        CHECK(relative(WC, X) < (method == Method::Vertex ? 0.02 : 0.1));

        for (int k = 0; k < 2; ++k) {
            INFO("component " << k);
            const Eigen::VectorXd m = d.componentMagnitude(k);
            REQUIRE(m.size() == d.elementCount());
            // Each element's magnitude is the norm of its own block of b numbers.
            const int peak = static_cast<int>(std::max_element(m.data(), m.data() + m.size()) - m.data());
            CHECK(m(peak) == d.solution.components.row(k).segment(d.blockSize() * peak, d.blockSize()).norm());
            // A bump covers about a tenth of the grid: the support is local and not empty.
            const double share = d.supportShare(k);
            CHECK(share > 0.02);
            CHECK(share < 0.3);
            CHECK(share == Approx(static_cast<double>((m.array() > 0).count()) / m.size()).margin(0.01));
        }
        if (method == Method::Vertex) {
            // Vertex components are exactly zero away from both discs (the shrink's exact zeros).
            for (int k = 0; k < 2; ++k)
                for (int v = 0; v < V; ++v)
                    if (!p.discs[0][v] && !p.discs[1][v]) CHECK(d.componentMagnitude(k)(v) == 0.0);
        }
    }
}

TEST_CASE("solveDecomposition refuses parameters the representation's element count cannot take", "[decomposition]") {
    const PlantedBumps p = plantedBumps(4);
    const int V = p.sequence.vertexCount(), T = p.sequence.triangleCount();
    // K between the vertex count (441) and the triangle count (800): too many for vertex SPLOCS only.
    REQUIRE(V < 500);
    REQUIRE(T > 500);
    DecompositionSettings vertex = small(Method::Vertex);
    vertex.solver.components = 500;
    vertex.solver.iterations = 1;
    CHECK_THROWS_WITH(solveDecomposition(prepareSequence(p.sequence, vertex), vertex),
                      Catch::Contains("larger than the number of mesh elements (441)"));
    DecompositionSettings heat = small(Method::Vertex);
    heat.heatTimeFactor = 0;
    CHECK_THROWS_AS(solveDecomposition(prepareSequence(p.sequence, heat), heat), ParameterError);
    PreparedSequence one = prepareSequence(p.sequence, heat);
    one.frames.resize(1);
    CHECK_THROWS_AS(solveDecomposition(one, small(Method::Vertex)), InputError);
}
