// Consistent rotation vectors: a bar twisted past pi can be blended only with lifted logs.
#include <catch2/catch.hpp>

#include <cmath>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/geometry/rotation_lifting.h"
#include "sparsedg/io/make_sequence.h"
#include "../support.h"

using namespace sdg;

namespace {

// The bar [0,10] x [0,1] x [0,1] twisted about its long axis: angle(x) = total * x / 10.
Positions twisted(const Positions& bar, double total) {
    Positions x = bar;
    for (int v = 0; v < x.rows(); ++v) {
        const double a = total * bar(v, 0) / 10.0, y = bar(v, 1) - 0.5, z = bar(v, 2) - 0.5;
        x(v, 1) = 0.5 + std::cos(a) * y - std::sin(a) * z;
        x(v, 2) = 0.5 + std::sin(a) * y + std::cos(a) * z;
    }
    return x;
}

// Max vertex error, as a share of the bar length, of the pose from half of the last frame's
// weights against the analytic 0.9 pi twist (centroids matched).
double halfTwistError(Toggle lifting) {
    const TriangleMesh bar = test::box(10, 1, 1, 50, 5, 5);
    REQUIRE(bar.faces.rows() >= 2000);
    std::vector<Positions> frames;
    std::vector<std::string> names;
    for (int f = 0; f <= 36; ++f) {
        frames.push_back(twisted(bar.vertices, 1.8 * M_PI * f / 36.0));
        names.push_back("twist " + std::to_string(f));
    }
    const MeshSequence seq = makeSequence(bar.faces, frames, names);
    DecompositionSettings s;
    s.method = Method::DeformationGradient;
    s.globalMotion = Toggle::Off;
    s.rotationLifting = lifting;
    s.solver.components = 1;
    s.solver.dMin = 2.0;  // the bar is 1 long in normalised units: one global component
    s.solver.dMax = 3.0;
    s.solver.iterations = 20;
    const Decomposition d = decompose(seq, s);
    CHECK(d.rotationsLifted == (lifting == Toggle::On));
    const PoseModel model(d);
    const Positions expected = d.normalization.toNormalised(twisted(bar.vertices, 0.9 * M_PI));
    const Positions pose = model.poseNormalised(0.5 * d.solution.weights.row(36).transpose(), &expected);
    return (pose - expected).rowwise().norm().maxCoeff() / 1.0;  // bar length = 1 normalised
}

}  // namespace

TEST_CASE("a bar twisted by 1.8 pi: half the weights give the 0.9 pi twist only with lifting", "[lifting]") {
    const double lifted = halfTwistError(Toggle::On);
    const double principal = halfTwistError(Toggle::Off);
    std::printf("bar twist 1.8 pi, pose at half weight vs analytic 0.9 pi twist: max vertex error %.4f of the bar "
                "length with consistent rotation vectors, %.4f with principal logs\n",
                lifted, principal);
    CHECK(lifted < 0.02);
    CHECK(principal > 0.05);
}

TEST_CASE("lifting leaves small rotations alone and undoes a 2 pi jump", "[lifting]") {
    const TriangleMesh g = test::grid(1, 1, 8, 8);
    RotationLifting lifting(g.faces);
    Eigen::RowVectorXd q = Eigen::RowVectorXd::Zero(9 * g.faces.rows());
    // A smooth field of rotations about z growing from 0 to 2.6 rad along x, in principal form.
    Eigen::RowVectorXd truth = q;
    for (int t = 0; t < g.faces.rows(); ++t) {
        double cx = 0;
        for (int c = 0; c < 3; ++c) cx += g.vertices(g.faces(t, c), 0) / 3;
        const double angle = 1.2 * M_PI * cx;  // up to 1.2 pi: principal logs wrap past pi
        truth.segment<3>(9 * t) = Eigen::RowVector3d(0, 0, angle);
        const double principal = angle > M_PI ? angle - 2 * M_PI : angle;
        q.segment<3>(9 * t) = Eigen::RowVector3d(0, 0, principal);
    }
    const int moved = lifting.liftFrame(q, nullptr);
    CHECK(moved > 0);
    CHECK((q - truth).cwiseAbs().maxCoeff() < 1e-12);
    // Already consistent input is left unchanged.
    Eigen::RowVectorXd again = truth;
    CHECK(lifting.liftFrame(again, nullptr) == 0);
    CHECK(maxRotationAngle(truth) == Approx(1.2 * M_PI * (1 - 1.0 / 24)).epsilon(0.05));
}

TEST_CASE("rotation lifting restarts at each sequence's first frame", "[lifting]") {
    // Every triangle of a strip turns by the same angle about one axis: up to 0.95 pi in the
    // first sequence, then 1.1 pi in the first frame of the second, whose principal log is
    // -0.9 pi about the axis. Carried on from the frame before, lifting would make it +1.1 pi.
    const TriangleMesh strip = test::grid(1, 1, 3, 3);
    const int M = static_cast<int>(strip.faces.rows());
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2).normalized();
    const std::vector<double> angles = {0.0, 0.5 * M_PI, 0.8 * M_PI, 0.95 * M_PI, -0.9 * M_PI, -0.8 * M_PI};
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(angles.size()), 9 * M);
    for (size_t f = 0; f < angles.size(); ++f)
        for (int t = 0; t < M; ++t) X.row(static_cast<Eigen::Index>(f)).segment<3>(9 * t) = (angles[f] * axis).transpose();
    const RotationLifting lifting(strip.faces);

    Eigen::MatrixXd restarted = X;
    CHECK(lifting.liftSequence(restarted, {0, 4}) == 0);  // nothing leaves the principal branch
    CHECK(restarted == X);

    Eigen::MatrixXd continued = X;
    CHECK(lifting.liftSequence(continued) == 2 * M);  // frames 4 and 5 move to the next branch
    CHECK((continued.row(4).segment<3>(0).transpose() - 1.1 * M_PI * axis).norm() < 1e-12);
}
