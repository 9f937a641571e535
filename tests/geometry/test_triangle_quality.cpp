// Triangle areas and qualities (geometry/triangle_quality.h) on triangles whose answers are known
// in closed form, why slivers need a guard (independent vertex noise enters a triangle's gradient
// with a variance inversely proportional to area x quality), and the guard itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/triangle_quality.h"

using namespace sdg;

namespace {

TriangleMesh oneTriangle(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b, const Eigen::RowVector3d& c) {
    TriangleMesh m;
    m.vertices.resize(3, 3);
    m.vertices << a, b, c;
    m.faces.resize(1, 3);
    m.faces << 0, 1, 2;
    return m;
}

}  // namespace

TEST_CASE("triangle quality: 1 for an equilateral triangle, sqrt(3)/2 for a right isosceles one, t-small for a sliver", "[quality]") {
    const TriangleMesh equilateral = oneTriangle({0, 0, 0}, {2, 0, 0}, {1, std::sqrt(3.0), 0});
    CHECK(triangleQualities(equilateral.vertices, equilateral.faces)(0) == Approx(1.0).epsilon(1e-14));
    CHECK(triangleAreas(equilateral.vertices, equilateral.faces)(0) == Approx(std::sqrt(3.0)).epsilon(1e-14));
    // Legs 1, hypotenuse sqrt(2): 4 sqrt(3) (1/2) / (1 + 1 + 2).
    const TriangleMesh right = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    CHECK(triangleQualities(right.vertices, right.faces)(0) == Approx(std::sqrt(3.0) / 2).epsilon(1e-14));
    // A sliver of height t over a unit base: area t / 2, squared edges 1 + 2 (1/4 + t^2).
    const double t = 0.01;
    const TriangleMesh sliver = oneTriangle({0, 0, 0}, {1, 0, 0}, {0.5, t, 0});
    CHECK(triangleAreas(sliver.vertices, sliver.faces)(0) == Approx(t / 2).epsilon(1e-12));
    CHECK(triangleQualities(sliver.vertices, sliver.faces)(0) ==
          Approx(4 * std::sqrt(3.0) * (t / 2) / (1.5 + 2 * t * t)).epsilon(1e-12));
    // Invariant under scaling, rotation and translation (x -> z, y -> x, times 30, moved).
    const TriangleMesh bigger = oneTriangle({5, 5, 5}, {5, 5, 35}, {5 + 30 * t, 5, 20});
    CHECK(triangleQualities(bigger.vertices, bigger.faces)(0) == Approx(triangleQualities(sliver.vertices, sliver.faces)(0)).epsilon(1e-12));
}

TEST_CASE("triangle quality: the gradient's noise variance is 3 sqrt(3) sigma^2 / (area x quality)", "[quality]") {
    // Four triangles of a strip: two unit right triangles, one of half the size, one sliver.
    TriangleMesh m;
    m.vertices.resize(7, 3);
    m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 0, 0, 1.5, 0.5, 0, 2, 0.004, 0;
    m.faces.resize(4, 3);
    m.faces << 0, 1, 2, 1, 3, 2, 1, 4, 5, 4, 6, 5;
    const Eigen::VectorXd area = triangleAreas(m.vertices, m.faces), quality = triangleQualities(m.vertices, m.faces);
    REQUIRE(quality(3) < 0.02);
    // J = sum_j y_j grad(phi_j)^T is linear in the corners y_j; with independent noise of variance
    // sigma^2 per coordinate, E |dJ|_F^2 = 3 sigma^2 sum_j |grad(phi_j)|^2. The gradients of the
    // hat functions are the rows of the pseudo-inverse: grad(phi_1) = p1, grad(phi_2) = p2,
    // grad(phi_0) = -(p1 + p2). Their squared sum is sqrt(3) / (area x quality) exactly.
    const DeformationGradients gradients(m.vertices, m.faces);
    for (int t = 0; t < 4; ++t) {
        const Eigen::Matrix<double, 2, 3>& p = gradients.pseudoInverse(t);
        const double sum = p.row(0).squaredNorm() + p.row(1).squaredNorm() + (p.row(0) + p.row(1)).squaredNorm();
        CHECK(sum * area(t) * quality(t) == Approx(std::sqrt(3.0)).epsilon(1e-10));
    }
    // And by sampling, for the sliver and a unit triangle: the ratio of the variances.
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1e-4);
    double variance[2] = {0, 0};
    const int triangles[2] = {0, 3}, samples = 4000;
    for (int s = 0; s < samples; ++s) {
        Positions y = m.vertices;
        for (Eigen::Index v = 0; v < y.rows(); ++v)
            for (int c = 0; c < 3; ++c) y(v, c) += noise(rng);
        for (int i = 0; i < 2; ++i)
            variance[i] += (gradients.gradient(triangles[i], y) - gradients.gradient(triangles[i], m.vertices)).squaredNorm();
    }
    CHECK(variance[1] / variance[0] == Approx(area(0) * quality(0) / (area(3) * quality(3))).epsilon(0.1));
    CHECK(variance[1] > 300 * variance[0]);
}

