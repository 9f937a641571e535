// Local edits (fit/local_editor.h): nothing beyond the falloff radius changes, the handles land on
// their targets, a stored edit gives back its pose, a second edit keeps the first, and bad edits
// are refused, and the offsets' carry makes no tent or crease at the handles and reaches each
// vertex by its carried share (the drag gesture: test_local_drag).
#include <catch2/catch.hpp>
#include <cstdio>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_edits.h"

using namespace sdg;

using namespace sdg::test;

TEST_CASE("a local edit puts the handle on its target and changes nothing beyond its radius", "[localedit]") {
    // From the rest pose and from a bent frame's weights (no undeformed region: the placement
    // alone would centre the whole mesh and let the edit slide it).
    for (const bool posed : {false, true})
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const LocalEditor editor(model);
        const int K = d.componentCount();
        const EditedPose rest{posed ? Eigen::VectorXd(d.solution.weights.row(d.frameCount() / 2).transpose())
                                    : Eigen::VectorXd::Zero(K),
                              {}};
        const Positions before = editor.pose(rest);
        const double diag = diagonal(before);
        const int handle = endVertex(before, true);
        // The tube's upper joint (at two thirds of its length) lies inside the radius: the
        // components can bend it.
        const double radius = 0.5;
        const VertexTargets target = dragOf(before, handle, Eigen::RowVector3d(0, 0.05 * diag, 0));  // in the bending plane
        const LocalEditFit fit = editor.fit(target, rest, radius, handleFitOptions());
        const double error = (fit.pose.row(handle) - target.positions.row(0)).norm() / diag;
        // Beyond the radius: the vertices whose own falloff is 0 and whose triangles' are too.
        const Eigen::VectorXd f = editor.vertexFalloffs({handle}, radius).col(0);
        double outside = 0, inside = 0;
        int outsideCount = 0;
        for (Eigen::Index v = 0; v < before.rows(); ++v) {
            const double moved = (fit.pose.row(v) - before.row(v)).norm() / diag;
            if (f(v) == 0) outside = std::max(outside, moved), ++outsideCount;
            else inside = std::max(inside, moved);
        }
        std::printf("%s from %s: handle error %.2e, largest motion beyond the radius %.2e, inside %.4f of the diagonal (%d of "
                    "%d vertices beyond), components took %.1f%% of the way\n",
                    method == Method::Vertex ? "vertex" : "dg", posed ? "a bent frame" : "rest", error, outside, inside, outsideCount,
                    static_cast<int>(before.rows()), 100 * fit.componentShare);
        INFO((method == Method::Vertex ? "vertex" : "dg") << (posed ? " from a bent frame" : " from rest"));
        REQUIRE(outsideCount > before.rows() / 4);
        CHECK(error < 1e-9);
        CHECK(inside > 0.04);
        // Vertex SPLOCS: the masked displacements are 0 there. Deformation gradients: the solve
        // holds the untouched vertices where the weights alone put them.
        CHECK(outside < 1e-12);
        CHECK(fit.componentShare > (posed ? 0.2 : 0.5));
        CHECK(fit.componentShare <= 1 + 1e-9);
    }
}

TEST_CASE("a stored local edit gives back its pose, and a second edit keeps the first", "[localedit]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO((method == Method::Vertex ? "vertex" : "dg"));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const LocalEditor editor(model);
        const int K = d.componentCount();
        EditedPose pose{Eigen::VectorXd::Constant(K, 0.2), {}};
        const Positions start = editor.pose(pose);
        const double diag = diagonal(start);
        const int top = endVertex(start, true), bottom = endVertex(start, false);
        const VertexTargets first = dragOf(start, top, Eigen::RowVector3d(0, 0.04 * diag, 0));
        const LocalEditFit a = editor.fit(first, pose, 0.25, handleFitOptions());
        pose.edits.push_back(a.edit);
        CHECK((editor.pose(pose) - a.pose).cwiseAbs().maxCoeff() < 1e-9 * diag);

        const VertexTargets second = dragOf(a.pose, bottom, Eigen::RowVector3d(0.04 * diag, 0, 0));
        const LocalEditFit b = editor.fit(second, pose, 0.25, handleFitOptions());
        pose.edits.push_back(b.edit);
        CHECK((editor.pose(pose) - b.pose).cwiseAbs().maxCoeff() < 1e-9 * diag);
        CHECK((b.pose.row(bottom) - second.positions.row(0)).norm() < 1e-9 * diag);
        // The first handle, at the other end of the tube, stays where the first edit put it.
        const double kept = (b.pose.row(top) - first.positions.row(0)).norm() / diag;
        std::printf("%s: the first handle moved %.2e of the diagonal by the second edit\n",
                    method == Method::Vertex ? "vertex" : "dg", kept);
        CHECK(kept < 1e-9);
        // The weights stay the user's: an edit is on top of them.
        CHECK(pose.weights == Eigen::VectorXd::Constant(K, 0.2));
    }
}

