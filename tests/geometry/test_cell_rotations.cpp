// As-rigid-as-possible's local step on its own (geometry/cell_rotations.h): a cell's rotation
// recovered from a turned one-ring, never a reflection; every cell of a rigidly turned grid turned
// the same way; the turned Laplacian's change is (R - I) L s when every cell turns by R, and 0 for
// the identity. With RegionCarry::fitLaplacian (geometry/region_carry.h): a field whose own
// Laplacian is the target comes back exactly, and a target of 0 is the plain biharmonic carry.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/cell_rotations.h"
#include "sparsedg/geometry/cotangent_laplacian.h"
#include "sparsedg/geometry/region_carry.h"

using namespace sdg;

namespace {

// A grid bent into a wave out of its plane, so that the cells are not all coplanar.
Positions wavyGrid(const TriangleMesh& g) {
    Positions x = g.vertices;
    for (Eigen::Index v = 0; v < x.rows(); ++v) x(v, 2) = 0.1 * std::sin(3.0 * x(v, 0)) * std::cos(2.0 * x(v, 1));
    return x;
}

// L x in the Laplacian's form (L_ii = sum_j w_ij, L_ij = -w_ij).
Positions laplacianOf(const CotangentLaplacian& l, const Positions& x) {
    Positions out = Positions::Zero(x.rows(), 3);
    for (size_t i = 0; i < l.neighbours.size(); ++i)
        for (const CotangentNeighbour& n : l.neighbours[i])
            out.row(static_cast<Eigen::Index>(i)) += n.weight * (x.row(static_cast<Eigen::Index>(i)) - x.row(n.vertex));
    return out;
}

}  // namespace

TEST_CASE("a cell's rotation comes back from its turned one-ring and is never a reflection", "[rotations]") {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    const Eigen::Matrix<double, 3, 4> e = (Eigen::Matrix<double, 3, 4>() << 1, 0, -1, 0.3, 0, 1, 0.2, -1, 0.1, 0, 0.4, 0.2).finished();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 4; ++j) S += (j + 1.0) * e.col(j) * (R * e.col(j)).transpose();
    CHECK((cellRotation(S) - R).norm() < 1e-12);
    // A mirrored one-ring: the best proper rotation, determinant +1.
    const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 4; ++j) M += e.col(j) * (mirror * e.col(j)).transpose();
    const Eigen::Matrix3d r = cellRotation(M);
    CHECK(std::abs(r.determinant() - 1.0) < 1e-12);
    CHECK((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

TEST_CASE("a rigidly turned grid turns every cell the same way, and the turned Laplacian's change is (R - I) L s", "[rotations]") {
    const TriangleMesh g = test::grid(1.0, 1.0, 12, 12);
    const Positions s = wavyGrid(g);
    const CotangentLaplacian l = clampedCotangentLaplacian(s, g.faces);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.3).normalized()).toRotationMatrix();
    const Positions turned = (s * R.transpose()).rowwise() + Eigen::RowVector3d(0.5, -1, 2);
    const std::vector<Eigen::Matrix3d> rotations = cellRotations(l, s, turned);
    for (const Eigen::Matrix3d& r : rotations) CHECK((r - R).norm() < 1e-9);
    const Positions change = turnedLaplacianChange(l, rotations, s);
    const Positions expected = laplacianOf(l, s) * (R - Eigen::Matrix3d::Identity()).transpose();
    CHECK((change - expected).norm() < 1e-9 * expected.norm());
    const std::vector<Eigen::Matrix3d> still(rotations.size(), Eigen::Matrix3d::Identity());
    CHECK(turnedLaplacianChange(l, still, s).norm() == 0.0);
    CHECK_THROWS_AS(cellRotations(l, s, s.topRows(5)), ParameterError);
    CHECK_THROWS_AS(turnedLaplacianChange(l, std::vector<Eigen::Matrix3d>(3), s), ParameterError);
}

TEST_CASE("fitting a Laplacian: a field with that Laplacian comes back exactly, 0 is the plain biharmonic carry", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, 14, 14);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    const std::vector<char> everywhere(static_cast<size_t>(g.vertices.rows()), 1);
    const std::vector<int> points = {0, 7, 14 * 15 + 3, 100, 160};
    const RegionCarry bounded(l, everywhere, points, CarryOrder::BoundedBiharmonic);
    const RegionCarry plain(l, everywhere, points, CarryOrder::Biharmonic);
    // Any smooth field: its own Laplacian and its values at the points give it back (no border,
    // the points fix what the Laplacian leaves free).
    const Positions field = wavyGrid(g) + g.vertices * 0.3;
    Positions values(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t p = 0; p < points.size(); ++p) values.row(static_cast<Eigen::Index>(p)) = field.row(points[p]);
    CHECK((bounded.fitLaplacian(laplacianOf(l, field), values) - field).norm() < 1e-8 * field.norm());
    const Positions zero = Positions::Zero(g.vertices.rows(), 3);
    CHECK((bounded.fitLaplacian(zero, values) - plain.carry(values)).norm() < 1e-10 * values.norm());
    const RegionCarry harmonic(l, everywhere, points, CarryOrder::Harmonic);
    CHECK_THROWS_AS(harmonic.fitLaplacian(zero, values), ParameterError);
    CHECK_THROWS_AS(bounded.fitLaplacian(zero.topRows(4), values), ParameterError);
    CHECK_THROWS_AS(bounded.fitLaplacian(zero, values.topRows(2)), ParameterError);
}
