// WeightFit: the analytic Jacobian against central differences of PoseModel's own poses, planted
// weights recovered from a few pinned vertices, bounds, and a fit that never worsens its start.
#include <catch2/catch.hpp>
#include <algorithm>
#include <iomanip>
#include <random>

#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/fit/weight_fit.h"
#include "../support.h"

using namespace sdg;

namespace {

const MeshSequence& example() {
    static const MeshSequence sequence = loadSequenceFolder(test::sourcePath("resources/example"));
    return sequence;
}

Decomposition exampleDecomposition(Method method, StretchRepresentation stretch = StretchRepresentation::Log,
                                   const std::vector<int>& frames = {}) {
    DecompositionSettings s;
    s.method = method;
    s.stretch = stretch;
    s.solver.components = 10;
    s.solver.iterations = 6;
    s.globalMotion = Toggle::Off;  // the frames stay in the input placement (held-out frames need no motion)
    if (frames.empty()) return decompose(example(), s);
    MeshSequence subset;
    subset.faces = example().faces;
    for (int f : frames) {
        subset.frames.push_back(example().frames[f]);
        subset.frameNames.push_back(example().frameNames[f]);
    }
    return decompose(subset, s);
}

std::vector<int> randomVertices(int count, int vertexCount, unsigned seed) {
    std::vector<int> all(vertexCount);
    for (int v = 0; v < vertexCount; ++v) all[v] = v;
    std::mt19937 rng(seed);
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(count);
    return all;
}

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

VertexTargets targetsFrom(const Positions& poseNormalised, const std::vector<int>& vertices) {
    VertexTargets t;
    t.vertices = vertices;
    t.positions.resize(static_cast<int>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) t.positions.row(static_cast<int>(i)) = poseNormalised.row(vertices[i]);
    t.normalised = true;
    return t;
}

// The Reference placement of FitPlacement: the edited pose's (deformation gradients: undeformed
// regions in place, pose_placement.h) on the plain solve, PoseModel::previewPoseNormalised: the
// pose the fit models (the settled pose stiffens undeformed triangles, one factorisation each).
Positions placed(const PoseModel& model, const Eigen::VectorXd& w) { return model.previewPoseNormalised(w); }

// Max |J - J_fd| / max |J| over the targets' rows, J_fd from PoseModel::poseNormalised.
double jacobianError(const Decomposition& d, const Eigen::VectorXd& w, JacobianMode mode) {
    const PoseModel model(d);
    WeightFit fit(model);
    const std::vector<int> vertices = randomVertices(20, static_cast<int>(d.reference.rows()), 7);
    fit.setTargets(targetsFrom(placed(model, w), vertices), FitPlacement::Reference, mode);
    Eigen::MatrixXd jacobian;
    const Positions x = fit.targetPositions(w, &jacobian);
    // The positions themselves are PoseModel's.
    const Positions pose = placed(model, w);
    for (size_t i = 0; i < vertices.size(); ++i)
        CHECK((x.row(static_cast<int>(i)) - pose.row(vertices[i])).norm() < 1e-12);
    const double h = 1e-5;
    Eigen::MatrixXd numeric(jacobian.rows(), jacobian.cols());
    for (int k = 0; k < d.componentCount(); ++k) {
        Eigen::VectorXd plus = w, minus = w;
        plus(k) += h;
        minus(k) -= h;
        const Positions a = placed(model, plus), b = placed(model, minus);
        for (size_t i = 0; i < vertices.size(); ++i)
            numeric.block<3, 1>(3 * static_cast<int>(i), k) =
                (a.row(vertices[i]) - b.row(vertices[i])).transpose() / (2 * h);
    }
    REQUIRE(jacobian.cwiseAbs().maxCoeff() > 1e-3);
    return (jacobian - numeric).cwiseAbs().maxCoeff() / jacobian.cwiseAbs().maxCoeff();
}

Eigen::VectorXd randomWeights(int K, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.3, 1.0);
    Eigen::VectorXd w(K);
    for (int k = 0; k < K; ++k) w(k) = u(rng);
    return w;
}

}  // namespace