TEST_CASE("the falloff is 1 at its centres, 0 from the radius on, and falls with the distance", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    const LocalEditor editor(model);
    const Positions& x = d.reference;
    const int top = endVertex(x, true);
    const Eigen::VectorXd f = editor.falloff({top}, 0.3);
    CHECK(f(top) == 1.0);
    CHECK(f.minCoeff() == 0.0);
    CHECK(f.maxCoeff() == 1.0);
    // Along the tube's axis (the distance grows with z below the top), the falloff never rises.
    std::vector<std::pair<double, double>> byHeight;
    for (Eigen::Index v = 0; v < x.rows(); ++v)
        if (std::abs(x(v, 0) - x(top, 0)) < 1e-9 && std::abs(x(v, 1) - x(top, 1)) < 1e-9) byHeight.emplace_back(-x(v, 2), f(v));
    std::sort(byHeight.begin(), byHeight.end());
    REQUIRE(byHeight.size() >= 10);
    for (size_t i = 1; i < byHeight.size(); ++i) CHECK(byHeight[i].second <= byHeight[i - 1].second + 1e-12);
    // Two centres: the nearer one counts.
    const int bottom = endVertex(x, false);
    const Eigen::VectorXd both = editor.falloff({top, bottom}, 0.3);
    CHECK(both(top) == 1.0);
    CHECK(both(bottom) == 1.0);
    const Eigen::MatrixXd each = editor.vertexFalloffs({top, bottom}, 0.3);
    CHECK(each(top, 0) == 1.0);
    CHECK(each(top, 1) == 0.0);
}

TEST_CASE("bad local edits are refused with a message naming what is wrong", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const LocalEditor editor(model);
    const int V = static_cast<int>(d.reference.rows());
    CHECK_THROWS_WITH(editor.falloff({}, 0.2), Catch::Contains("at least one centre"));
    CHECK_THROWS_WITH(editor.falloff({V}, 0.2), Catch::Contains("vertex " + std::to_string(V) + " is out of range"));
    CHECK_THROWS_WITH(editor.falloff({0}, 0.0), Catch::Contains("radius must be > 0"));
    EditedPose wrong{Eigen::VectorXd::Zero(d.componentCount() + 1), {}};
    CHECK_THROWS_WITH(editor.pose(wrong), Catch::Contains("expected " + std::to_string(d.componentCount()) + " weights"));
    EditedPose edit{Eigen::VectorXd::Zero(d.componentCount()), {LocalEdit{{0, 1}, 0.2, Eigen::VectorXd::Zero(d.componentCount()), {}, Positions::Zero(1, 3)}}};
    CHECK_THROWS_WITH(editor.pose(edit), Catch::Contains("2 centres and 0 holds but 1 offsets"));
}

