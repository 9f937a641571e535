// Heat method geodesics (docs/method.md section 6) against exact distances on a sphere and a plane,
// and against the reference SPLOCS distances on splocs-cyl5k.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/io/polygon_mesh.h"
#include "../support.h"

using namespace sdg;
using sdg::test::grid;
using sdg::test::icosphere;
using sdg::test::dataPath;

namespace {

double greatCircle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// Mean over vertices other than the source of |d - exact| / exact.
template <class Exact>
double meanRelativeError(const Eigen::VectorXd& d, int source, Exact exact) {
    double sum = 0;
    int count = 0;
    for (int v = 0; v < d.size(); ++v) {
        if (v == source) continue;
        const double e = exact(v);
        sum += std::abs(d[v] - e) / e;
        ++count;
    }
    return sum / count;
}

// Two copies of a mesh, the second moved by `offset`: two connected components.
TriangleMesh twoCopies(const TriangleMesh& mesh, const Eigen::RowVector3d& offset) {
    const int V = static_cast<int>(mesh.vertices.rows()), F = static_cast<int>(mesh.faces.rows());
    TriangleMesh both;
    both.vertices.resize(2 * V, 3);
    both.vertices.topRows(V) = mesh.vertices;
    both.vertices.bottomRows(V) = mesh.vertices.rowwise() + offset;
    both.faces.resize(2 * F, 3);
    both.faces.topRows(F) = mesh.faces;
    both.faces.bottomRows(F) = mesh.faces.array() + V;
    return both;
}

}  // namespace

TEST_CASE("vertex distances on the unit sphere match great circles", "[heat_geodesics]") {
    const TriangleMesh sphere = icosphere(4);
    REQUIRE(sphere.vertices.rows() == 2562);
    HeatGeodesics geodesics(sphere.vertices, sphere.faces);
    REQUIRE(geodesics.vertexCount() == 2562);

    double total = 0;
    const std::vector<int> sources = {0, 17, 400, 1234, 2561};
    for (int s : sources) {
        const Eigen::VectorXd& d = geodesics.distancesFrom(s);
        REQUIRE(d.size() == 2562);
        CHECK(d[s] == 0.0);
        REQUIRE(d.allFinite());
        total += meanRelativeError(d, s, [&](int v) {
            return greatCircle(sphere.vertices.row(s).transpose(), sphere.vertices.row(v).transpose());
        });
    }
    const double error = total / sources.size();
    INFO("mean relative error " << error);
    std::cout << "sphere vertex mode (m = 1): mean relative error " << error << "\n";
    CHECK(error < 0.02);
}

TEST_CASE("triangle distances on the unit sphere match great circles between centroids", "[heat_geodesics]") {
    const TriangleMesh sphere = icosphere(4);
    TriangleGeodesics geodesics(sphere.vertices, sphere.faces);
    const int F = static_cast<int>(sphere.faces.rows());
    REQUIRE(geodesics.triangleCount() == F);
    auto centroid = [&](int f) {
        return Eigen::Vector3d(((sphere.vertices.row(sphere.faces(f, 0)) + sphere.vertices.row(sphere.faces(f, 1)) +
                                 sphere.vertices.row(sphere.faces(f, 2))) /
                                3.0)
                                   .transpose());
    };
    double total = 0;
    const std::vector<int> sources = {0, 999, 2500, 5119};
    for (int s : sources) {
        const Eigen::VectorXd& d = geodesics.distancesFrom(s);
        REQUIRE(d.size() == F);
        CHECK(d[s] == 0.0);
        total += meanRelativeError(d, s, [&](int f) { return greatCircle(centroid(s), centroid(f)); });
    }
    const double error = total / sources.size();
    INFO("mean relative error " << error);
    std::cout << "sphere triangle mode (m = 1): mean relative error " << error << "\n";
    CHECK(error < 0.03);
}

TEST_CASE("neighbours are about one edge away and distances are nearly symmetric", "[heat_geodesics]") {
    const TriangleMesh sphere = icosphere(4);
    HeatGeodesics geodesics(sphere.vertices, sphere.faces);
    const int source = 1000;
    const Eigen::VectorXd& d = geodesics.distancesFrom(source);
    double lowest = std::numeric_limits<double>::infinity(), highest = 0;
    for (int f = 0; f < sphere.faces.rows(); ++f)
        for (int k = 0; k < 3; ++k) {
            if (sphere.faces(f, k) != source) continue;
            for (int j : {sphere.faces(f, (k + 1) % 3), sphere.faces(f, (k + 2) % 3)}) {
                const double edge = (sphere.vertices.row(j) - sphere.vertices.row(source)).norm();
                lowest = std::min(lowest, d[j] / edge);
                highest = std::max(highest, d[j] / edge);
            }
        }
    // The heat method rounds off the cone at the source, so the one-ring comes out ~10-15% short.
    INFO("neighbour distance / edge length in [" << lowest << ", " << highest << "]");
    CHECK(highest > 0.0);  // a neighbour was found at all
    CHECK(lowest > 0.75);
    CHECK(highest < 1.1);

    double asymmetry = 0;
    const std::vector<int> others = {3, 77, 800, 1500, 2222};
    for (int j : others) {
        const double dij = d[j], dji = geodesics.distancesFrom(j)[source];
        asymmetry = std::max(asymmetry, std::abs(dij - dji) / std::max(dij, dji));
    }
    INFO("largest relative asymmetry " << asymmetry);
    CHECK(asymmetry < 0.03);
}

