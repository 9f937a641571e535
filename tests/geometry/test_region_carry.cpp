// The carry of values at a few vertices over a region (geometry/region_carry.h): a known harmonic
// answer (a tent between a line of points and the region's border on a regular grid), the values
// exact at the points and 0 outside, the maximum principle with overlapping points of opposite
// values (harmonic and bounded biharmonic), the biharmonic carry smooth where the harmonic one is
// pointed, the bounded biharmonic carry without the harmonic one's tent and crease (the crease
// measure of tests/support.h against a smoothstep fade's), and bad input.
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
        const Positions bounded = RegionCarry(l, region, points, CarryOrder::BoundedBiharmonic).carry(values);
        for (size_t p = 0; p < points.size(); ++p) CHECK((bounded.row(points[p]) - values.row(static_cast<Eigen::Index>(p))).norm() == 0.0);
        CHECK(bounded.rowwise().norm().maxCoeff() <= values.rowwise().norm().maxCoeff() * (1 + 1e-12));
    }
}

TEST_CASE("the bounded biharmonic carry blends the values with coefficients >= 0 summing to at most 1, where the plain one overshoots", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, kN, kN);
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    std::vector<char> region(g.vertices.rows(), 0);
    for (Eigen::Index v = 0; v < g.vertices.rows(); ++v)
        region[static_cast<size_t>(v)] = (g.vertices.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm() < 0.42;
    // Two points two cells apart, one pulled up by 1 and one held: a plate overshoots past the
    // pulled one (above 1) and dips below 0 past the held one.
    const std::vector<int> points = {at(9, 10), at(11, 10)};
    Positions values(2, 3);
    values << 0, 0, 1, 0, 0, 0;
    const Positions plain = RegionCarry(l, region, points, CarryOrder::Biharmonic).carry(values);
    const Positions bounded = RegionCarry(l, region, points, CarryOrder::BoundedBiharmonic).carry(values);
    std::printf("two points: the plain biharmonic carry spans %.3f .. %.3f, the bounded one %.3f .. %.3f\n", plain.col(2).minCoeff(),
                plain.col(2).maxCoeff(), bounded.col(2).minCoeff(), bounded.col(2).maxCoeff());
    CHECK(plain.col(2).maxCoeff() > 1.01);
    CHECK(plain.col(2).minCoeff() < -0.01);
    // Coefficients >= 0 summing to at most 1 on values (0, 0, 1) and (0, 0, 0): u_z in [0, 1], u_x = u_y = 0.
    CHECK(bounded.col(2).minCoeff() >= 0.0);
    CHECK(bounded.col(2).maxCoeff() <= 1.0);
    CHECK(bounded.leftCols(2).cwiseAbs().maxCoeff() == 0.0);
    CHECK(bounded(at(9, 10), 2) == 1.0);
    CHECK(bounded(at(11, 10), 2) == 0.0);
    // Where nothing is cut (far from the points' overshoot) it is the plain carry.
    CHECK(std::abs(bounded(at(5, 10), 2) - plain(at(5, 10), 2)) < 1e-12);
}

TEST_CASE("the bounded biharmonic carry has no tent at its points and no crease at the border, the harmonic one has both", "[carry]") {
    const TriangleMesh g = test::grid(1.0, 1.0, kN, kN);
    const double reach = 0.42;
    std::vector<char> region(g.vertices.rows(), 0);
    Positions fade = Positions::Zero(g.vertices.rows(), 3);  // a smoothstep fade over the reach: the smooth reference
    for (Eigen::Index v = 0; v < g.vertices.rows(); ++v) {
        const double s = (g.vertices.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm() / reach;
        region[static_cast<size_t>(v)] = s < 1;
        if (s < 1) fade(v, 2) = 1 - s * s * (3 - 2 * s);
    }
    const CotangentLaplacian l = clampedCotangentLaplacian(g.vertices, g.faces);
    const double smooth = test::creaseMeasure(fade, g.vertices, g.faces, reach);
    // One point pulled; then two points three cells apart pulled different ways (overlapping handles).
    const std::vector<std::vector<int>> pointSets = {{at(10, 10)}, {at(9, 10), at(12, 10)}};
    Positions two(2, 3);
    two << 0, 0, 1, 0.3, 0, 0.6;
    for (size_t c = 0; c < pointSets.size(); ++c) {
        const Positions values = c == 0 ? Positions(Eigen::RowVector3d(0, 0, 1)) : two;
        const double harmonic = test::creaseMeasure(RegionCarry(l, region, pointSets[c]).carry(values), g.vertices, g.faces, reach);
        const double bounded = test::creaseMeasure(RegionCarry(l, region, pointSets[c], CarryOrder::BoundedBiharmonic).carry(values),
                                                   g.vertices, g.faces, reach);
        std::printf("%zu point(s): crease measure harmonic %.1f, bounded biharmonic %.1f, a smoothstep fade %.1f\n", c + 1, harmonic,
                    bounded, smooth);
        INFO(c + 1 << " point(s)");
        // At most three times a smoothstep fade's on this grid (the plate's field near a point goes
        // as r^2 log r: its measure grows slowly as the grid is refined, 15 / 22 / 29 / 36 at 10 /
        // 20 / 40 / 80 cells a side); the harmonic tent is ten times the fade's here and grows
        // with the square of the refinement (35 / 117 / 398 / 1380, docs/quality.md).
        CHECK(harmonic > 3 * smooth);
        CHECK(bounded < 3 * smooth);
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
