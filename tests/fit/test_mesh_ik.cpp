// MeshIk: known answers (planted blends that markers determine, for deformation gradients and
// vertex SPLOCS), handles exactly on their targets, no bulge where handles overlap, the same
// bits at 1 and 2 threads.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/core/thread_scope.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/marker_fit.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_handles.h"  // targetsOf

using namespace sdg;
using sdg::test_tube::targetsOf;

namespace {

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// A hand-made deformation-gradient decomposition of an icosphere whose components are constant
// stretches of the whole surface (xx, yy and yz): every blend is a linear map of the sphere, so it
// is integrable, and markers of a blended, rotated, moved sphere determine the weights.
Decomposition stretchDecomposition() {
    const TriangleMesh sphere = test::icosphere(3);
    Decomposition d;
    d.settings.method = Method::DeformationGradient;
    d.settings.stretch = StretchRepresentation::Linear;
    d.faces = sphere.faces;
    d.reference = sphere.vertices;
    const int T = static_cast<int>(d.faces.rows());
    d.solution.components = Eigen::MatrixXd::Zero(3, 9 * T);
    for (int f = 0; f < T; ++f) {
        d.solution.components(0, 9 * f + 3) = 1.0;  // p_a: xx
        d.solution.components(1, 9 * f + 4) = 1.0;  // p_b: yy
        d.solution.components(2, 9 * f + 8) = 1.0;  // p_f: yz
    }
    d.solution.weights = Eigen::MatrixXd(4, 3);
    d.solution.weights << 0, 0, 0, 0.2, 0.1, 0.0, -0.1, 0.2, 0.1, 0.1, -0.1, -0.1;
    d.frameNames = {"0", "1", "2", "3"};
    return d;
}

}  // namespace