TEST_CASE("the deformation-gradient Jacobian matches central differences", "[weightfit][slow]") {
    for (StretchRepresentation stretch : {StretchRepresentation::Log, StretchRepresentation::Linear}) {
        const Decomposition d = exampleDecomposition(Method::DeformationGradient, stretch);
        const int K = d.componentCount();
        for (JacobianMode mode : {JacobianMode::Forward, JacobianMode::Adjoint}) {
            INFO("stretch " << (stretch == StretchRepresentation::Log ? "log" : "linear") << ", mode "
                            << (mode == JacobianMode::Forward ? "forward" : "adjoint"));
            // At rest (all weights 0) every stretch has repeated eigenvalues.
            CHECK(jacobianError(d, Eigen::VectorXd::Zero(K), mode) < 1e-6);
            CHECK(jacobianError(d, randomWeights(K, 3), mode) < 1e-6);
            CHECK(jacobianError(d, d.solution.weights.row(d.frameCount() - 1).transpose(), mode) < 1e-6);
        }
    }
}

TEST_CASE("the vertex Jacobian matches central differences", "[weightfit]") {
    const Decomposition d = exampleDecomposition(Method::Vertex);
    CHECK(jacobianError(d, randomWeights(d.componentCount(), 5), JacobianMode::Automatic) < 1e-6);
}

TEST_CASE("20 pinned vertices of a training frame's pose give back its whole pose", "[weightfit][slow]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO("method " << methodName(method));
        const Decomposition d = exampleDecomposition(method);
        const PoseModel model(d);
        WeightFit fit(model);
        const int f = d.frameCount() / 2;
        const Eigen::VectorXd planted = d.solution.weights.row(f).transpose();
        const Positions truth = placed(model, planted);
        fit.setTargets(targetsFrom(truth, randomVertices(20, static_cast<int>(d.reference.rows()), 11)));
        // The 60 coordinates determine all K weights (else no fit could recover them).
        Eigen::MatrixXd jacobian;
        fit.targetPositions(planted, &jacobian);
        REQUIRE(Eigen::FullPivLU<Eigen::MatrixXd>(jacobian).rank() == d.componentCount());
        const WeightFitResult r = fit.solve(Eigen::VectorXd::Zero(d.componentCount()));
        INFO("iterations " << r.iterations << ", objective " << r.startObjective << " -> " << r.objective);
        CHECK((placed(model, r.weights) - truth).rowwise().norm().maxCoeff() < 1e-6 * diagonal(truth));
        CHECK(r.objective <= r.startObjective);
        // Input units: the same targets through the normalisation give the same weights.
        VertexTargets input = targetsFrom(d.normalization.toInput(truth), randomVertices(20, static_cast<int>(d.reference.rows()), 11));
        input.normalised = false;
        fit.setTargets(input);
        const WeightFitResult again = fit.solve(Eigen::VectorXd::Zero(d.componentCount()));
        CHECK((again.weights - r.weights).cwiseAbs().maxCoeff() < 1e-6);
        CHECK((fit.pose(again.weights) - model.pose(again.weights)).rowwise().norm().maxCoeff() < 1e-9 * diagonal(truth) * d.normalization.scale);
        // Rank-one updates (drags) reach the same pose, the exact Jacobian only where a step fails.
        fit.setTargets(targetsFrom(truth, randomVertices(20, static_cast<int>(d.reference.rows()), 11)), FitPlacement::Reference,
                       JacobianMode::Adjoint);
        WeightFitOptions drag;
        drag.rankOneUpdates = true;
        drag.maxIterations = 500;
        const WeightFitResult broyden = fit.solve(Eigen::VectorXd::Zero(d.componentCount()), drag);
        INFO("rank-one updates: " << broyden.iterations << " exact Jacobians, objective " << broyden.objective);
        CHECK((placed(model, broyden.weights) - truth).rowwise().norm().maxCoeff() < 1e-6 * diagonal(truth));
    }
}

