// Minimum-norm deformation gradients, the polar decomposition and the 9-number features.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/geometry/rotation.h"
#include "../support.h"

using namespace sdg;

namespace {

Eigen::Matrix3d randomMatrix(std::mt19937_64& rng) {
    std::normal_distribution<double> normal;
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i) m(i) = normal(rng);
    return m;
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> normal;
    return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> angle(0.0, 3.14);
    return Eigen::AngleAxisd(angle(rng), randomUnit(rng)).toRotationMatrix();
}

void checkPolar(const Eigen::Matrix3d& j, const Eigen::Vector3d& n, const std::string& what) {
    const PolarDecomposition polar = polarDecomposition(j, n);
    const Eigen::Matrix3d& u = polar.rotation;
    INFO(what << "\nJ =\n" << j << "\nU =\n" << u);
    CHECK(std::abs(u.determinant() - 1.0) < 1e-12);
    CHECK((u.transpose() * u - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((polar.stretch - polar.stretch.transpose()).cwiseAbs().maxCoeff() < 1e-14);
    // J = U P on the tangent plane: P v = S v there because n n^T v = 0.
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const double scale = std::max(1.0, j.norm());
    CHECK((j * t1 - u * polar.stretch * t1).norm() < 1e-12 * scale);
    CHECK((j * t2 - u * polar.stretch * t2).norm() < 1e-12 * scale);
}

TriangleMesh boneFrame(int frame) { return test::dataFrame("dembones-bone", frame); }

Features readReferenceFeatures(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::string line;
    std::vector<double> values;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        double x;
        int count = 0;
        while (row >> x) {
            values.push_back(x);
            ++count;
        }
        REQUIRE(count == 9);
    }
    Features q(static_cast<Eigen::Index>(values.size() / 9), 9);
    for (size_t i = 0; i < values.size(); ++i) q(static_cast<Eigen::Index>(i / 9), static_cast<Eigen::Index>(i % 9)) = values[i];
    return q;
}

}  // namespace

TEST_CASE("the minimum-norm gradient satisfies J V = V' and J n = 0", "[deformation_gradient]") {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal;
    const int m = 200;
    Positions reference(3 * m, 3), frame(3 * m, 3);
    Triangles faces(m, 3);
    for (int i = 0; i < 3 * m; ++i)
        for (int c = 0; c < 3; ++c) {
            reference(i, c) = normal(rng);
            frame(i, c) = normal(rng);
        }
    for (int f = 0; f < m; ++f) faces.row(f) << 3 * f, 3 * f + 1, 3 * f + 2;
    const DeformationGradients dg(reference, faces);
    const Matrix3dList all = dg.gradients(frame);
    REQUIRE(static_cast<int>(all.size()) == m);
    for (int f = 0; f < m; ++f) {
        Eigen::Matrix<double, 3, 2> v, deformed;
        for (int k = 0; k < 2; ++k) {
            v.col(k) = (reference.row(3 * f + k + 1) - reference.row(3 * f)).transpose();
            deformed.col(k) = (frame.row(3 * f + k + 1) - frame.row(3 * f)).transpose();
        }
        const Eigen::Matrix3d j = dg.gradient(f, frame);
        const Eigen::Vector3d n = v.col(0).cross(v.col(1)).normalized();
        INFO("triangle " << f);
        CHECK((j * v - deformed).cwiseAbs().maxCoeff() < 1e-12);
        CHECK((j * n).cwiseAbs().maxCoeff() < 1e-12);
        CHECK(std::abs(std::abs(dg.normal(f).dot(n)) - 1.0) < 1e-14);
        CHECK(dg.normal(f).dot(n) > 0.0);
        CHECK((all[f] - j).cwiseAbs().maxCoeff() == 0.0);
    }
}

TEST_CASE("the polar decomposition gives a proper rotation for any gradient", "[deformation_gradient]") {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 100; ++i) {
        const Eigen::Vector3d n = randomUnit(rng);
        const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - n * n.transpose();
        const Eigen::Matrix3d general = randomMatrix(rng);
        const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
        const Eigen::Vector3d a = randomUnit(rng), b = randomUnit(rng);
        // Full-rank reflections and general matrices of either determinant sign.
        checkPolar(general, n, "general");
        checkPolar(-general, n, "negated general");
        checkPolar(randomRotation(rng) * reflection, n, "rotated reflection");
        // Gradients as the features see them (J n = 0), non-degenerate and flat.
        checkPolar(general * tangent, n, "rank 2");
        checkPolar(3.0 * a * b.transpose() * tangent, n, "rank 1 (triangle collapsed to a segment)");
        checkPolar(Eigen::Matrix3d::Zero(), n, "rank 0 (triangle collapsed to a point)");
        // Inverted: the triangle mirrored within its plane, then rotated.
        const Eigen::Vector3d t = n.unitOrthogonal();
        const Eigen::Matrix3d mirror = (Eigen::Matrix3d::Identity() - 2.0 * t * t.transpose()) * tangent;
        checkPolar(randomRotation(rng) * mirror, n, "inverted");
    }
}

