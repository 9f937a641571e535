// As-rigid-as-possible deformation (geometry/arap.h): the weights of known triangles, a rigid
// motion reproduced, the energy never rising, the handles exact, and a bar bent by its ends into
// a quarter circle whose mirror symmetry the result must keep.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "../support.h"
#include "sparsedg/geometry/arap.h"

using namespace sdg;

namespace {

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Positions moved(const Positions& x, const Eigen::Matrix3d& R, const Eigen::RowVector3d& t) {
    Positions out = x * R.transpose();
    out.rowwise() += t;
    return out;
}

Positions rowsOf(const Positions& x, const std::vector<int>& vertices) {
    Positions out(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = x.row(vertices[i]);
    return out;
}

// An open round tube along x: `rings` rings of `around` vertices, radius r, length L. The quads
// of the first half are split along one diagonal and those of the second half along the other,
// so that the mesh is its own mirror image under x -> L - x (vertex (ring, a) <-> (rings-1-ring, a)).
TriangleMesh symmetricTube(int rings, int around, double radius, double length) {
    TriangleMesh m;
    m.vertices.resize(rings * around, 3);
    for (int r = 0; r < rings; ++r)
        for (int a = 0; a < around; ++a) {
            const double phi = 2 * M_PI * a / around;
            m.vertices.row(r * around + a) << length * r / (rings - 1), radius * std::cos(phi), radius * std::sin(phi);
        }
    m.faces.resize(2 * (rings - 1) * around, 3);
    int k = 0;
    for (int r = 0; r + 1 < rings; ++r)
        for (int a = 0; a < around; ++a) {
            const int v00 = r * around + a, v01 = r * around + (a + 1) % around, v10 = v00 + around, v11 = v01 + around;
            if (2 * r < rings - 1) {
                m.faces.row(k++) << v00, v01, v11;
                m.faces.row(k++) << v00, v11, v10;
            } else {
                m.faces.row(k++) << v00, v01, v10;
                m.faces.row(k++) << v01, v11, v10;
            }
        }
    return m;
}

}  // namespace

TEST_CASE("ARAP cotangent weights: 1/2 cot of the opposite angles, obtuse angles clamped to 0", "[arap]") {
    // One triangle with a 120 degree angle at vertex 0 and 30 degrees at 1 and 2.
    Positions x(3, 3);
    x << 0, 0, 0, 1, 0, 0, -0.5, std::sqrt(3.0) / 2, 0;
    Triangles f(1, 3);
    f << 0, 1, 2;
    const ArapDeformer one(x, f, {0});
    CHECK(one.weight(0, 1) == Approx(0.5 * std::sqrt(3.0)).epsilon(1e-12));
    CHECK(one.weight(0, 2) == Approx(0.5 * std::sqrt(3.0)).epsilon(1e-12));
    CHECK(one.weight(1, 2) == 0.0);  // cot 120 degrees = -0.577, clamped
    CHECK(one.weight(1, 0) == one.weight(0, 1));

    // A grid of right isosceles triangles: axis edges see 45 degrees (cot 1) on each side, the
    // diagonals 90 degrees (cot 0).
    const TriangleMesh g = test::grid(4, 4, 4, 4);
    const ArapDeformer grid(g.vertices, g.faces, {0});
    const int a = 1 * 5 + 1;                        // an interior vertex
    CHECK(grid.weight(a, a + 1) == Approx(1.0));    // interior axis edge: two triangles
    CHECK(grid.weight(0, 1) == Approx(0.5));        // boundary edge: one
    CHECK(std::abs(grid.weight(a, a + 6)) < 1e-12);  // a diagonal
    CHECK(grid.weight(0, 24) == 0.0);               // not an edge
}

TEST_CASE("ARAP reproduces a rigid motion exactly when every handle moves rigidly", "[arap]") {
    const TriangleMesh s = test::icosphere(3);
    std::vector<int> handles;
    for (int v = 0; v < s.vertices.rows(); v += 9) handles.push_back(v);
    const Eigen::Matrix3d R = rotationAbout({1, 2, 0.5}, 1.1);
    const Eigen::RowVector3d t(0.3, -2.0, 0.7);
    const Positions target = moved(s.vertices, R, t);
    const ArapDeformer arap(s.vertices, s.faces, handles);
    CHECK(arap.pinned().empty());
    // From the rigid pose itself: a fixed point, to rounding.
    const Positions fixed = arap.deform(rowsOf(target, handles), 3, &target);
    CHECK((fixed - target).cwiseAbs().maxCoeff() < 1e-12);
    // From the rest: the iterations find the rotation.
    std::vector<double> energies;
    const Positions fromRest = arap.deform(rowsOf(target, handles), 200, nullptr, &energies);
    CHECK((fromRest - target).rowwise().norm().maxCoeff() < 1e-8);
    CHECK(energies.back() < 1e-14 * energies.front());
}

TEST_CASE("ARAP bends a bar into a quarter circle: handles exact, energy falling, mirror symmetric", "[arap]") {
    const int rings = 41, around = 16;
    const double L = 4, radius = 0.25;
    const TriangleMesh bar = symmetricTube(rings, around, radius, L);
    // The last two rings at each end are handles: the left end stays, the right end turns by 90
    // degrees about z where a quarter circle of arc length L (bend radius Rb) ends.
    const double Rb = L / (M_PI / 2);
    std::vector<int> handles;
    for (int r : {0, 1, rings - 2, rings - 1})
        for (int a = 0; a < around; ++a) handles.push_back(r * around + a);
    const Eigen::Matrix3d quarter = rotationAbout({0, 0, 1}, M_PI / 2);
    Positions targets = rowsOf(bar.vertices, handles);
    for (Eigen::Index h = 0; h < targets.rows(); ++h)
        if (targets(h, 0) > L / 2)
            targets.row(h) = (quarter * (targets.row(h) - Eigen::RowVector3d(L, 0, 0)).transpose()).transpose() +
                             Eigen::RowVector3d(Rb, Rb, 0);
    const ArapDeformer arap(bar.vertices, bar.faces, handles);
    std::vector<double> energies;
    // The start (the rest with the handles moved) is not symmetric; the minimum is: 400
    // iterations take the difference below 1e-12 (1e-4 after 100, 1e-8 after 200).
    const Positions x = arap.deform(targets, 400, nullptr, &energies);

    CHECK((rowsOf(x, handles) - targets).cwiseAbs().maxCoeff() == 0.0);
    REQUIRE(energies.size() == 401u);
    for (size_t k = 1; k < energies.size(); ++k) CHECK(energies[k] <= energies[k - 1] * (1 + 1e-12) + 1e-15);
    CHECK(energies.back() < 0.2 * energies[1]);  // well below the first (Laplacian-like) step

    // The bend is its own mirror image across the plane through the arc's centre (0, Rb, 0) at
    // 45 degrees (mesh and targets are): vertex (ring, a) lands on the mirror image of
    // (rings - 1 - ring, a).
    const Eigen::RowVector3d centre(0, Rb, 0), normal(std::sqrt(0.5), std::sqrt(0.5), 0);
    double asymmetry = 0;
    for (int r = 0; r < rings; ++r)
        for (int a = 0; a < around; ++a) {
            const Eigen::RowVector3d p = x.row(r * around + a);
            const Eigen::RowVector3d mirrored = p - 2 * (p - centre).dot(normal) * normal;
            asymmetry = std::max(asymmetry, (mirrored - x.row((rings - 1 - r) * around + a)).norm());
        }
    CHECK(asymmetry < 1e-9);
    // The middle ring keeps its shape (radius within 3%: 2.75% here) and lies across the bend at 45 degrees,
    // about where the quarter circle puts it.
    const int mid = rings / 2;
    const Positions ring = x.middleRows(mid * around, around);
    const Eigen::RowVector3d c = ring.colwise().mean();
    for (int a = 0; a < around; ++a) CHECK((ring.row(a) - c).norm() == Approx(radius).epsilon(0.03));
    const Eigen::RowVector3d onArc = centre + Rb * Eigen::RowVector3d(std::sqrt(0.5), -std::sqrt(0.5), 0);
    CHECK((c - onArc).norm() < 0.01 * L);  // 0.0015 L
}

TEST_CASE("ARAP holds a part without handles where it starts", "[arap]") {
    const TriangleMesh a = test::icosphere(1);
    TriangleMesh two;
    two.vertices.resize(2 * a.vertices.rows(), 3);
    two.vertices << a.vertices, (a.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
    two.faces.resize(2 * a.faces.rows(), 3);
    two.faces << a.faces, (a.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
    const std::vector<int> handles = {0, 3, 7};
    const ArapDeformer arap(two.vertices, two.faces, handles);
    REQUIRE(arap.pinned() == std::vector<int>{static_cast<int>(a.vertices.rows())});
    Positions targets = rowsOf(two.vertices, handles);
    targets.col(1).array() += 0.2;
    const Positions x = arap.deform(targets, 20);
    const Eigen::Index n = a.vertices.rows();
    CHECK((x.bottomRows(n) - two.vertices.bottomRows(n)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((x.topRows(n) - two.vertices.topRows(n)).cwiseAbs().maxCoeff() > 0.1);
}

TEST_CASE("ARAP: bad handles and targets are clear errors, and the same input gives the same bits", "[arap]") {
    const TriangleMesh s = test::icosphere(1);
    CHECK_THROWS_AS(ArapDeformer(s.vertices, s.faces, {}), ParameterError);
    CHECK_THROWS_AS(ArapDeformer(s.vertices, s.faces, {1, 1}), ParameterError);
    CHECK_THROWS_AS(ArapDeformer(s.vertices, s.faces, {-1}), ParameterError);
    CHECK_THROWS_AS(ArapDeformer(s.vertices, s.faces, {static_cast<int>(s.vertices.rows())}), ParameterError);
    Triangles bad = s.faces;
    bad(0, 0) = 1000;
    CHECK_THROWS_AS(ArapDeformer(s.vertices, bad, {0}), ParameterError);
    const ArapDeformer arap(s.vertices, s.faces, {0, 5});
    CHECK_THROWS_AS(arap.deform(Positions::Zero(3, 3)), ParameterError);
    Positions nan = Positions::Zero(2, 3);
    nan(0, 0) = std::nan("");
    CHECK_THROWS_AS(arap.deform(nan), InputError);
    Positions targets = rowsOf(s.vertices, {0, 5});
    targets(0, 2) += 0.5;
    const Positions x1 = arap.deform(targets, 10), x2 = ArapDeformer(s.vertices, s.faces, {0, 5}).deform(targets, 10);
    CHECK((x1 - x2).cwiseAbs().maxCoeff() == 0.0);
}
