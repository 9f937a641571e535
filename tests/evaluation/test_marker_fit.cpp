// Posing from markers (evaluation/marker_fit.h, pipeline/held_out_markers.h), with known answers:
// unseen frames planted in the components' span (the model's own poses of known weights, so
// that 12 markers determine the K = 3 weights) are reached from the markers as closely as from
// every vertex; the rest pose and ARAP, which know nothing of the data, stay away; a rigid
// motion of the frame changes nothing; farthest-point markers and the spread of test frames are
// what its definition gives (the held-out protocol with markers: test_held_out_markers).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/marker_fit.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"

using namespace sdg;

namespace {

const MeshSequence& tube() {
    static const MeshSequence sequence = test::articulatedTube(24, 16, 40);
    return sequence;
}

const Decomposition& tubeDecomposition(Method method) {
    static const auto make = [](Method m) {
        DecompositionSettings s;
        s.method = m;
        s.solver.components = 3;
        s.solver.iterations = 10;
        return decompose(tube(), s);
    };
    static const Decomposition dg = make(Method::DeformationGradient), vertex = make(Method::Vertex);
    return method == Method::Vertex ? vertex : dg;
}

// The vertex decomposition with the infinitesimal rigid motion taken out of every component:
// each component's displacement field u gets zero mean and a symmetric moment sum p~ u~^T (p~
// the rest about its centroid), by removing a translation and an infinitesimal rotation. Then
// every pose reference + sum w_k u_k keeps the reference's centroid and, while its moment
// matrix stays positive definite, Kabsch of the pose onto the reference is the identity: the
// planted frames lie in the components' span *and* in the reference placement already, so
// that the markers determine the weights.
Decomposition balanced(const Decomposition& trained) {
    Decomposition d = trained;
    const Positions p = d.reference.rowwise() - d.reference.colwise().mean();
    const Eigen::Matrix3d A = p.transpose() * p;
    Eigen::Matrix3d basis[3];
    for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
        basis[a] << 0, -e(2), e(1), e(2), 0, -e(0), -e(1), e(0), 0;  // [e]x
    }
    for (int k = 0; k < d.componentCount(); ++k) {
        Positions u = Eigen::Map<const Positions>(d.solution.components.row(k).data(), p.rows(), 3);
        u.rowwise() -= u.colwise().mean();
        // (M - M^T) + A W + W A = 0 for W = sum_a omega_a basis_a, solved in the basis.
        const Eigen::Matrix3d M = p.transpose() * u;
        Eigen::Matrix<double, 9, 3> lhs;
        for (int a = 0; a < 3; ++a) lhs.col(a) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Eigen::Matrix3d(A * basis[a] + basis[a] * A).data());
        const Eigen::Matrix3d skew = M - M.transpose();
        const Eigen::Vector3d omega = lhs.colPivHouseholderQr().solve(-Eigen::Map<const Eigen::Matrix<double, 9, 1>>(skew.data()));
        const Eigen::Matrix3d W = omega(0) * basis[0] + omega(1) * basis[1] + omega(2) * basis[2];
        u -= p * W.transpose();  // u - W p~ per row
        d.solution.components.row(k) = Eigen::Map<const Eigen::RowVectorXd>(u.data(), u.size());
    }
    return d;
}

// Poses of the model at training frames' weights, doubled: in the span, not seen.
std::vector<Positions> plantedFrames(const PoseModel& model, const std::vector<int>& frames) {
    const Decomposition& d = model.decomposition();
    std::vector<Positions> out;
    for (int f : frames) out.push_back(model.pose(2.0 * d.solution.weights.row(f).transpose()));
    return out;
}

}  // namespace

TEST_CASE("farthest-point markers: vertex 0, then the farthest each time, the lowest on a tie", "[markers]") {
    Positions line = Positions::Zero(11, 3);
    for (int i = 0; i <= 10; ++i) line(i, 0) = i;
    CHECK(farthestPointMarkers(line, 5) == std::vector<int>{0, 10, 5, 2, 7});
    CHECK(farthestPointMarkers(line, 1) == std::vector<int>{0});
    CHECK_THROWS_AS(farthestPointMarkers(line, 0), ParameterError);
    CHECK_THROWS_AS(farthestPointMarkers(line, 12), ParameterError);
}

