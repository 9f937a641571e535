// The carry of values at a few vertices over a region (geometry/region_carry.h): a known harmonic
// answer (a tent between a line of points and the region's border on a regular grid), the values
// exact at the points and 0 outside, the maximum principle with overlapping points of opposite
// values (harmonic), the biharmonic carry smooth where the harmonic one is pointed, and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/cotangent_laplacian.h"
#include "sparsedg/geometry/region_carry.h"

using namespace sdg;

namespace {

constexpr int kN = 20;  // grid cells per side
int at(int i, int j) { return j * (kN + 1) + i; }

}  // namespace

TEST_CASE("a harmonic carry between a line of points and the region's border is a tent", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, kN, kN);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    // The region: every column but the first and the last (held at 0); the points: column 5.
    std::vector<char> region(g.vertices.rows(), 0);
    std::vector<int> points;
    for (int j = 0; j <= kN; ++j) {
        for (int i = 1; i < kN; ++i) region[static_cast<size_t>(at(i, j))] = 1;
        points.push_back(at(5, j));
    }
    const RegionCarry carry(l, region, points);
    const Positions values = Eigen::RowVector3d(1, -2, 0.5).replicate(kN + 1, 1);
    const Positions u = carry.carry(values);
    for (int j = 0; j <= kN; ++j)
        for (int i = 0; i <= kN; ++i) {
            const double tent = i <= 5 ? i / 5.0 : (kN - i) / double(kN - 5);
            INFO("vertex (" << i << ", " << j << ")");
            CHECK((u.row(at(i, j)) - tent * Eigen::RowVector3d(1, -2, 0.5)).norm() < 1e-9);
        }
}

TEST_CASE("overlapping points never carry a vertex beyond the largest value (harmonic), and land exactly", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, kN, kN);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    // A disc of radius 0.4 around the centre; five points close together with opposite values.
    std::vector<char> region(g.vertices.rows(), 0);
    for (Eigen::Index v = 0; v < g.vertices.rows(); ++v)
        region[static_cast<size_t>(v)] = (g.vertices.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm() < 0.4;
    const std::vector<int> points = {at(10, 10), at(11, 10), at(10, 12), at(8, 9), at(12, 12)};
    std::mt19937 rng(3);
    std::normal_distribution<double> gauss;
    for (int trial = 0; trial < 5; ++trial) {
        Positions values(5, 3);
        for (Eigen::Index i = 0; i < values.size(); ++i) values.data()[i] = gauss(rng);
        for (CarryOrder order : {CarryOrder::Harmonic, CarryOrder::Biharmonic}) {
            const RegionCarry carry(l, region, points, order);
            const Positions u = carry.carry(values);
            const double largest = values.rowwise().norm().maxCoeff();
            for (size_t p = 0; p < points.size(); ++p) CHECK((u.row(points[p]) - values.row(static_cast<Eigen::Index>(p))).norm() == 0.0);
            for (Eigen::Index v = 0; v < u.rows(); ++v)
                if (!region[static_cast<size_t>(v)]) CHECK(u.row(v).norm() == 0.0);
            if (order == CarryOrder::Harmonic) CHECK(u.rowwise().norm().maxCoeff() <= largest * (1 + 1e-12));
        }
    }
}

TEST_CASE("the biharmonic carry of one point is smooth where the harmonic one is pointed", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, kN, kN);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    std::vector<char> region(g.vertices.rows(), 0);
    for (Eigen::Index v = 0; v < g.vertices.rows(); ++v)
        region[static_cast<size_t>(v)] = (g.vertices.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm() < 0.42;  // no vertex at the radius (its rounding would break the symmetry)
    const Positions one = Eigen::RowVector3d(0, 0, 1);
    const Positions harmonic = RegionCarry(l, region, {at(10, 10)}).carry(one);
    const Positions biharmonic = RegionCarry(l, region, {at(10, 10)}, CarryOrder::Biharmonic).carry(one);
    // A membrane pulled at one vertex drops fast next to it; a plate stays near the top.
    std::printf("one point: next to it harmonic %.3f, biharmonic %.3f; two cells away %.3f, %.3f\n", harmonic(at(11, 10), 2),
                biharmonic(at(11, 10), 2), harmonic(at(12, 10), 2), biharmonic(at(12, 10), 2));
    CHECK(harmonic(at(11, 10), 2) < 0.8);
    CHECK(biharmonic(at(11, 10), 2) > 0.9);
    CHECK(biharmonic(at(11, 10), 2) < 1.0);
    // Both fall from the point to the border along a row, and are symmetric.
    for (int i = 11; i < 18; ++i) {
        CHECK(harmonic(at(i + 1, 10), 2) <= harmonic(at(i, 10), 2));
        CHECK(biharmonic(at(i + 1, 10), 2) <= biharmonic(at(i, 10), 2) + 1e-12);
        CHECK(std::abs(biharmonic(at(i, 10), 2) - biharmonic(at(20 - i, 10), 2)) < 1e-9);
    }
}

TEST_CASE("a carry refuses points outside its region, repeated or out of range, and the wrong value count", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, 4, 4);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    std::vector<char> region(g.vertices.rows(), 1);
    region[0] = 0;
    CHECK_THROWS_WITH(RegionCarry(l, region, {0}), Catch::Contains("outside its region"));
    CHECK_THROWS_WITH(RegionCarry(l, region, {3, 3}), Catch::Contains("given twice"));
    CHECK_THROWS_WITH(RegionCarry(l, region, {25}), Catch::Contains("out of range"));
    CHECK_THROWS_AS(RegionCarry(l, std::vector<char>(3, 1), {1}), ParameterError);
    const RegionCarry carry(l, region, {3, 7});
    CHECK_THROWS_WITH(carry.carry(Positions::Zero(1, 3)), Catch::Contains("2 points but 1 values"));
}