TEST_CASE("results are cached and safe to compute from several threads", "[heat_geodesics]") {
    const TriangleMesh sphere = icosphere(3);
    HeatGeodesics geodesics(sphere.vertices, sphere.faces);
    HeatGeodesics serial(sphere.vertices, sphere.faces);
    const Eigen::VectorXd& first = geodesics.distancesFrom(5);
    CHECK(&first == &geodesics.distancesFrom(5));

    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int s = 0; s < 40; ++s) geodesics.distancesFrom((s * 7 + t) % 40);
        });
    for (auto& thread : threads) thread.join();
    for (int s = 0; s < 40; ++s) CHECK((geodesics.distancesFrom(s) - serial.distancesFrom(s)).cwiseAbs().maxCoeff() == 0.0);
    CHECK(&first == &geodesics.distancesFrom(5));  // references survive later insertions

    HeatGeodesics moved = std::move(geodesics);
    CHECK(&first == &moved.distancesFrom(5));
}

TEST_CASE("other connected components are infinitely far", "[heat_geodesics]") {
    const TriangleMesh one = icosphere(2);
    const int V = static_cast<int>(one.vertices.rows()), F = static_cast<int>(one.faces.rows());
    const TriangleMesh both = twoCopies(one, Eigen::RowVector3d(5, 0, 0));
    HeatGeodesics alone(one.vertices, one.faces);

    for (bool compat : {false, true}) {
        HeatGeodesicsOptions options;
        options.compat = compat;
        HeatGeodesics geodesics(both.vertices, both.faces, options);
        HeatGeodesics single(one.vertices, one.faces, options);
        for (int source : {3, V + 3}) {
            const Eigen::VectorXd& d = geodesics.distancesFrom(source);
            const int own = source < V ? 0 : V;
            const int other = source < V ? V : 0;
            CHECK(d.segment(own, V).allFinite());
            CHECK(d.segment(own, V).minCoeff() == 0.0);
            for (int v = 0; v < V; ++v) CHECK(std::isinf(d[other + v]));
            // The finite half is exactly the single-component answer, up to round-off.
            CHECK((d.segment(own, V) - single.distancesFrom(3)).cwiseAbs().maxCoeff() < 1e-9);
        }
    }

    TriangleGeodesics triangles(both.vertices, both.faces);
    const Eigen::VectorXd& d = triangles.distancesFrom(F + 1);
    CHECK(d.tail(F).allFinite());
    for (int f = 0; f < F; ++f) CHECK(std::isinf(d[f]));
}

TEST_CASE("open plane: distances match the Euclidean distance, averaged boundary conditions help", "[heat_geodesics]") {
    const int n = 40;
    const TriangleMesh plane = grid(1.0, 1.0, n, n);
    const int source = (n / 4) * (n + 1) + n / 3;  // off-centre, so the boundary is at several distances
    const Eigen::RowVector3d p = plane.vertices.row(source);
    auto exact = [&](int v) { return (plane.vertices.row(v) - p).norm(); };

    HeatGeodesics standard(plane.vertices, plane.faces);  // m = 1, averaged
    const double error = meanRelativeError(standard.distancesFrom(source), source, exact);
    INFO("mean relative error m = 1 " << error);
    CHECK(error < 0.03);

    // m = 10 smooths a lot; Neumann-only bends the distance near the boundary (docs/method.md 6).
    HeatGeodesicsOptions averaged, neumann;
    averaged.timeFactor = neumann.timeFactor = 10;
    neumann.averageBoundaryConditions = false;
    const HeatGeodesics withDirichlet(plane.vertices, plane.faces, averaged);
    const HeatGeodesics neumannOnly(plane.vertices, plane.faces, neumann);
    const Eigen::VectorXd& da = withDirichlet.distancesFrom(source);
    const Eigen::VectorXd& dn = neumannOnly.distancesFrom(source);
    double errorAveraged = 0, errorNeumann = 0;
    int count = 0;
    for (int v = 0; v < plane.vertices.rows(); ++v) {
        const double x = plane.vertices(v, 0), y = plane.vertices(v, 1);
        if (std::min({x, y, 1 - x, 1 - y}) > 0.1) continue;  // near the boundary only
        errorAveraged += std::abs(da[v] - exact(v)) / exact(v);
        errorNeumann += std::abs(dn[v] - exact(v)) / exact(v);
        ++count;
    }
    errorAveraged /= count;
    errorNeumann /= count;
    INFO("near-boundary mean relative error m = 10: averaged " << errorAveraged << ", Neumann " << errorNeumann);
    std::cout << "plane m = 1 error " << error << "; near boundary, m = 10: averaged " << errorAveraged
              << ", Neumann only " << errorNeumann << "\n";
    CHECK(errorAveraged < 0.5 * errorNeumann);
}

