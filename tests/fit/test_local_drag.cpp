// A drag gesture (fit/local_drag.h): its updates end where one fit to the last target ends, and a
// drag refuses targets that do not match its centres and holds.
#include <catch2/catch.hpp>

#include "sparsedg/fit/local_drag.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"
#include "tube_edits.h"

using namespace sdg;
using namespace sdg::test;

TEST_CASE("a local drag's updates end where one fit to the last target ends", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const LocalEditor editor(model);
    const EditedPose rest{Eigen::VectorXd::Zero(d.componentCount()), {}};
    const Positions before = editor.pose(rest);
    const double diag = diagonal(before);
    const int handle = endVertex(before, true);
    LocalDrag drag(editor, rest, {handle}, 0.3);
    WeightFitOptions update = handleFitOptions();
    update.rankOneUpdates = true;
    update.reachStages = 1;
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

TEST_CASE("a local drag refuses targets that are not one per centre and hold", "[localedit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const LocalEditor editor(model);
    LocalDrag drag(editor, EditedPose{Eigen::VectorXd::Zero(d.componentCount()), {}}, {0}, 0.2);
    CHECK_THROWS_WITH(drag.update(Positions::Zero(2, 3), handleFitOptions()), Catch::Contains("1 centres and 0 holds but 2 targets"));
    CHECK(drag.centres() == std::vector<int>{0});
    CHECK(drag.holds().empty());
}
