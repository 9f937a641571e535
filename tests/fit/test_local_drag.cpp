// A drag gesture (fit/local_drag.h): its updates end where one fit to the last target ends, and a
// drag refuses targets that do not match its centres and holds, and a drag gives the same bits at
// 1 and 2 threads.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_drag.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "tube_edits.h"

using namespace sdg;
using namespace sdg::test;

namespace {

// The DG tube at rest with its top end's vertex to drag (the drag tests' fixture), and a gesture's
// update options (as the studio's moves: one rank-one step, one relaxation).
struct TubeAtRest {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model{d};
    const LocalEditor editor{model};
    const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
    const Positions before = editor.pose(rest);
    const double diag = diagonal(before);
    const int handle = endVertex(before, true);
};

WeightFitOptions gestureUpdate() {
    WeightFitOptions update = handleFitOptions();
    update.rankOneUpdates = true;
    update.reachStages = 1;
    return update;
}

}  // namespace

TEST_CASE_METHOD(TubeAtRest, "a local drag's updates end where one fit to the last target ends", "[localedit]") {
    LocalDrag drag(editor, rest, {handle}, 0.3);
    const WeightFitOptions update = gestureUpdate();
    LocalEditFit last;
    for (int step = 1; step <= 5; ++step) {
        const Positions target = before.row(handle) + Eigen::RowVector3d(0.01 * step * diag, 0, 0);
        last = drag.update(target, update, true);
        CHECK((last.pose.row(handle) - target).norm() < 1e-9 * diag);
    }
    const Positions target = before.row(handle) + Eigen::RowVector3d(0.05 * diag, 0, 0);
    const LocalEditFit settled = drag.update(target, handleFitOptions());
    const LocalEditFit once = editor.fit(dragOf(before, handle, Eigen::RowVector3d(0.05 * diag, 0, 0)), rest, 0.3, handleFitOptions());
    CHECK((settled.pose.row(handle) - target).norm() < 1e-9 * diag);
    CHECK((settled.pose - once.pose).rowwise().norm().maxCoeff() < 0.01 * diag);
}

TEST_CASE_METHOD(TubeAtRest, "a drag's release settles to the same bits whatever path its updates took", "[localedit]") {
    const WeightFitOptions update = gestureUpdate();
    const Eigen::RowVector3d released(0.05 * diag, 0.02 * diag, 0);
    // Two gestures to the same release: one by five small moves, one by a detour (as a busy
    // machine drops some moves and the updates follow another path into another minimum).
    LocalDrag steady(editor, rest, {handle}, 0.3), detour(editor, rest, {handle}, 0.3);
    for (int step = 1; step <= 5; ++step) steady.update(before.row(handle) + released * (step / 5.0), update, true);
    detour.update(before.row(handle) + Eigen::RowVector3d(-0.04 * diag, 0.06 * diag, 0.03 * diag), update, true);
    const Positions target = before.row(handle) + released;
    const LocalEditFit a = steady.settle(target, handleFitOptions()), b = detour.settle(target, handleFitOptions());
    const LocalEditFit once = editor.fit(dragOf(before, handle, released), rest, 0.3, handleFitOptions());
    CHECK(a.pose == b.pose);
    CHECK(a.edit.change == b.edit.change);
    CHECK(a.edit.offsets == b.edit.offsets);
    CHECK(a.pose == once.pose);
    CHECK((a.pose.row(handle) - target).norm() < 1e-9 * diag);
    // A plain update from the last one's change lands elsewhere in the bits: the path shows.
    const LocalEditFit path = detour.update(target, handleFitOptions());
    INFO("the detour's plain update is " << (path.pose - a.pose).cwiseAbs().maxCoeff() / diag << " of the diagonal from the settle");
    CHECK(!(path.pose == a.pose));
}

TEST_CASE("a local drag refuses targets that are not one per centre and hold", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const LocalEditor editor(model);
    LocalDrag drag(editor, EditedPose{Eigen::VectorXd::Zero(d.componentCount()), {}}, {0}, 0.2);
    CHECK_THROWS_WITH(drag.update(Positions::Zero(2, 3), handleFitOptions()), Catch::Contains("1 centres and 0 holds but 2 targets"));
    CHECK(drag.centres() == std::vector<int>{0});
    CHECK(drag.holds().empty());
}