TEST_CASE("bounds are respected and the fit never raises the objective from its start", "[weightfit][slow]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO("method " << methodName(method));
        const Decomposition d = exampleDecomposition(method);
        const int K = d.componentCount();
        const PoseModel model(d);
        WeightFit fit(model);
        // Targets no weights reach exactly: another frame's pose, moved.
        Positions goal = placed(model, d.solution.weights.row(3).transpose());
        goal.col(1).array() += 0.02 * goal.col(0).array().square();
        const std::vector<int> vertices = randomVertices(8, static_cast<int>(d.reference.rows()), 5);
        fit.setTargets(targetsFrom(goal, vertices));

        WeightFitOptions unbounded;
        unbounded.mu = 1e-4;
        const Eigen::VectorXd start = d.solution.weights.row(d.frameCount() - 2).transpose();
        const WeightFitResult free = fit.solve(start, unbounded);
        CHECK(free.objective < free.startObjective);
        CHECK(std::abs(free.objective - fit.objective(free.weights, start, unbounded)) < 1e-12 * free.startObjective);
        CHECK(std::abs(free.startObjective - fit.objective(start, start, unbounded)) < 1e-12 * free.startObjective);

        WeightFitOptions bounded = unbounded;
        bounded.lower = Eigen::VectorXd::Constant(K, 0.0);
        bounded.upper = Eigen::VectorXd::Constant(K, 0.5);
        const WeightFitResult box = fit.solve(start, bounded);
        CHECK(box.weights.minCoeff() >= 0.0);
        CHECK(box.weights.maxCoeff() <= 0.5);
        const Eigen::VectorXd clampedStart = start.cwiseMax(0.0).cwiseMin(0.5);
        CHECK(box.objective <= fit.objective(clampedStart, start, bounded));
        // The bounds bind (else this checks nothing), and the bounded optimum beats clamping the free one.
        CHECK(((free.weights.array() < 0.0) || (free.weights.array() > 0.5)).any());
        CHECK(box.objective <= fit.objective(free.weights.cwiseMax(0.0).cwiseMin(0.5), start, bounded) * (1 + 1e-12));
        CHECK(box.objective >= free.objective * (1 - 1e-9));

        // One iteration from anywhere, exact or rank-one: never worse than the start.
        WeightFitOptions once = unbounded;
        once.maxIterations = 1;
        for (unsigned seed = 1; seed <= 6; ++seed) {
            once.rankOneUpdates = seed > 3;
            const Eigen::VectorXd from = randomWeights(K, seed) * 2.0;
            const WeightFitResult r = fit.solve(from, once);
            CHECK(r.objective <= r.startObjective);
            CHECK(r.objective == Approx(fit.objective(r.weights, from, once)).epsilon(1e-10));
        }
    }
}

// The drag of the drag tests: from the last frame's weights, the vertex that moves most on the way
// to the middle frame's pose, dragged there.
namespace {
struct DragPath {
    Eigen::VectorXd w0;
    Positions start, goal;
    int handle = 0;
};
DragPath dragPath(const PoseModel& model) {
    const Decomposition& d = model.decomposition();
    DragPath path;
    path.w0 = d.solution.weights.row(d.frameCount() - 1).transpose();
    path.start = placed(model, path.w0);
    path.goal = placed(model, d.solution.weights.row(d.frameCount() / 2).transpose());
    (path.goal - path.start).rowwise().norm().maxCoeff(&path.handle);
    return path;
}
}  // namespace

