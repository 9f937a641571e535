// Connected supports (SplocsParams::connectedSupports): a component keeps the connected region
// that carries most of it; distant islands whose motion merely correlates with it go to zero.
// Planted: three bumps on a grid, the third moving partly with the first (as a tail with a leg).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/solver/splocs_solver.h"
#include "../support.h"

using namespace sdg;

namespace {

struct Bumps {
    TriangleMesh mesh;
    Eigen::MatrixXd X;  // F x 3V vertex displacements
    Eigen::RowVector3d centres[3] = {{0.2, 0.2, 0}, {0.8, 0.25, 0}, {0.5, 0.8, 0}};
};

Bumps correlatedBumps() {
    Bumps b;
    b.mesh = test::grid(1.0, 1.0, 30, 30);
    const int V = static_cast<int>(b.mesh.vertices.rows());
    const Eigen::RowVector3d* centres = b.centres;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const int F = 30;
    b.X = Eigen::MatrixXd::Zero(F, 3 * V);
    for (int f = 1; f < F; ++f) {
        const double a = uniform(rng), c = uniform(rng);
        const double amplitude[3] = {a, uniform(rng), 0.6 * a + 0.8 * c};
        for (int v = 0; v < V; ++v)
            for (int k = 0; k < 3; ++k) {
                const double r = (b.mesh.vertices.row(v) - centres[k]).norm() / 0.15;
                if (r < 1) b.X(f, 3 * v + 2) += 0.1 * amplitude[k] * (1 - r * r) * (1 - r * r);
            }
    }
    return b;
}

// Number of connected regions (edges of the mesh) of the vertices where component k reaches 1% of its peak.
int regionsAtOnePercent(const Eigen::MatrixXd& C, int k, const ElementAdjacency& adjacency) {
    const int V = static_cast<int>(adjacency.size());
    Eigen::VectorXd m(V);
    for (int v = 0; v < V; ++v) m(v) = C.row(k).segment(3 * v, 3).norm();
    const double threshold = 0.01 * m.maxCoeff();
    std::vector<char> seen(V, 0);
    int regions = 0;
    for (int s = 0; s < V; ++s) {
        if (seen[s] || !(m(s) >= threshold) || m.maxCoeff() == 0) continue;
        ++regions;
        std::vector<int> stack{s};
        seen[s] = 1;
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            for (int w : adjacency[v])
                if (!seen[w] && m(w) >= threshold) seen[w] = 1, stack.push_back(w);
        }
    }
    return regions;
}

}  // namespace

TEST_CASE("connected supports: a correlated distant bump is not part of another component", "[splocs][connected]") {
    const Bumps b = correlatedBumps();
    const ElementAdjacency adjacency = vertexAdjacency(b.mesh.faces, static_cast<int>(b.mesh.vertices.rows()));
    std::vector<Eigen::VectorXd> fields(b.mesh.vertices.rows());
    const ElementDistances distances = [&](int i) -> const Eigen::VectorXd& {
        if (fields[i].size() == 0) fields[i] = (b.mesh.vertices.rowwise() - b.mesh.vertices.row(i)).rowwise().norm();
        return fields[i];
    };
    SplocsParams p;
    p.components = 2;  // fewer than the bumps: the third is what a component might annex
    p.dMin = 0.1;
    p.dMax = 1.5;  // every bump lies inside every other's ramp: only connectivity can tell them apart
    p.iterations = 60;
    p.tolerance = 1e-4;
    p.constraint = WeightConstraint::Signed;

    const SplocsResult plain = solveSplocs(b.X, 3, distances, p);
    p.connectedSupports = true;
    const SplocsResult connected = solveSplocs(b.X, 3, distances, p, {}, &adjacency);

    int plainIslands = 0;
    for (int k = 0; k < p.components; ++k) {
        INFO("component " << k);
        plainIslands += regionsAtOnePercent(plain.components, k, adjacency) - 1;
        CHECK(regionsAtOnePercent(connected.components, k, adjacency) == 1);
    }
    // Without it, the third bump's motion is shared out to the first bump's component.
    CHECK(plainIslands > 0);
    // Each component explains one bump whole: two of the three are reproduced closely.
    const Eigen::MatrixXd residual = b.X - connected.weights * connected.components;
    std::vector<double> share;
    for (const Eigen::RowVector3d& centre : b.centres) {
        double r = 0, x = 0;
        for (int v = 0; v < static_cast<int>(b.mesh.vertices.rows()); ++v)
            if ((b.mesh.vertices.row(v) - centre).norm() < 0.15)
                r += residual.middleCols(3 * v, 3).squaredNorm(), x += b.X.middleCols(3 * v, 3).squaredNorm();
        share.push_back(std::sqrt(r / x));
    }
    std::sort(share.begin(), share.end());
    std::printf("connected supports: relative residual per bump %.4f %.4f %.4f; islands without them %d\n", share[0],
                share[1], share[2], plainIslands);
    CHECK(share[1] < 0.05);
}

TEST_CASE("connected supports need the adjacency, 'auto' weights must be resolved first", "[splocs][connected]") {
    const Bumps b = correlatedBumps();
    std::vector<Eigen::VectorXd> fields(b.mesh.vertices.rows());
    const ElementDistances distances = [&](int i) -> const Eigen::VectorXd& {
        if (fields[i].size() == 0) fields[i] = (b.mesh.vertices.rowwise() - b.mesh.vertices.row(i)).rowwise().norm();
        return fields[i];
    };
    SplocsParams p;
    p.components = 2;
    p.iterations = 2;
    p.connectedSupports = true;
    CHECK_THROWS_AS(solveSplocs(b.X, 3, distances, p), ParameterError);
    p.connectedSupports = false;
    p.constraint = WeightConstraint::Automatic;
    CHECK_THROWS_AS(solveSplocs(b.X, 3, distances, p), ParameterError);
}