TEST_CASE("a local edit and its carry give the same bits at 1 and 2 threads", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
    auto run = [&](int threads) {
        omp_set_num_threads(threads);
        const LocalEditor editor(model);
        const Positions before = editor.pose(rest);
        const double diag = diagonal(before);
        const int top = endVertex(before, true), bottom = endVertex(before, false);
        VertexTargets targets;
        targets.vertices = {top, bottom};
        targets.positions.resize(2, 3);
        targets.positions.row(0) = before.row(top) + Eigen::RowVector3d(0.03 * diag, 0.02 * diag, 0);
        targets.positions.row(1) = before.row(bottom);
        const LocalEditFit fit = editor.fit(targets, rest, 0.4, handleFitOptions());
        EditedPose stored = rest;
        stored.edits.push_back(fit.edit);
        return std::make_pair(fit.pose, editor.pose(stored));
    };
    const int threads = omp_get_max_threads();
    const auto one = run(1), two = run(2);
    omp_set_num_threads(threads);
    CHECK(one.first == two.first);
    CHECK(one.second == two.second);
}

TEST_CASE("a drag among alike masked components does not run their weights off, and moves the mesh the way the data does", "[localedit]") {
    // The screenshot runner's drag (scripts/studio-screenshots.sh): the example at K = 8 and 10
    // iterations, three broad components at weights 1, 0.8 and 0.8, a vertex near the bar's end
    // pulled 80% of the way to frame 10's place (a quarter of the diagonal), the far end pinned.
    // Without the pull on the change (kLocalEditPull) the fit ran to changes of -710 and +61
    // that cancel at the handle and stretched edges beside it 5.9 times. Frame 10 (the source's
    // frame_100.obj) grows a branch at that end, so the edit raises one: what it moves must move
    // towards the frame (a bulge or a spike of the fit's own would not).
    DecompositionSettings settings;
    settings.solver.components = 8;
    settings.solver.iterations = 10;
    const Decomposition d = decompose(loadSequenceFolder(test::sourcePath("resources/example")), settings);
    const PoseModel model(d);
    const LocalEditor editor(model);
    Eigen::VectorXd w0 = Eigen::VectorXd::Zero(8);
    w0(2) = 0.8, w0(6) = 0.8, w0(7) = 1.0;
    const EditedPose before{w0, {}};
    const Positions now = editor.pose(before);
    const Positions goal = model.pose(d.solution.weights.row(10).transpose());
    VertexTargets targets;
    targets.vertices = {325, 543};
    targets.positions.resize(2, 3);
    targets.positions.row(0) = now.row(325) + 0.8 * (goal.row(325) - now.row(325));
    targets.positions.row(1) = now.row(543);
    const double diag = diagonal(now);
    double stretchedMost = 0;
    for (const double falloff : {0.2, 0.5}) {
        INFO("falloff " << falloff);
        const LocalEditFit fit = editor.fit(targets, before, falloff, handleFitOptions());
        CHECK((fit.pose.row(325) - targets.positions.row(0)).norm() < 1e-9);
        CHECK(fit.edit.change.cwiseAbs().maxCoeff() < 20);  // the training weights lie within [-1, 1]
        double stretch = 0;
        for (Eigen::Index f = 0; f < d.faces.rows(); ++f)
            for (int e = 0; e < 3; ++e) {
                const int i = d.faces(f, e), j = d.faces(f, (e + 1) % 3);
                stretch = std::max(stretch, (fit.pose.row(i) - fit.pose.row(j)).norm() / (now.row(i) - now.row(j)).norm());
            }
        stretchedMost = std::max(stretchedMost, stretch);
        // The vertices the edit moves by more than 5% of the diagonal: the direction of their
        // motion against the way to the frame (median cosine), and how many end nearer to it.
        std::vector<double> cosines;
        int nearer = 0;
        for (Eigen::Index v = 0; v < now.rows(); ++v) {
            const Eigen::RowVector3d moved = fit.pose.row(v) - now.row(v), way = goal.row(v) - now.row(v);
            if (moved.norm() <= 0.05 * diag) continue;
            cosines.push_back(moved.dot(way) / (moved.norm() * way.norm() + 1e-300));
            nearer += (fit.pose.row(v) - goal.row(v)).norm() < way.norm();
        }
        REQUIRE(cosines.size() >= 10);
        std::nth_element(cosines.begin(), cosines.begin() + static_cast<std::ptrdiff_t>(cosines.size() / 2), cosines.end());
        CHECK(cosines[cosines.size() / 2] > 0.9);
        CHECK(nearer >= 0.9 * static_cast<double>(cosines.size()));
    }
    CHECK(stretchedMost < 3);
}