// A drag as the studio's (handleFitOptions, one rank-one iteration per update, the stillness
// carried on) against the same drag on exact Jacobians, then the release: more iterations on the
// objective the drag ended with, rank-one against exact, which must reach the same minimum.
TEST_CASE("a rank-one drag follows the exact-Jacobian drag and its release reaches the same minimum", "[weightfit]") {
    const Decomposition d = exampleDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const DragPath path = dragPath(model);
    std::vector<int> vertices = randomVertices(2, static_cast<int>(d.reference.rows()), 9);
    vertices.erase(std::remove(vertices.begin(), vertices.end(), path.handle), vertices.end());
    vertices.insert(vertices.begin(), path.handle);
    const int updates = 8;
    const Eigen::RowVector3d step = (path.goal.row(path.handle) - path.start.row(path.handle)) / updates;
    struct Drag {
        WeightFitResult result;
        int exactJacobians = 0;
        double worst = 0;  // the handles' largest distance after the last update
    };
    const auto drag = [&](bool rankOne) {
        WeightFit fit(model);
        VertexTargets targets = targetsFrom(path.start, vertices);
        WeightFitOptions options = handleFitOptions();
        options.maxIterations = 1;
        options.reachStages = 1;
        options.rankOneUpdates = rankOne;
        options.anchor = path.w0;
        Drag out;
        out.result.weights = path.w0;
        out.result.stillness = options.stillness;
        for (int u = 0; u < updates; ++u) {
            targets.positions.row(0) += step;
            fit.setTargets(targets);
            options.stillness = out.result.stillness;
            out.result = fit.solve(out.result.weights, options);
            CHECK(out.result.objective <= out.result.startObjective);
            out.exactJacobians += out.result.iterations;
        }
        const Positions x = fit.targetPositions(out.result.weights);
        for (size_t t = 0; t < vertices.size(); ++t)
            out.worst = std::max(out.worst, (x.row(static_cast<int>(t)) - targets.positions.row(static_cast<int>(t))).norm());
        // The release: the stillness the drag ended with, no relaxation, to convergence.
        WeightFitOptions release = options;
        release.maxIterations = 200;
        release.reach = 0;
        release.rankOneUpdates = true;
        const WeightFitResult broyden = fit.solve(out.result.weights, release);
        release.rankOneUpdates = false;
        const WeightFitResult exact = fit.solve(out.result.weights, release);
        INFO("release from the " << (rankOne ? "rank-one" : "exact") << " drag: objective " << std::setprecision(12) << broyden.objective << " (rank-one, "
                                 << broyden.iterations << " exact Jacobians) vs " << exact.objective);
        CHECK(broyden.objective <= exact.objective * (1 + 1e-5));
        CHECK((fit.targetPositions(broyden.weights) - fit.targetPositions(exact.weights)).rowwise().norm().maxCoeff() <
              1e-5 * diagonal(path.start));
        return out;
    };
    const Drag exact = drag(false), rankOne = drag(true);
    INFO("exact: worst " << exact.worst << ", stillness " << exact.result.stillness << ", " << exact.exactJacobians
                         << " Jacobians; rank-one: worst " << rankOne.worst << ", stillness " << rankOne.result.stillness << ", "
                         << rankOne.exactJacobians << " Jacobians");
    // On fewer exact Jacobians than updates the dragged handle follows. (One iteration per update
    // lags behind the exact drag here, which relaxes the stillness further: the release above
    // catches up with the stillness the drag ended with.)
    const double dragged = (path.goal.row(path.handle) - path.start.row(path.handle)).norm();
    INFO("dragged " << dragged);
    CHECK(rankOne.exactJacobians < updates);
    CHECK(rankOne.worst < 0.2 * dragged);
    CHECK(exact.worst < 0.1 * dragged);
    CHECK(rankOne.result.stillness > 0);
    CHECK(rankOne.result.stillness <= kHandleStillness);
}

// A drag of many small moves, as a slow hand makes: where an update's relaxation of the stillness
// does not bring the handle closer and is dropped, the fit's caches must be the kept weights' (the
// next update starts from their linearisation, pose() and features() read their gradients), not
// the dropped stage's: else every later update forms an exact Jacobian.
TEST_CASE("a drag update that drops its relaxation leaves the next update the kept linearisation", "[weightfit]") {
    const Decomposition d = exampleDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const DragPath path = dragPath(model);
    WeightFit fit(model);
    VertexTargets targets = targetsFrom(path.start, {path.handle});
    fit.setTargets(targets, FitPlacement::Reference, JacobianMode::Adjoint);
    WeightFitOptions options = handleFitOptions();
    options.mu = 1e-3;  // a pull the handle cannot overcome: relaxing stops helping on the way
    options.maxIterations = 1;
    options.reachStages = 1;
    options.rankOneUpdates = true;
    options.anchor = path.w0;
    const int updates = 60;
    const Eigen::RowVector3d step = (path.goal.row(path.handle) - path.start.row(path.handle)) / updates;
    WeightFitResult r;
    r.weights = path.w0;
    r.stillness = options.stillness;
    int exact = 0, dropped = 0;
    for (int u = 0; u < updates; ++u) {
        targets.positions.row(0) += step;
        fit.setTargets(targets, FitPlacement::Reference, JacobianMode::Adjoint);
        options.stillness = r.stillness;
        r = fit.solve(r.weights, options);
        exact += r.iterations;
        // Tried (the handle beyond the reach) and not kept (the stillness it came with).
        if (r.worstTargetDistance > options.reach && r.stillness == options.stillness) ++dropped;
        // What the caches give at the kept weights is what the model computes afresh.
        CHECK((fit.previewPose(r.weights) - model.previewPose(r.weights)).cwiseAbs().maxCoeff() < 1e-9 * d.normalization.scale);
        CHECK((fit.features(r.weights) - model.featuresFromZero(r.weights)).cwiseAbs().maxCoeff() < 1e-12);
    }
    INFO(dropped << " updates dropped their relaxation; " << exact << " exact Jacobians in " << updates << " updates");
    CHECK(dropped >= 10);  // else this checks nothing
    CHECK(exact <= updates / 10);  // the press's, and where a step's model drifted (55 before)
}