TEST_CASE("the polar rotation maps the reference normal to the deformed normal", "[deformation_gradient]") {
    std::mt19937_64 rng(9);
    for (int i = 0; i < 100; ++i) {
        Positions reference(3, 3), frame(3, 3);
        reference = randomMatrix(rng);
        frame = randomMatrix(rng);
        Triangles face(1, 3);
        face << 0, 1, 2;
        const DeformationGradients dg(reference, face);
        const Eigen::Vector3d deformed =
            (frame.row(1) - frame.row(0)).cross(frame.row(2) - frame.row(0)).normalized().transpose();
        const PolarDecomposition polar = polarDecomposition(dg.gradient(0, frame), dg.normal(0));
        CHECK((polar.rotation * dg.normal(0) - deformed).norm() < 1e-10);
        // P n = n: the normal direction carries no stretch.
        CHECK((polar.stretch * dg.normal(0) - dg.normal(0)).norm() < 1e-12);
    }
}

TEST_CASE("the stretch vector is (a-1, b-1, c-1, d, e, f)", "[deformation_gradient]") {
    Eigen::Matrix3d p;
    p << 1.5, 0.1, 0.2,
        0.1, 2.5, 0.3,
        0.2, 0.3, 3.5;
    Eigen::Matrix<double, 6, 1> expected;
    expected << 0.5, 1.5, 2.5, 0.1, 0.2, 0.3;
    CHECK(stretchVector(p) == expected);
    CHECK(stretchMatrix(expected) == p);
    CHECK(stretchVector(Eigen::Matrix3d::Identity()).isZero(0.0));
}