TEST_CASE("a held vertex inside the falloff stays, and does not widen what the edit moves", "[localedit]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO((method == Method::Vertex ? "vertex" : "dg"));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const LocalEditor editor(model);
        const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
        const Positions before = editor.pose(rest);
        const double diag = diagonal(before);
        const int top = endVertex(before, true);
        // A pin a fifth of the way down the tube: inside the top's falloff of 0.5.
        Eigen::Index pin = 0;
        (before.col(2).array() - (before(top, 2) - 0.2)).abs().minCoeff(&pin);
        VertexTargets targets;
        targets.vertices = {static_cast<int>(pin), top};  // the pin first: fit() sorts centres from holds
        targets.positions.resize(2, 3);
        targets.positions.row(0) = before.row(pin);
        targets.positions.row(1) = before.row(top) + Eigen::RowVector3d(0, 0.05 * diag, 0);
        const LocalEditFit fit = editor.fit(targets, rest, 0.5, handleFitOptions());
        CHECK(fit.edit.centres == std::vector<int>{top});
        CHECK(fit.edit.holds == std::vector<int>{static_cast<int>(pin)});
        CHECK((fit.pose.row(pin) - before.row(pin)).norm() < 1e-9 * diag);
        CHECK((fit.pose.row(top) - targets.positions.row(1)).norm() < 1e-9 * diag);
        // Nothing the dragged handle's falloff does not reach moves, though the pin's own would.
        const Eigen::VectorXd f = editor.vertexFalloffs({top}, 0.5).col(0);
        const Eigen::VectorXd g = editor.vertexFalloffs({static_cast<int>(pin)}, 0.5).col(0);
        double outside = 0;
        int pinOnly = 0;
        for (Eigen::Index v = 0; v < before.rows(); ++v)
            if (f(v) == 0) {
                outside = std::max(outside, (fit.pose.row(v) - before.row(v)).norm() / diag);
                pinOnly += g(v) > 0;
            }
        REQUIRE(pinOnly > 0);
        CHECK(outside < 1e-12);
        EditedPose stored = rest;
        stored.edits.push_back(fit.edit);
        CHECK((editor.pose(stored) - fit.pose).cwiseAbs().maxCoeff() < 1e-9 * diag);
    }
}

namespace {

// The tube's vertex model with every component 0: no component moves anything, so a local edit's
// offsets do all the work (what the components cannot reach, alone).
const Decomposition& stillTube() {
    static const Decomposition d = [] {
        Decomposition out = tubeDecomposition(Method::Vertex);
        out.solution.components.setZero();
        return out;
    }();
    return d;
}

// Three handles close to the tube's top (the top, the top ring's opposite side, three rings down),
// pulled different ways, and a pin between them: their falloffs overlap from 0.1 on.
VertexTargets overlappingHandles(const Positions& before, double diag, std::vector<int>& pins) {
    // tube(): 16 vertices around each ring, ring r's vertex a at r * 16 + a.
    const int around = 16, top = endVertex(before, true), ring = top / around, a = top % around;
    const int opposite = ring * around + (a + around / 2) % around, below = (ring - 3) * around + a;
    VertexTargets t;
    t.vertices = {top, opposite, below, (ring - 2) * around + (a + 4) % around};
    pins = {t.vertices[3]};
    t.positions.resize(4, 3);
    t.positions.row(0) = before.row(top) + diag * Eigen::RowVector3d(0.04, 0.01, 0.02);
    t.positions.row(1) = before.row(opposite) + diag * Eigen::RowVector3d(-0.05, 0.0, 0.0);
    t.positions.row(2) = before.row(below) + diag * Eigen::RowVector3d(0.0, 0.03, -0.01);
    t.positions.row(3) = before.row(t.vertices[3]);
    return t;
}

// The tube of one method at rest in an editor, with overlappingHandles on it.
struct OverlappingTube {
    explicit OverlappingTube(Method method)
        : d(tubeDecomposition(method)), model(d), editor(model), rest{Eigen::VectorXd::Zero(d.componentCount()), {}},
          before(editor.pose(rest)), diag(diagonal(before)), targets(overlappingHandles(before, diag, pins)) {}
    const Decomposition& d;
    const PoseModel model;
    const LocalEditor editor;
    const EditedPose rest;
    const Positions before;
    const double diag;
    std::vector<int> pins;
    const VertexTargets targets;
};

}  // namespace