TEST_CASE("a whole vertex-SPLOCS frame is fitted in one step: least squares with the translation free", "[weightfit]") {
    const Decomposition d = exampleDecomposition(Method::Vertex);
    const PoseModel model(d);
    WeightFit fit(model);
    const Positions frame = d.normalization.toNormalised(example().frames[25]);
    fit.setWholeFrame(frame);
    WeightFitOptions once;
    once.maxIterations = 1;
    const WeightFitResult r = fit.solve(Eigen::VectorXd::Zero(d.componentCount()), once);
    // Independently: min |A w - b| with every column and b centred over the vertices (the free
    // translation), A's columns the components' displacements.
    const int V = static_cast<int>(d.reference.rows()), K = d.componentCount();
    Eigen::MatrixXd a(3 * V, K);
    for (int k = 0; k < K; ++k) {
        Positions c(V, 3);
        for (int v = 0; v < V; ++v)
            for (int axis = 0; axis < 3; ++axis) c(v, axis) = d.solution.components(k, 3 * v + axis);
        c.rowwise() -= c.colwise().mean();
        a.col(k) = Eigen::Map<const Eigen::VectorXd>(c.data(), 3 * V);
    }
    Positions b = frame - d.reference;
    b.rowwise() -= b.colwise().mean();
    const Eigen::VectorXd expected = a.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(b.data(), 3 * V));
    CHECK((r.weights - expected).cwiseAbs().maxCoeff() < 1e-8 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
    // Nothing left for a second step.
    CHECK(fit.solve(r.weights).objective >= r.objective * (1 - 1e-12));
}

TEST_CASE("a dead component keeps its weight", "[weightfit]") {
    Decomposition d = exampleDecomposition(Method::DeformationGradient);
    d.solution.components.row(2).setZero();
    const PoseModel model(d);
    WeightFit fit(model);
    const Positions goal = placed(model, d.solution.weights.row(5).transpose());
    fit.setTargets(targetsFrom(goal, randomVertices(20, static_cast<int>(d.reference.rows()), 3)));
    Eigen::VectorXd start = Eigen::VectorXd::Zero(d.componentCount());
    start(2) = 0.7;
    const WeightFitResult r = fit.solve(start);
    CHECK(r.weights(2) == 0.7);
    CHECK(r.objective < r.startObjective);
}

TEST_CASE("evaluations that keep the unchanged triangles' decode give a fresh fit's bits, and its features PoseModel's", "[weightfit]") {
    // Make two components local (zero on half the triangles each) and another dead: a change of
    // one of them leaves most triangles' features as they were, which the fit then does not decode again.
    Decomposition d = exampleDecomposition(Method::DeformationGradient);
    const int T = d.elementCount();
    d.solution.components.row(0).tail(9 * (T - T / 2)).setZero();
    d.solution.components.row(1).head(9 * (T / 2)).setZero();
    d.solution.components.row(4).setZero();
    const PoseModel model(d);
    const std::vector<int> vertices = randomVertices(3, static_cast<int>(d.reference.rows()), 5);
    const Eigen::VectorXd w0 = d.solution.weights.row(3).transpose();
    const VertexTargets targets = targetsFrom(placed(model, d.solution.weights.row(7).transpose()), vertices);
    WeightFit kept(model);
    kept.setTargets(targets, FitPlacement::Reference, JacobianMode::Adjoint);
    std::vector<Eigen::VectorXd> path{w0};
    for (const int k : {0, 1, 0, 4, 2, 1}) {
        path.push_back(path.back());
        path.back()(k) += 0.125 * (k + 1);
    }
    for (size_t i = 0; i < path.size(); ++i) {
        Eigen::MatrixXd jacobian;
        const Positions x = i % 3 == 2 ? kept.targetPositions(path[i], &jacobian) : kept.targetPositions(path[i]);
        WeightFit fresh(model);
        fresh.setTargets(targets, FitPlacement::Reference, JacobianMode::Adjoint);
        CHECK(x == fresh.targetPositions(path[i]));
        CHECK(kept.features(path[i]) == model.featuresFromZero(path[i]));
        CHECK(kept.features(path[0]) == model.featuresFromZero(path[0]));  // not the last evaluation's
        CHECK(kept.pose(path[i]) == model.pose(path[i]));
    }
    // After a solve, at its result.
    const WeightFitResult r = kept.solve(w0);
    CHECK(r.weights != w0);
    CHECK(kept.features(r.weights) == model.featuresFromZero(r.weights));
    CHECK(kept.features(r.weights) == PoseModel(d).features(r.weights));
    WeightFit fresh(model);
    fresh.setTargets(targets, FitPlacement::Reference, JacobianMode::Adjoint);
    const WeightFitResult again = fresh.solve(w0);
    CHECK(again.weights == r.weights);
    CHECK(again.objective == r.objective);
    CHECK(kept.targetPositions(r.weights) == fresh.targetPositions(r.weights));
}