TEST_CASE("features of a rigidly rotated mesh are its rotation vector and no stretch", "[deformation_gradient]") {
    const TriangleMesh sphere = test::icosphere(2);
    const DeformationGradients dg(sphere.vertices, sphere.faces);
    CHECK(dg.features(sphere.vertices).cwiseAbs().maxCoeff() < 1e-14);

    const Eigen::Matrix3d r = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Positions moved = (sphere.vertices * r.transpose()).rowwise() + Eigen::RowVector3d(1, -2, 3);
    const Features q = dg.features(moved);
    const Eigen::RowVector3d u = rotationLog(r).transpose();
    CHECK((q.leftCols<3>().rowwise() - u).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(q.rightCols<6>().cwiseAbs().maxCoeff() < 1e-12);

    // q -> J reproduces the gradient on the tangent plane.
    Positions deformed = moved;
    deformed.col(0) *= 1.7;
    const Matrix3dList back = dg.gradientsFromFeatures(dg.features(deformed));
    double worst = 0.0;
    for (int f = 0; f < dg.triangleCount(); ++f) {
        const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - dg.normal(f) * dg.normal(f).transpose();
        worst = std::max(worst, ((back[f] - dg.gradient(f, deformed)) * tangent).cwiseAbs().maxCoeff());
    }
    CHECK(worst < 1e-12);
}

TEST_CASE("features agree with the SVD polar for random, flat, collapsed and inverted frames", "[deformation_gradient]") {
    const TriangleMesh sphere = test::icosphere(2);
    const DeformationGradients dg(sphere.vertices, sphere.faces);
    std::mt19937_64 rng(23);
    std::normal_distribution<double> normal;
    std::vector<Positions> frames;
    Positions noisy = sphere.vertices;
    for (int i = 0; i < noisy.size(); ++i) noisy(i) += 0.3 * normal(rng);
    frames.push_back(noisy);
    Positions flat = sphere.vertices;  // half the triangles inverted, the rim ones nearly collapsed
    flat.col(2).setZero();
    frames.push_back(flat);
    Positions line = sphere.vertices;  // every triangle rank 1 or 0
    line.col(1).setZero();
    line.col(2).setZero();
    frames.push_back(line);
    Positions mixed = noisy;  // a few triangles collapsed to a segment or a point
    for (int f = 0; f < 20; ++f) {
        const auto face = sphere.faces.row(3 * f);
        mixed.row(face(2)) = f % 2 ? mixed.row(face(0)) : (0.5 * (mixed.row(face(0)) + mixed.row(face(1)))).eval();
    }
    frames.push_back(mixed);
    frames.push_back(sphere.vertices * 1e-6);  // tiny, well-conditioned

    for (size_t i = 0; i < frames.size(); ++i) {
        const Features q = dg.features(frames[i]);
        double worst = 0.0;
        for (int f = 0; f < dg.triangleCount(); ++f) {
            const Eigen::Matrix3d j = dg.gradient(f, frames[i]);
            const PolarDecomposition polar = polarDecomposition(j, dg.normal(f));
            const Eigen::Matrix3d u = rotationExp(q.row(f).head<3>().transpose());
            const Eigen::Matrix3d p = stretchMatrix(q.row(f).tail<6>().transpose());
            REQUIRE(q.row(f).allFinite());
            CHECK(q.row(f).head<3>().norm() <= std::acos(-1.0) + 1e-12);
            // The rotation is only determined where the gradient has full rank on the plane.
            const Eigen::JacobiSVD<Eigen::Matrix3d> svd(j);
            if (svd.singularValues()(1) > 1e-3 * svd.singularValues()(0))
                worst = std::max(worst, (u - polar.rotation).cwiseAbs().maxCoeff());
            worst = std::max(worst, (p - polar.stretch).cwiseAbs().maxCoeff() / std::max(1.0, j.norm()));
            // J = U P on the tangent plane in every case.
            const Eigen::Matrix<double, 3, 2> t = [&] {
                Eigen::Matrix<double, 3, 2> b;
                b.col(0) = dg.normal(f).unitOrthogonal();
                b.col(1) = dg.normal(f).cross(b.col(0));
                return b;
            }();
            CHECK(((j - u * p) * t).cwiseAbs().maxCoeff() < 1e-12 * std::max(1.0, j.norm()));
        }
        INFO("frame " << i);
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("frame and feature sizes are checked", "[deformation_gradient]") {
    const TriangleMesh sphere = test::icosphere(0);
    const DeformationGradients dg(sphere.vertices, sphere.faces);
    CHECK_THROWS(dg.features(Positions::Zero(5, 3)));
    CHECK_THROWS(dg.gradientsFromFeatures(Features::Zero(3, 9)));
}

TEST_CASE("dembones-bone features match the independent reference", "[deformation_gradient][data]") {
    const TriangleMesh reference = boneFrame(0);
    const Triangles& faces = reference.faces;
    const DeformationGradients dg(reference.vertices, faces);

    const double frame0 = dg.features(reference.vertices).cwiseAbs().maxCoeff();
    WARN("frame 0 max |q| = " << frame0);
    CHECK(frame0 < 1e-14);

    // max_abs_q, max_angle_rad and median_angle_rad from data/dg-features/expected.json.
    struct Expected {
        const char* frame;
        double maxAbsQ, maxAngle, medianAngle;
    };
    for (const auto& [frame, maxAbsQ, maxAngle, medianAngle] :
         {Expected{"100", 1.2018981101380122, 1.6440180068464458, 0.5471399795785552},
          Expected{"250", 1.6003752969550538, 1.6045408108237733, 1.5764585616012674}}) {
        const TriangleMesh mesh = boneFrame(std::stoi(frame));
        REQUIRE(mesh.faces == faces);
        const Features q = dg.features(mesh.vertices);
        const Features expected = readReferenceFeatures(
            test::dataPath(std::string("dg-features/dembones-bone_frame_") + frame + "_q.txt"));
        REQUIRE(expected.rows() == q.rows());
        const double error = (q - expected).cwiseAbs().maxCoeff();
        WARN("frame " << frame << ": max |q - reference| = " << error << ", max |q| = " << q.cwiseAbs().maxCoeff());
        CHECK(error < 1e-9);
        CHECK(std::abs(q.cwiseAbs().maxCoeff() - maxAbsQ) < 1e-9);
        std::vector<double> angles(q.rows());
        for (int f = 0; f < q.rows(); ++f) angles[f] = q.row(f).head<3>().norm();
        std::sort(angles.begin(), angles.end());
        const size_t half = angles.size() / 2;  // even count: numpy's median averages the middle pair
        const double median = angles.size() % 2 ? angles[half] : 0.5 * (angles[half - 1] + angles[half]);
        CHECK(std::abs(angles.back() - maxAngle) < 1e-9);
        CHECK(std::abs(median - medianAngle) < 1e-9);
    }
}