TEST_CASE("overlapping handles at falloffs 0.1-0.8 never move a vertex beyond its handle's target distance", "[localedit]") {
    // A body no component deforms: everything the edit does is its offsets' carry.
    const Decomposition& d = stillTube();
    const PoseModel model(d);
    const LocalEditor editor(model);
    const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
    const Positions before = editor.pose(rest);
    const double diag = diagonal(before);
    std::vector<int> pins;
    const VertexTargets targets = overlappingHandles(before, diag, pins);
    double farthest = 0;
    for (Eigen::Index h = 0; h < targets.positions.rows(); ++h)
        farthest = std::max(farthest, (targets.positions.row(h) - before.row(targets.vertices[static_cast<size_t>(h)])).norm());
    for (const double radius : {0.1, 0.2, 0.3, 0.5, 0.8}) {
        const LocalEditFit fit = editor.fit(targets, rest, radius, handleFitOptions());
        const double moved = (fit.pose - before).rowwise().norm().maxCoeff();
        double handle = 0;
        for (size_t h = 0; h < targets.vertices.size(); ++h)
            handle = std::max(handle, (fit.pose.row(targets.vertices[h]) - targets.positions.row(static_cast<Eigen::Index>(h))).norm());
        std::printf("falloff %.1f: the farthest vertex moved %.4f of the diagonal, the farthest handle target is %.4f away; "
                    "worst handle %.1e\n", radius, moved / diag, farthest / diag, handle / diag);
        INFO("falloff " << radius);
        CHECK(moved <= farthest * (1 + 1e-9));
        CHECK(handle < 1e-9 * diag);  // the handles land, the pin holds
        CHECK((fit.pose.row(pins[0]) - before.row(pins[0])).norm() < 1e-9 * diag);
    }
}

TEST_CASE("a local edit's offsets carry no vertex farther than the farthest handle's offset", "[localedit]") {
    // With components (deformation gradients and vertex SPLOCS): the offsets' field (the pose
    // minus the same edit without offsets) is never larger than what is missing at the handles.
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        const OverlappingTube tube(method);
        const LocalEditor& editor = tube.editor;
        const EditedPose& rest = tube.rest;
        const VertexTargets& targets = tube.targets;
        const double diag = tube.diag;
        for (const double radius : {0.1, 0.3, 0.8}) {
            const LocalEditFit fit = editor.fit(targets, rest, radius, handleFitOptions());
            EditedPose bare = rest;
            bare.edits.push_back(fit.edit);
            bare.edits.back().offsets.resize(0, 3);
            const Positions components = editor.pose(bare);
            double missing = 0;
            for (size_t h = 0; h < targets.vertices.size(); ++h)
                missing = std::max(missing, (targets.positions.row(static_cast<Eigen::Index>(h)) - components.row(targets.vertices[h])).norm());
            const double field = (fit.pose - components).rowwise().norm().maxCoeff();
            INFO((method == Method::Vertex ? "vertex" : "dg") << ", falloff " << radius);
            CHECK(field <= missing * (1 + 1e-9) + 1e-12 * diag);
        }
    }
}

TEST_CASE("a local edit's carried share is 1 at its handles, 0 beyond its radius, and what one offset at all of them moves", "[localedit]") {
    // LocalEditor::carriedShare, which `fit --handles --falloff R` fades into mesh IK's pose by.
    const OverlappingTube tube(Method::DeformationGradient);
    const LocalEditor& editor = tube.editor;
    const EditedPose& rest = tube.rest;
    const double diag = tube.diag;
    for (const double radius : {0.1, 0.3, 0.8}) {
        INFO("falloff " << radius);
        const LocalEditFit fit = editor.fit(tube.targets, rest, radius, handleFitOptions());
        const Eigen::VectorXd share = editor.carriedShare(fit.edit);
        REQUIRE(share.size() == tube.before.rows());
        CHECK(share.minCoeff() >= 0);
        CHECK(share.maxCoeff() <= 1 + 1e-12);
        const Eigen::MatrixXd f = editor.vertexFalloffs(fit.edit.centres, radius);
        // A carried handle: the centres, and a hold inside the region (one outside cannot move).
        for (const int v : fit.edit.centres) CHECK(share(v) == Approx(1).margin(1e-9));
        for (const int v : fit.edit.holds) CHECK(share(v) == Approx(f.row(v).maxCoeff() > 0 ? 1 : 0).margin(1e-9));
        int beyond = 0;
        for (Eigen::Index v = 0; v < f.rows(); ++v)
            if (f.row(v).maxCoeff() == 0) {
                ++beyond;
                CHECK(share(v) == 0);
            }
        if (radius < 0.5) CHECK(beyond > 0);  // at 0.8 the region holds the whole tube
        // The same offset at every handle moves each vertex by its share of it.
        EditedPose bare = rest, same = rest;
        bare.edits.push_back(fit.edit);
        bare.edits.back().offsets.setZero();
        same.edits.push_back(fit.edit);
        same.edits.back().offsets.rowwise() = Eigen::RowVector3d(0.01, -0.02, 0.03) * diag;
        const Positions moved = editor.pose(same) - editor.pose(bare);
        const Positions expected = share * (Eigen::RowVector3d(0.01, -0.02, 0.03) * diag);
        CHECK((moved - expected).cwiseAbs().maxCoeff() < 1e-12 * diag);
    }
}