TEST_CASE("out-of-range sources are parameter errors", "[heat_geodesics]") {
    const TriangleMesh sphere = icosphere(1);
    HeatGeodesics vertices(sphere.vertices, sphere.faces);
    TriangleGeodesics triangles(sphere.vertices, sphere.faces);
    CHECK_THROWS_AS(vertices.distancesFrom(-1), ParameterError);
    CHECK_THROWS_AS(vertices.distancesFrom(static_cast<int>(sphere.vertices.rows())), ParameterError);
    CHECK_THROWS_AS(triangles.distancesFrom(-1), ParameterError);
    CHECK_THROWS_AS(triangles.distancesFrom(static_cast<int>(sphere.faces.rows())), ParameterError);
    CHECK_NOTHROW(triangles.distancesFrom(static_cast<int>(sphere.faces.rows()) - 1));
}

TEST_CASE("compat mode reproduces the reference SPLOCS distances on splocs-cyl5k", "[heat_geodesics]") {
    const TriangleMesh mesh = sdg::test::dataFrame("splocs-cyl5k", 0);
    REQUIRE(mesh.vertices.rows() == 5120);
    REQUIRE(mesh.faces.rows() == 10112);

    std::ifstream in(dataPath("splocs-cyl5k/geodesic_from_vertex0.txt"));
    REQUIRE(in);
    std::vector<double> reference;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        double value;
        if (fields >> value) reference.push_back(value);  // a header line would not parse
    }
    REQUIRE(reference.size() == 5120);

    HeatGeodesicsOptions options;
    options.timeFactor = 10;
    options.compat = true;
    HeatGeodesics geodesics(mesh.vertices, mesh.faces, options);
    const Eigen::VectorXd& d = geodesics.distancesFrom(0);
    double maxReference = 0, maxDifference = 0;
    for (int v = 0; v < 5120; ++v) {
        maxReference = std::max(maxReference, reference[v]);
        maxDifference = std::max(maxDifference, std::abs(d[v] - reference[v]));
    }
    // The file has 10 decimals; expected.json has the full value.
    CHECK(maxReference == Approx(1.0744206461741472).epsilon(1e-8));
    CHECK(d.maxCoeff() == Approx(1.0744206461741472).epsilon(1e-7));
    const double relative = maxDifference / maxReference;
    INFO("max |d - d_ref| / max d_ref = " << relative);
    std::cout << "cyl5k compat: max |d - d_ref| / max d_ref = " << relative << ", max d = " << d.maxCoeff() << "\n";
    CHECK(relative < 1e-4);
    // Tighter pin: h over unique edges instead of the reference's per-face mean gives 1.3e-5.
    CHECK(relative < 1e-7);
}

// Hidden: timing of the decomposition's use case. Run with "[.benchmark]".
TEST_CASE("timing on the split mesh of ict-facehead", "[.benchmark]") {
    const TriangleMesh mesh = sdg::test::dataFrame("ict-facehead", 0);
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    TriangleGeodesics geodesics(mesh.vertices, mesh.faces);
    const auto factored = Clock::now();
    const int sources = 20;
    for (int s = 0; s < sources; ++s) geodesics.distancesFrom(s * 1000 % geodesics.triangleCount());
    const auto solved = Clock::now();
    const double factor = std::chrono::duration<double>(factored - start).count();
    const double perSource = std::chrono::duration<double>(solved - factored).count() / sources;
    std::cout << "ict-facehead: " << mesh.vertices.rows() << " vertices, " << mesh.faces.rows()
              << " triangles; split mesh " << mesh.vertices.rows() + mesh.faces.rows()
              << " vertices. Setup + factor " << factor << " s, per source " << perSource * 1000 << " ms\n";
    CHECK(perSource > 0);
}