TEST_CASE("the whole-frame fit of held-out frames is never worse than the feature-space fit", "[weightfit][slow]") {
    // Train on every 4th example frame, fit the others as evaluate does, and measure the centred
    // per-frame error independently of the fit's own objective.
    std::vector<int> train, test;
    for (int f = 0; f < example().frameCount(); ++f) (f % 4 == 0 ? train : test).push_back(f);
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO("method " << methodName(method));
        const Decomposition d = exampleDecomposition(method, StretchRepresentation::Log, train);
        const PoseModel model(d);
        WeightFit fit(model);
        std::vector<Positions> originals, features, vertexFits;
        int lower = 0;
        for (int f : test) {
            const Positions frame = d.normalization.toNormalised(example().frames[f]);
            const Eigen::VectorXd w = model.fitWeights(frame);
            fit.setWholeFrame(frame);
            const WeightFitResult r = fit.solve(w);
            originals.push_back(frame);
            features.push_back(model.poseNormalised(w, &frame));
            vertexFits.push_back(model.poseNormalised(r.weights, &frame));
            const double before = (features.back() - frame).squaredNorm(), after = (vertexFits.back() - frame).squaredNorm();
            CHECK(after <= before * (1 + 1e-12));
            CHECK(after == Approx(r.objective).epsilon(1e-9));
            lower += after < before * (1 - 1e-3);
        }
        const double ermsFeatures = ermsError(originals, features), ermsVertex = ermsError(originals, vertexFits);
        INFO("E_rms features " << ermsFeatures << ", vertex fit " << ermsVertex);
        CHECK(ermsVertex < 0.99 * ermsFeatures);
        CHECK(lower > static_cast<int>(test.size()) / 2);
    }
}

// Issue 11's measurement on the whole held-out protocol (hidden: about a minute; run it with
// `test_weight_fit "[issue11]"`): dembones-bone, every 10th frame trains, K = 10, --align, the
// 360 others fitted both ways; per frame the vertex fit's E_rms is no higher, and lower on average.
TEST_CASE("held-out dembones-bone K = 10: the vertex fit against the feature-space fit, per frame", "[.issue11]") {
    const MeshSequence& bone = test::dataSequence("dembones-bone");
    DecompositionSettings base;
    base.align = true;
    base.solver.components = 10;
    const PreparedSequence all = prepareSequence(bone, base);
    std::vector<int> train, test;
    for (int f = 0; f < static_cast<int>(all.frames.size()); ++f) (f % 10 == 0 ? train : test).push_back(f);
    const PreparedSequence training = selectFrames(all, train);
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        DecompositionSettings s = base;
        s.method = method;
        const Decomposition d = decomposePrepared(training, s);
        const PoseModel model(d);
        WeightFit fit(model);
        WeightFitOptions options;  // as evaluate fits
        options.maxIterations = 30;
        options.tolerance = 1e-6;
        std::vector<Positions> originals, features, vertexFits;
        for (int f : test) {
            const Positions& frame = all.frames[f];
            const Eigen::VectorXd w = model.fitWeights(frame);
            fit.setWholeFrame(frame);
            originals.push_back(frame);
            features.push_back(model.poseNormalised(w, &frame));
            vertexFits.push_back(model.poseNormalised(fit.solve(w, options).weights, &frame));
        }
        const std::vector<double> a = ermsPerFrame(originals, features), b = ermsPerFrame(originals, vertexFits);
        double meanA = 0, meanB = 0, worstRise = 0;
        int lower = 0;
        for (size_t i = 0; i < a.size(); ++i) {
            meanA += a[i] / a.size();
            meanB += b[i] / b.size();
            worstRise = std::max(worstRise, b[i] - a[i]);
            lower += b[i] < a[i];
        }
        std::printf("%s K=10, %zu held-out frames: mean per-frame E_rms, feature-space fit %.4f, vertex fit %.4f; "
                    "lower on %d frames, largest rise %.3g\n",
                    methodName(method), a.size(), meanA, meanB, lower, worstRise);
        CHECK(worstRise <= 1e-9);
        CHECK(meanB < meanA);
    }
}