TEST_CASE("a local edit's offsets bend the surface no more sharply than a smooth fade: no tent at the handles", "[localedit]") {
    // The still tube (everything the edit does is its offsets' carry): a vertex three rings below
    // the top pulled, then it and the opposite side of its ring pulled different ways (their
    // falloffs overlap). The crease measure (tests/support.h) of the edit's displacement against
    // that of a smoothstep fade over the same radius from the same centres (the harmonic carry's
    // tent measured 59-304 here, against 11-34 for the fade; the bounded biharmonic one 15-48).
    const Decomposition& d = stillTube();
    const PoseModel model(d);
    const LocalEditor editor(model);
    const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
    const Positions before = editor.pose(rest);
    const double diag = diagonal(before);
    const int around = 16, below = endVertex(before, true) - 3 * around;  // tube(): ring r's vertex a at r * 16 + a
    const int opposite = (below / around) * around + (below % around + around / 2) % around;
    for (const int handles : {1, 2}) {
        VertexTargets targets;
        targets.vertices = {below, opposite};
        targets.positions.resize(2, 3);
        targets.positions.row(0) = before.row(below) + diag * Eigen::RowVector3d(0.0, 0.03, -0.01);
        targets.positions.row(1) = before.row(opposite) + diag * Eigen::RowVector3d(-0.05, 0.0, 0.0);
        targets.vertices.resize(static_cast<size_t>(handles));
        targets.positions.conservativeResize(handles, 3);
        for (const double radius : {0.2, 0.5}) {
            const LocalEditFit fit = editor.fit(targets, rest, radius, handleFitOptions());
            Positions fade = Positions::Zero(before.rows(), 3);
            fade.col(0) = editor.falloff(targets.vertices, radius);  // per vertex (vertex SPLOCS)
            const double reach = radius * diag;
            const double edit = creaseMeasure(fit.pose - before, before, d.faces, reach);
            const double smooth = creaseMeasure(fade, before, d.faces, reach);
            std::printf("%d handle(s), falloff %.1f: crease measure of the edit %.1f, of a smoothstep fade %.1f\n", handles, radius,
                        edit, smooth);
            INFO(handles << " handle(s), falloff " << radius);
            CHECK(edit < 3 * smooth);
        }
    }
}

TEST_CASE("an editor prepared before its first edit gives the same bits as one that prepares on the way", "[localedit]") {
    // The studio prepares the editor when a result opens (LocalEditor::prepare): the geodesics and
    // the Laplacian must be the ones the first edit would have made itself.
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const LocalEditor lazy(model), prepared(model);
        prepared.prepare();
        prepared.prepare();  // twice: nothing made again
        const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
        const Positions before = lazy.pose(rest);
        const int handle = endVertex(before, true);
        const VertexTargets target = dragOf(before, handle, Eigen::RowVector3d(0, 0.05 * diagonal(before), 0));
        const LocalEditFit a = lazy.fit(target, rest, 0.3, handleFitOptions());
        const LocalEditFit b = prepared.fit(target, rest, 0.3, handleFitOptions());
        CHECK(a.pose == b.pose);
        CHECK(a.edit.change == b.edit.change);
        CHECK(a.edit.offsets == b.edit.offsets);
        CHECK(lazy.falloff({handle}, 0.3) == prepared.falloff({handle}, 0.3));
    }
}