TEST_CASE("sliver guard: a guarded triangle takes its edge-neighbours' mean features, in every row", "[quality]") {
    // Triangles 0 (0,1,2) and 1 (1,3,2) share the edge 1-2; 2 (1,4,5) and 3 (4,6,5) share 4-5;
    // 1 and 2 share only a vertex. Qualities are given, not measured, to pick who is guarded.
    Triangles faces(4, 3);
    faces << 0, 1, 2, 1, 3, 2, 1, 4, 5, 4, 6, 5;
    Eigen::MatrixXd X(2, 36);
    for (int c = 0; c < 36; ++c) X(0, c) = c, X(1, c) = 100 + 2 * c;
    auto block = [](const Eigen::MatrixXd& m, int t) { return Eigen::MatrixXd(m.middleCols(9 * t, 9)); };

    Eigen::MatrixXd Y = X;
    Eigen::VectorXd quality(4);
    quality << 0.9, 0.9, 0.9, 0.05;
    CHECK(guardSlivers(Y, faces, quality, 0.1) == std::vector<int>{3});
    CHECK(block(Y, 3) == block(X, 2));
    for (int t = 0; t < 3; ++t) CHECK(block(Y, t) == block(X, t));

    // 0 has one neighbour (1): its value. A neighbour that is guarded too is not used: 2 and 3
    // form a piece of guarded triangles only and keep what they measured.
    Y = X;
    quality << 0.05, 0.9, 0.05, 0.05;
    CHECK(guardSlivers(Y, faces, quality, 0.1) == std::vector<int>{0, 2, 3});
    CHECK(block(Y, 0) == block(X, 1));
    CHECK(block(Y, 2) == block(X, 2));
    CHECK(block(Y, 3) == block(X, 3));

    // Off: nothing changes.
    Y = X;
    CHECK(guardSlivers(Y, faces, quality, 0.0).empty());
    CHECK(Y == X);
}

TEST_CASE("sliver guard: a triangle between two good ones takes their mean, and a chain fills from its ends", "[quality]") {
    // A strip of 5 triangles 0-1-2-3-4 (each shares an edge with the next); 1, 2 and 3 guarded.
    Triangles faces(5, 3);
    faces << 0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4, 4, 5, 6;
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(1, 45);
    X.middleCols(0, 9).setConstant(1.0);
    X.middleCols(36, 9).setConstant(5.0);
    X.middleCols(18, 9).setConstant(1000.0);  // an exploded sliver
    Eigen::VectorXd quality(5);
    quality << 0.9, 0.01, 0.01, 0.01, 0.9;
    CHECK(guardSlivers(X, faces, quality, 0.1) == std::vector<int>{1, 2, 3});
    // Pass 1: 1 takes 0's value (1), 3 takes 4's (5); pass 2: 2 takes the mean of 1 and 3.
    CHECK(X(0, 9) == 1.0);
    CHECK(X(0, 27) == 5.0);
    CHECK(X(0, 18) == 3.0);
}
