// Vertex positions from deformation gradients: exactness on real frames, several components,
// area-weighted least squares, and the timing targets ([.benchmark], run explicitly).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "../support.h"

using namespace sdg;

namespace {

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

double maxVertexError(const Positions& a, const Positions& b) { return (a - b).rowwise().norm().maxCoeff(); }

// The first `count` frames of a data set in data/.
MeshSequence loadFrames(const std::string& dataset, int count) {
    const MeshSequence& all = test::dataSequence(dataset);
    REQUIRE(all.frameCount() >= count);
    MeshSequence sequence;
    sequence.faces = all.faces;
    sequence.frames.assign(all.frames.begin(), all.frames.begin() + count);
    return sequence;
}

// Two boxes side by side as one mesh with two connected components.
TriangleMesh twoBoxes() {
    const TriangleMesh a = test::box(1.0, 1.0, 1.0, 4, 4, 4);
    const TriangleMesh b = test::box(0.5, 2.0, 1.0, 3, 5, 2);
    TriangleMesh both;
    both.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
    both.vertices << a.vertices, (b.vertices.rowwise() + Eigen::RowVector3d(3, 0, 0));
    both.faces.resize(a.faces.rows() + b.faces.rows(), 3);
    both.faces << a.faces, (b.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
    return both;
}

// Area-weighted fitting energy sum_f A_f ||grad_f x - J_f||_F^2 on the tangent planes.
double fitEnergy(const DeformationGradients& dg, const Positions& reference, const Positions& x,
                 const Matrix3dList& j) {
    double energy = 0.0;
    for (int f = 0; f < dg.triangleCount(); ++f) {
        const auto face = dg.faces().row(f);
        const double area = 0.5 * (reference.row(face(1)) - reference.row(face(0)))
                                      .cross(reference.row(face(2)) - reference.row(face(0)))
                                      .norm();
        const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - dg.normal(f) * dg.normal(f).transpose();
        energy += area * ((dg.gradient(f, x) - j[f]) * tangent).squaredNorm();
    }
    return energy;
}

}  // namespace

TEST_CASE("every dembones-bone frame is reconstructed from its own features", "[pose_reconstructor][data][slow]") {
    const MeshSequence sequence = loadFrames("dembones-bone", 400);
    const PoseReconstructor reconstructor(sequence.frames[0], sequence.faces);
    const DeformationGradients& dg = reconstructor.gradientOperator();
    double worst = 0.0;
    int worstFrame = -1;
    for (int f = 0; f < sequence.frameCount(); ++f) {
        const Positions& frame = sequence.frames[f];
        const Positions x = reconstructor.fromFeatures(dg.features(frame), frame);
        const double error = maxVertexError(x, frame) / diagonal(frame);
        if (error > worst) worst = error, worstFrame = f;
    }
    WARN("max vertex error / bbox diagonal over 400 frames = " << worst << " (frame " << worstFrame
                                                               << "), centroid matched per frame");
    CHECK(worst < 1e-6);
}

TEST_CASE("the reference's own features give the reference", "[pose_reconstructor][data]") {
    const TriangleMesh mesh = test::dataFrame("dembones-bone", 0);
    const Triangles& faces = mesh.faces;
    const PoseReconstructor reconstructor(mesh.vertices, faces);
    const double diag = diagonal(mesh.vertices);
    const Features own = reconstructor.gradientOperator().features(mesh.vertices);
    CHECK(maxVertexError(reconstructor.fromFeatures(own, mesh.vertices), mesh.vertices) < 1e-12 * diag);
    const Features zero = Features::Zero(faces.rows(), 9);
    CHECK(maxVertexError(reconstructor.fromFeatures(zero, mesh.vertices), mesh.vertices) < 1e-12 * diag);
}

TEST_CASE("a mesh with two components is reconstructed, each on its own centroid", "[pose_reconstructor]") {
    const TriangleMesh boxes = twoBoxes();
    const int na = static_cast<int>(test::box(1.0, 1.0, 1.0, 4, 4, 4).vertices.rows());
    // Twist the first box about z; rotate, stretch and move the second one elsewhere.
    Positions frame = boxes.vertices;
    for (int v = 0; v < na; ++v) {
        const double angle = 0.8 * frame(v, 2);
        const Eigen::Vector3d p = frame.row(v).transpose() - Eigen::Vector3d(0.5, 0.5, 0.0);
        frame.row(v) = (Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * p).transpose();
    }
    const Eigen::Matrix3d r = Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    for (int v = na; v < frame.rows(); ++v) {
        Eigen::Vector3d p = frame.row(v).transpose();
        p.y() *= 1.5;
        frame.row(v) = (r * p + Eigen::Vector3d(-4, 7, 2)).transpose();
    }

    const PoseReconstructor reconstructor(boxes.vertices, boxes.faces);
    const Positions x = reconstructor.fromFeatures(reconstructor.gradientOperator().features(frame), frame);
    const double error = maxVertexError(x, frame) / diagonal(frame);
    WARN("two boxes: max vertex error / bbox diagonal = " << error);
    CHECK(error < 1e-6);
    CHECK(maxVertexError(x.topRows(na), frame.topRows(na)) < 1e-10);
    CHECK(maxVertexError(x.bottomRows(x.rows() - na), frame.bottomRows(x.rows() - na)) < 1e-10);

    // New poses use the reference's centroids: identity gradients give the reference back.
    const Matrix3dList identity(boxes.faces.rows(), Eigen::Matrix3d::Identity());
    CHECK(maxVertexError(reconstructor.fromGradients(identity, boxes.vertices), boxes.vertices) < 1e-12);
}

TEST_CASE("constant gradients scale and rotate the mesh about its centroid", "[pose_reconstructor]") {
    const TriangleMesh sphere = test::icosphere(3);
    const PoseReconstructor reconstructor(sphere.vertices, sphere.faces);
    const Eigen::RowVector3d centroid = sphere.vertices.colwise().mean();
    const Positions centred = sphere.vertices.rowwise() - centroid;
    const Eigen::Matrix3d r = Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
    const Matrix3dList scaled(sphere.faces.rows(), 2.0 * r);
    const Positions x = reconstructor.fromGradients(scaled, sphere.vertices);
    const Positions expected = (2.0 * centred * r.transpose()).rowwise() + centroid;
    CHECK(maxVertexError(x, expected) < 1e-12);
}

TEST_CASE("inconsistent gradients get the area-weighted least-squares fit", "[pose_reconstructor]") {
    // Uneven triangle areas, so that a fit with other weights has a different minimiser.
    TriangleMesh mesh = test::grid(2.0, 1.0, 8, 5);
    for (int v = 0; v < mesh.vertices.rows(); ++v) {
        const double x = mesh.vertices(v, 0);
        mesh.vertices(v, 0) = x * x * 0.5;
        mesh.vertices(v, 2) = 0.2 * std::sin(3.0 * x);
    }
    std::mt19937_64 rng(21);
    std::normal_distribution<double> normal;
    Matrix3dList j(mesh.faces.rows());
    for (auto& m : j)
        for (int i = 0; i < 9; ++i) m(i) = normal(rng);

    const PoseReconstructor reconstructor(mesh.vertices, mesh.faces);
    const DeformationGradients& dg = reconstructor.gradientOperator();
    const Positions x = reconstructor.fromGradients(j, mesh.vertices);
    const double e0 = fitEnergy(dg, mesh.vertices, x, j);
    // Stationary: the directional derivative vanishes in every direction (central differences
    // are exact for a quadratic up to round-off).
    const double h = 1e-3;
    double worstSlope = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
        Positions d(x.rows(), 3);
        for (int i = 0; i < d.size(); ++i) d(i) = normal(rng);
        const double slope = (fitEnergy(dg, mesh.vertices, x + h * d, j) - fitEnergy(dg, mesh.vertices, x - h * d, j)) / (2 * h);
        worstSlope = std::max(worstSlope, std::abs(slope));
        CHECK(fitEnergy(dg, mesh.vertices, x + h * d, j) > e0);
    }
    INFO("energy " << e0 << ", largest directional derivative " << worstSlope);
    CHECK(worstSlope < 1e-9 * e0);
}