TEST_CASE("markers that determine the weights reach a planted frame, rest and ARAP do not", "[markers]") {
    const Decomposition d = balanced(tubeDecomposition(Method::Vertex));
    const PoseModel model(d);
    const std::vector<int> frames = {7, 15, 21};
    const MarkerMeasure measure(model, plantedFrames(model, frames), frames);
    const Positions& rest = measure.rest();
    const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
    const std::vector<int> markers = farthestPointMarkers(rest, 12);
    const MarkerFit fit = measure.measure(markers);
    REQUIRE(fit.frames.size() == 3u);
    CHECK(fit.frames[1].frame == 15);
    for (size_t i = 0; i < fit.frames.size(); ++i) {
        const MarkerFrameFit& f = fit.frames[i];
        INFO("frame " << f.frame);
        const Positions planted = plantedFrames(model, {f.frame})[0];
        // Laying it onto frame 0 does nothing (balanced components), to rounding.
        CHECK((measure.laidFrame(static_cast<int>(i)) - planted).cwiseAbs().maxCoeff() < 1e-12 * diagonal);
        // The rest column is the plain rms of rest - frame (Kabsch is the identity here too).
        const double restRms = std::sqrt((rest - planted).rowwise().squaredNorm().mean()) / diagonal;
        CHECK(f.rest.rms == Approx(restRms).epsilon(1e-9));
        CHECK(f.rest.rms > 0.002);  // 0.4-1.1% of the diagonal
        // Every vertex given: the frame exactly.
        CHECK(f.floor.rms < 1e-9);
        // 12 markers, 36 coordinates, 3 weights: the weights alone find the frame, up to what the
        // stillness term leaves (handles within kHandleReach, 0.1% of the longest side).
        CHECK(f.weights.handle < kHandleReach);
        CHECK(f.weights.rms < kHandleReach);
        CHECK(f.weights.rms < 0.05 * f.rest.rms);
        // ARAP puts the markers exactly but knows nothing of the components' shapes (here
        // non-rigid fields, balanced: not as rigid as it can): far from the frame.
        CHECK(f.arap.handle < 1e-12);
        CHECK(f.arap.rms > 5 * f.weights.rms);
        // The local edit lands its handles (offsets make up the rest) and stays nearer than the rest.
        CHECK(f.edit.handle < 1e-3);
        CHECK(f.edit.rms < f.rest.rms);
        // It starts from mesh IK's weights and carries what their blend leaves: no farther than
        // the default fit's pose plus 1% of the diagonal anywhere, its handles no farther than the
        // weights alone's. (Here, where 12 markers determine 3 weights, the weights alone are
        // exact and mesh IK's prior keeps it 0.1-0.2% off in rms and up to 1.7% at the worst
        // vertex, so issue 30's falloff rule against the weights alone misses on this planted
        // case; on every set in data/ the edit's worst vertex is below the weights alone's:
        // docs/quality.md, the falloff range.)
        CHECK(f.edit.worst <= f.fit.worst + 0.01);
        CHECK(f.edit.handle <= f.weights.handle);
        // ... and is fitHandlesLocally's (`fit --handles --falloff 0.2`), one rule.
        VertexTargets targets;
        targets.vertices = markers;
        targets.positions.resize(static_cast<Eigen::Index>(markers.size()), 3);
        for (size_t m = 0; m < markers.size(); ++m) targets.positions.row(static_cast<Eigen::Index>(m)) = planted.row(markers[m]);
        const Positions local = fitHandlesLocally(model, targets, kDragFalloff, MeshIkOptions{}).pose;
        const double localRms = std::sqrt((kabsch(local, planted).apply(local) - planted).rowwise().squaredNorm().mean()) / diagonal;
        CHECK(f.edit.rms == Approx(localRms).epsilon(1e-9));
        // Mesh IK puts the markers exactly and comes nearer than the rest (its prior keeps it
        // from the weights alone's exact recovery here).
        CHECK(f.ik.handle < 1e-9);
        CHECK(f.ik.rms < 0.5 * f.rest.rms);
        // The default of fit --handles, its weights with the thin plate, too; and it is
        // fitHandlesThinPlate's, one rule.
        CHECK(f.fit.handle < 1e-9);
        CHECK(f.fit.rms < 0.5 * f.rest.rms);
        const Positions plate = fitHandlesThinPlate(model, targets).pose;
        const double plateRms = std::sqrt((kabsch(plate, planted).apply(plate) - planted).rowwise().squaredNorm().mean()) / diagonal;
        CHECK(f.fit.rms == Approx(plateRms).epsilon(1e-9));
        CHECK(f.rest.worst >= f.rest.rms);
        CHECK(f.arap.worst >= f.arap.rms);
    }
    // Medians and worsts over three frames are the middle and the largest.
    std::vector<double> restRms;
    for (const MarkerFrameFit& f : fit.frames) restRms.push_back(f.rest.rms);
    std::sort(restRms.begin(), restRms.end());
    CHECK(fit.rest.median.rms == restRms[1]);
    CHECK(fit.rest.worst.rms == restRms[2]);
}

TEST_CASE("a rigid motion of the unseen frame changes nothing: it is laid onto frame 0 first", "[markers]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    std::vector<Positions> frames = plantedFrames(model, {11});
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
    Positions moved = frames[0] * R.transpose();
    moved.rowwise() += Eigen::RowVector3d(3, 1, -2);
    frames.push_back(moved);
    const MarkerMeasure measure(model, frames);
    CHECK((measure.laidFrame(1) - measure.laidFrame(0)).cwiseAbs().maxCoeff() < 1e-12);
    const MarkerFit fit = measure.measure(farthestPointMarkers(measure.rest(), 4));
    const MarkerFrameFit &a = fit.frames[0], &b = fit.frames[1];
    CHECK(a.rest.rms == Approx(b.rest.rms).epsilon(1e-9));
    CHECK(a.arap.rms == Approx(b.arap.rms).epsilon(1e-9));
    CHECK(a.weights.rms == Approx(b.weights.rms).epsilon(1e-6).margin(1e-12));
    CHECK(a.edit.rms == Approx(b.edit.rms).epsilon(1e-6).margin(1e-12));
    CHECK(a.ik.rms == Approx(b.ik.rms).epsilon(1e-6).margin(1e-12));
    CHECK(a.fit.rms == Approx(b.fit.rms).epsilon(1e-6).margin(1e-12));
}

TEST_CASE("marker measure: bad markers and frames are clear errors", "[markers]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    const MarkerMeasure measure(model, plantedFrames(model, {3}));
    CHECK_THROWS_AS(measure.measure({}), ParameterError);
    CHECK_THROWS_AS(measure.measure({0, 0}), ParameterError);
    CHECK_THROWS_AS(measure.measure({static_cast<int>(d.reference.rows())}), ParameterError);
    CHECK_THROWS_AS(MarkerMeasure(model, {}), InputError);
    CHECK_THROWS_AS(MarkerMeasure(model, {Positions::Zero(5, 3)}), InputError);
    MarkerFitSettings noFalloff;
    noFalloff.falloff = 0;
    CHECK_THROWS_AS(MarkerMeasure(model, plantedFrames(model, {3}), {}, noFalloff), ParameterError);
}