TEST_CASE("markers of an integrable deformation-gradient blend give back its weights and rotation", "[meshik]") {
    const Decomposition d = stretchDecomposition();
    const PoseModel model(d);
    const Eigen::Vector3d planted(0.3, -0.2, 0.15);
    Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
    p(0, 0) += planted(0);
    p(1, 1) += planted(1);
    p(1, 2) = p(2, 1) = planted(2);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Positions truth = d.reference * (rotation * p).transpose();
    truth.rowwise() += Eigen::RowVector3d(0.5, -1.0, 2.0);
    const VertexTargets targets = targetsOf(truth, farthestPointMarkers(d.reference, 12));
    MeshIkOptions options;
    options.prior = 0;
    options.freeRotation = true;
    const HandleFit fit = fitHandlesMeshIk(model, targets, options);
    INFO("objective " << fit.fit.objective << ", " << fit.fit.iterations << " linearisations, weights " << fit.fit.weights.transpose());
    CHECK((fit.fit.weights - planted).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((fit.motion.rotation - rotation).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((fit.pose - truth).rowwise().norm().maxCoeff() < 1e-6 * diagonal(truth));
    CHECK(fit.worstDistance < 1e-9 * diagonal(truth));
}

TEST_CASE("markers of a vertex-SPLOCS training frame give back its weights", "[meshik]") {
    const MeshSequence example = loadSequenceFolder(test::sourcePath("resources/example"));
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 6;
    s.solver.iterations = 4;
    s.globalMotion = Toggle::Off;
    const Decomposition d = decompose(example, s);
    const PoseModel model(d);
    const int frame = d.frameCount() / 2;
    const Eigen::VectorXd planted = d.solution.weights.row(frame).transpose();
    const Positions truth = model.pose(planted);  // reference + C w, input units
    // 12 markers: 36 coordinates for 6 weights and the rotation (the translation is the markers').
    const VertexTargets targets = targetsOf(truth, farthestPointMarkers(d.reference, 12));
    MeshIkOptions options;
    options.prior = 0;
    options.freeRotation = true;
    const HandleFit fit = fitHandlesMeshIk(model, targets, options);
    CHECK((fit.fit.weights - planted).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, planted.cwiseAbs().maxCoeff()));
    CHECK((fit.pose - truth).rowwise().norm().maxCoeff() < 1e-6 * diagonal(truth));
    CHECK(fit.worstDistance < 1e-9 * diagonal(truth));
}

TEST_CASE("overlapping handles moved together: no bulge at any spacing", "[meshik]") {
    // No live component: the pose is the carry alone (the rest's gradients with the handles as
    // constraints). The local edit's kernels added up where their falloffs overlapped (a bulge
    // of up to twice the handles' motion); the harmonic carry obeys the maximum principle (no
    // vertex moves farther than the handles: the icosphere's cotangent weights are positive), the
    // biharmonic one is smooth (C1 at the handles) and overshoots a little, by 26% at most here
    // and less the closer the handles are (two close handles act as one).
    Decomposition d = stretchDecomposition();
    d.solution.components.setZero();
    const PoseModel model(d);
    const Positions& rest = d.reference;
    const Eigen::RowVector3d shift(0.05, 0.2, -0.1);
    for (MeshIkCarry carry : {MeshIkCarry::Harmonic, MeshIkCarry::Biharmonic}) {
        double previous = 0;
        for (double spacing : {0.1, 0.2, 0.3, 0.5, 0.8}) {
            // Two handles `spacing` of the diagonal apart (the nearest vertex to that distance
            // from vertex 0) moved by `shift`, the vertex farthest from both pinned.
            const double diag = diagonal(rest);
            const Eigen::VectorXd from0 = (rest.rowwise() - rest.row(0)).rowwise().norm();
            Eigen::Index second = 0;
            (from0.array() - spacing * diag).abs().minCoeff(&second);
            Eigen::Index pin = 0;
            (from0 + (rest.rowwise() - rest.row(second)).rowwise().norm()).maxCoeff(&pin);
            VertexTargets targets = targetsOf(rest, {0, static_cast<int>(second), static_cast<int>(pin)});
            targets.positions.row(0) += shift;
            targets.positions.row(1) += shift;
            MeshIkOptions options;
            options.carry = carry;
            options.freeRotation = false;  // a drag in the reference placement
            const HandleFit fit = fitHandlesMeshIk(model, targets, options);
            const double moved = (fit.pose - rest).rowwise().norm().maxCoeff();
            INFO("spacing " << spacing << (carry == MeshIkCarry::Harmonic ? ", harmonic" : ", biharmonic"));
            if (carry == MeshIkCarry::Harmonic) {
                CHECK(moved <= shift.norm() * (1 + 1e-9));
            } else {
                CHECK(moved <= 1.3 * shift.norm());
                CHECK(moved >= previous);  // the overshoot grows with the spacing: no doubling where they overlap
                previous = moved;
            }
            CHECK((fit.pose.row(pin) - rest.row(pin)).norm() < 1e-9);
            CHECK(fit.worstDistance < 1e-9 * diag);
        }
    }
}

TEST_CASE("mesh IK on 12 markers of an unseen frame: the same bits at 1 and 2 threads, handles within 1e-9", "[meshik]") {
    const MeshSequence example = loadSequenceFolder(test::sourcePath("resources/example"));
    MeshSequence train;
    train.faces = example.faces;
    for (int f = 0; f < example.frameCount(); f += 2) {
        train.frames.push_back(example.frames[f]);
        train.frameNames.push_back(example.frameNames[f]);
    }
    DecompositionSettings s;
    s.solver.components = 8;
    s.solver.iterations = 4;
    s.globalMotion = Toggle::Off;
    const Decomposition d = decompose(train, s);
    const PoseModel model(d);
    // The unseen frame that moves farthest from the rest.
    int farthest = 1;
    for (int f = 1; f < example.frameCount(); f += 2)
        if ((example.frames[f] - example.frames[0]).norm() > (example.frames[farthest] - example.frames[0]).norm()) farthest = f;
    const Positions& unseen = example.frames[farthest];
    const VertexTargets targets = targetsOf(unseen, farthestPointMarkers(d.reference, 12));
    HandleFit one, two;
    {
        ThreadScope threads(1);
        one = fitHandlesMeshIk(model, targets);
    }
    {
        ThreadScope threads(2);
        two = fitHandlesMeshIk(model, targets);
    }
    CHECK(one.fit.weights == two.fit.weights);
    CHECK(one.pose == two.pose);
    CHECK(one.fit.objective == two.fit.objective);
    CHECK(one.worstDistance < 1e-9 * diagonal(unseen));
    // The data count: the fit is much closer to the frame than the rest pose, and closer than the
    // weights alone (the weight fit's old default, fit --falloff 0).
    const double restRms = (d.normalization.toInput(d.reference) - unseen).norm();
    WeightFit weightFit(model);
    const HandleFit alone = fitHandles(model, weightFit, targets, Eigen::VectorXd::Zero(d.componentCount()), handleFitOptions());
    CHECK((one.pose - unseen).norm() < (alone.pose - unseen).norm());
    INFO("frame " << farthest << ", rest " << restRms << ", weights alone " << (alone.pose - unseen).norm() << ", objective " << one.fit.objective << ", " << one.fit.iterations << " linearisations, weights " << one.fit.weights.transpose()
         << ", worst vertex " << (one.pose - unseen).rowwise().norm().maxCoeff() << ", rotation " << one.motion.rotation);
    CHECK((one.pose - unseen).norm() < 0.5 * restRms);
}

TEST_CASE("mesh IK reports each linearisation, stops when asked and computes the same with or without a listener", "[meshik]") {
    const MeshSequence example = loadSequenceFolder(test::sourcePath("resources/example"));
    DecompositionSettings s;
    s.solver.components = 6;
    s.solver.iterations = 3;
    s.globalMotion = Toggle::Off;
    const Decomposition d = decompose(example, s);
    const PoseModel model(d);
    const VertexTargets targets = targetsOf(example.frames[25], farthestPointMarkers(d.reference, 12));
    const HandleFit quiet = fitHandlesMeshIk(model, targets);
    int calls = 0, lastStep = 0;
    bool ascending = true;
    const HandleFit heard = fitHandlesMeshIk(model, targets, {}, nullptr, [&](const ProgressInfo& info) {
        ascending = ascending && info.stage == "mesh IK" && info.step > lastStep;
        lastStep = info.step;
        ++calls;
        return true;
    });
    CHECK(heard.fit.weights == quiet.fit.weights);
    CHECK(heard.pose == quiet.pose);
    CHECK(ascending);
    // One report per linearisation that was made (the count the fit gives includes each start's
    // first evaluation, which is not a linearisation).
    CHECK(calls >= 1);
    CHECK(calls <= quiet.fit.iterations);
    // Cancelled at the third report: nothing is returned.
    int seen = 0;
    CHECK_THROWS_AS(fitHandlesMeshIk(model, targets, {}, nullptr, [&](const ProgressInfo&) { return ++seen < 3; }), Cancelled);
    CHECK(seen == 3);
}