TEST_CASE("input sizes are checked", "[pose_reconstructor]") {
    const TriangleMesh sphere = test::icosphere(1);
    const PoseReconstructor reconstructor(sphere.vertices, sphere.faces);
    CHECK_THROWS(reconstructor.fromGradients(Matrix3dList(3), sphere.vertices));
    CHECK_THROWS(reconstructor.fromFeatures(Features::Zero(sphere.faces.rows(), 9), Positions::Zero(4, 3)));
}

TEST_CASE("ict-facehead timing: features of 54 frames, one pose from features", "[.benchmark]") {
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    const MeshSequence sequence = loadFrames("ict-facehead", 54);

    auto start = Clock::now();
    const PoseReconstructor reconstructor(sequence.frames[0], sequence.faces);
    const double setup = ms(Clock::now() - start);
    const DeformationGradients& dg = reconstructor.gradientOperator();

    std::vector<Features> features(sequence.frameCount());
    start = Clock::now();
    for (int f = 0; f < sequence.frameCount(); ++f) features[f] = dg.features(sequence.frames[f]);
    const double allFeatures = ms(Clock::now() - start);

    double best = 1e30, total = 0.0, worst = 0.0;
    const int rounds = 3;
    for (int round = 0; round < rounds; ++round)
        for (int f = 0; f < sequence.frameCount(); ++f) {
            start = Clock::now();
            const Positions x = reconstructor.fromFeatures(features[f], sequence.frames[f]);
            const double t = ms(Clock::now() - start);
            best = std::min(best, t);
            total += t;
            worst = std::max(worst, maxVertexError(x, sequence.frames[f]) / diagonal(sequence.frames[f]));
        }
    WARN(sequence.vertexCount() << " vertices, " << sequence.triangleCount() << " triangles: setup " << setup
                                << " ms; features of " << sequence.frameCount() << " frames " << allFeatures
                                << " ms; fromFeatures mean " << total / (rounds * sequence.frameCount())
                                << " ms, best " << best << " ms; max error / diagonal " << worst);
    CHECK(allFeatures < 1000.0);
    CHECK(total / (rounds * sequence.frameCount()) < 3.0);
    CHECK(worst < 1e-6);
}
